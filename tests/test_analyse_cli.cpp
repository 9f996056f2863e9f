// bijam analyse on configurations LAMMPS wrote (tests/data/lammps, made by its
// make.sh): a square lattice whose contacts, classes and pressure are known in
// closed form, and a disordered jammed packing whose per-atom contact numbers and
// virial pressure LAMMPS computed itself; a bijam run's own state analysed again;
// --minimise; what render/export read back; and bad input.

#include "io/analysis_file.hpp"

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace bijam;
namespace fs = std::filesystem;
using namespace bijam::test;

namespace {

const fs::path lammps_dir = fs::path(BIJAM_SOURCE_DIR) / "tests" / "data" / "lammps";

// The virial pressure LAMMPS printed for a fixture (lammps_pressure.txt).
double lammps_pressure(const std::string& name) {
  std::ifstream in(lammps_dir / "lammps_pressure.txt");
  std::string key;
  double p = 0.0;
  while (in >> key >> p)
    if (key == name)
      return p;
  FAIL("no LAMMPS pressure for " << name);
  return 0.0;
}

// LAMMPS' contact/atom column of a dump, by atom id.
std::map<long, int> lammps_contacts(const fs::path& dump) {
  std::ifstream in(dump);
  std::map<long, int> out;
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  REQUIRE(line == "ITEM: ATOMS id type x y z radius c_contacts");
  long id = 0;
  int type = 0, z = 0;
  double x = 0, y = 0, zc = 0, r = 0;
  while (in >> id >> type >> x >> y >> zc >> r >> z)
    out[id] = z;
  return out;
}

nlohmann::json analyse_json(const std::string& args, const TempDir& dir, const fs::path& cap) {
  const Outcome o = run_bijam("analyse " + args + " --json", dir.path, cap);
  INFO(o.err);
  REQUIRE(o.status == 0);
  return nlohmann::json::parse(o.out);
}

// Hertz with E* = 1: F = (4/3) sqrt(R*) alpha^(3/2).
double hertz_force(double r1, double r2, double distance) {
  const double alpha = r1 + r2 - distance;
  return alpha > 0.0 ? (4.0 / 3.0) * std::sqrt(r1 * r2 / (r1 + r2) * alpha) * alpha : 0.0;
}

} // namespace

TEST_CASE("analyse: LAMMPS' square lattice has the closed-form contacts, classes and pressure") {
  TempDir dir("analyse_lattice"), cap("analyse_lattice_cap");
  // Lattice constant a = 0.999: each large disk (d = 1) touches its 4 large neighbours
  // (overlap 0.001) and the 4 small disks (d = 0.42) at the centres of its cells.
  const double a = 0.999, r_l = 0.5, r_s = 0.21;
  const double f_ll = hertz_force(r_l, r_l, a), f_sl = hertz_force(r_l, r_s, a / std::sqrt(2.0));
  // Per cell (one large, one small, area a^2): 2 large-large and 4 small-large contacts;
  // P = sum r F / (2 A) in 2D.
  const double pressure = (2.0 * a * f_ll + 4.0 * (a / std::sqrt(2.0)) * f_sl) / (2.0 * a * a);
  for (const char* file : {"lattice.data", "lattice.dump"}) {
    INFO(file);
    const nlohmann::json j = analyse_json((lammps_dir / file).string(), dir, cap.path);
    CHECK(j["length_scale"] == 1.0);
    const nlohmann::json& s = j["states"]["input"];
    CHECK(s["N"] == 72);
    CHECK(s["N_L"] == 36);
    CHECK(s["N_S"] == 36);
    CHECK(s["delta"].get<double>() == Approx(0.42));
    CHECK(s["contacts"] == 36 * 2 + 36 * 4);
    CHECK(s["Z"].get<double>() == Approx(6.0));
    CHECK(s["P"].get<double>() == Approx(pressure).epsilon(1e-12));
    CHECK(s["P"].get<double>() == Approx(lammps_pressure("lattice")).epsilon(1e-9));
    CHECK(s["rigid"] == true);
    for (const char* rule : {"pruned_", "z4_"}) {
      INFO(rule);
      const std::string r = rule;
      CHECK(s[r + "backbone_L"] == 36);
      CHECK(s[r + "backbone_S"] == 36);
      CHECK(s[r + "rattlers_L"] == 0);
      CHECK(s[r + "rattlers_S"] == 0);
      CHECK(s[r + "marginal_S"] == 0);
      CHECK(s[r + "n_L"].get<double>() == 1.0);
      CHECK(s[r + "n_S"].get<double>() == 1.0);
      CHECK(s[r + "n_L_of_all"].get<double>() == 0.5);
      CHECK(s[r + "n_S_of_all"].get<double>() == 0.5);
      CHECK(s[r + "Z_backbone"].get<double>() == Approx(6.0));
      CHECK(s[r + "backbone_contacts"] == 216);
      CHECK(s[r + "isostatic_contacts"] == 2 * 72 - 1);
      CHECK(s[r + "excess_contacts"] == 216 - 143);
    }
  }
}

TEST_CASE("analyse: a disordered LAMMPS dump gets LAMMPS' own contact numbers and pressure") {
  TempDir dir("analyse_jammed"), cap("analyse_jammed_cap");
  const std::map<long, int> z_lammps = lammps_contacts(lammps_dir / "jammed.dump");
  REQUIRE(z_lammps.size() == 128);
  long lammps_contact_sum = 0, rattlers = 0;
  for (const auto& [id, z] : z_lammps) {
    lammps_contact_sum += z;
    rattlers += z < 3;
  }
  REQUIRE(rattlers > 0); // the fixture holds rattlers, so the classes are exercised
  // The z4 (paper) rule's class follows Z alone, so it is checked disk by disk.
  const Outcome o = run_bijam("analyse " + (lammps_dir / "jammed.dump").string() +
                                  " --backbone paper --quiet -o a.h5",
                              dir.path, cap.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  CHECK(o.out.empty());
  const StoredAnalysis stored = read_analysis_file(dir.file("a.h5"));
  REQUIRE(stored.states.size() == 1);
  REQUIRE(stored.states[0].first == "input");
  const FullState& s = stored.states[0].second;
  REQUIRE(s.z.size() == 128);
  std::size_t k = 0;
  for (const auto& [id, z] : z_lammps) {
    INFO("atom id " << id);
    CHECK(s.z[k] == z);
    const ParticleClass expected = z >= 4   ? ParticleClass::Backbone
                                   : z == 3 ? ParticleClass::Marginal
                                            : ParticleClass::Rattler;
    CHECK(s.cls[k] == expected);
    ++k;
  }
  CHECK(2 * static_cast<long>(s.observables.contacts) == lammps_contact_sum);
  CHECK(s.observables.pressure == Approx(lammps_pressure("jammed")).epsilon(1e-9));

  // The pruned rule keeps a k = 3 core: never more disks than have Z >= 3, and the
  // data file LAMMPS wrote beside the dump is the same packing.
  const nlohmann::json j = analyse_json((lammps_dir / "jammed.data").string(), dir, cap.path);
  const nlohmann::json& st = j["states"]["input"];
  CHECK(st["rule"] == "pruned");
  CHECK(st["contacts"] == s.observables.contacts);
  CHECK(st["P"].get<double>() == Approx(s.observables.pressure).epsilon(1e-12));
  const long pruned = st["pruned_backbone_L"].get<long>() + st["pruned_backbone_S"].get<long>();
  CHECK(pruned <= 128 - rattlers);
  CHECK(pruned > 0);
  CHECK(st["pruned_marginal_L"] == 0);
  CHECK(st["pruned_excess_contacts"].get<long>() >= 0);
}

TEST_CASE("analyse: a bijam run's stored state gives the run's own numbers") {
  TempDir dir("analyse_run"), cap("analyse_run_cap");
  const Outcome r = run_bijam("run --backend fire --contact harmonic --delta 0.5 --xs 0.3 -N 64 "
                              "--seed 2 -o run.h5 --json",
                              dir.path, cap.path);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json run = nlohmann::json::parse(r.out);
  REQUIRE(run["transitions"].get<int>() >= 1);
  // No --contact: the run's own law (harmonic), not analyse's default (hertz).
  const nlohmann::json j = analyse_json("run.h5 --state J1", dir, cap.path);
  CHECK(j["contact"] == "harmonic");
  const nlohmann::json& s = j["states"]["input"];
  CHECK(s["Z"].get<double>() == Approx(run["Z1"].get<double>()).epsilon(1e-12));
  CHECK(s["P"].get<double>() == Approx(run["P1"].get<double>()).epsilon(1e-12));
  CHECK(s["pruned_n_L"].get<double>() == Approx(run["n_L1"].get<double>()).epsilon(1e-12));
  CHECK(s["pruned_n_S"].get<double>() == Approx(run["n_S1"].get<double>()).epsilon(1e-12));
  CHECK(s["pruned_backbone_contacts"] == run["backbone_contacts1"]);
  CHECK(s["pruned_isostatic_contacts"] == run["isostatic_contacts1"]);
  CHECK(s["rigid"] == true);
  // Another law changes the forces; the contacts only where an overlap's energy
  // crosses the contact floor under one law and not the other.
  const nlohmann::json h = analyse_json("run.h5 --contact hertz", dir, cap.path);
  CHECK(h["contact"] == "hertz");
  CHECK(std::abs(h["states"]["input"]["Z"].get<double>() - s["Z"].get<double>()) < 0.1);
  CHECK(h["states"]["input"]["P"].get<double>() != Approx(s["P"].get<double>()));
}

TEST_CASE("analyse --minimise: relaxed at fixed box, both states stored for render and export") {
  TempDir dir("analyse_min"), cap("analyse_min_cap");
  const Outcome o =
      run_bijam("analyse " + (lammps_dir / "jammed.data").string() + " --minimise -o a.h5",
                dir.path, cap.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  // The summary names both states, the rules and the units.
  CHECK(o.out.find("state input") != std::string::npos);
  CHECK(o.out.find("state minimised (relaxed at fixed box by fire") != std::string::npos);
  CHECK(o.out.find("pruned (k = 3 core)") != std::string::npos);
  CHECK(o.out.find("F_0/d_L") != std::string::npos);
  const StoredAnalysis stored = read_analysis_file(dir.file("a.h5"));
  REQUIRE(stored.states.size() == 2);
  const FullState& in = stored.states[0].second;
  const FullState& m = stored.states[1].second;
  CHECK(stored.states[1].first == "minimised");
  // Same box, lower energy, and the relaxed forces balance: the pressure drops with
  // the energy of a state compressed affinely without relaxing.
  CHECK(m.packing.box == Approx(in.packing.box).epsilon(1e-14));
  CHECK(m.observables.energy_per_particle < in.observables.energy_per_particle);
  CHECK(m.observables.energy_per_particle > 0.0);

  const Outcome e = run_bijam("export a.h5 --state minimised -o m.xyz", dir.path, cap.path);
  INFO(e.err);
  CHECK(e.status == 0);
  CHECK(fs::exists(dir.file("m.xyz")));
  const Outcome wrong = run_bijam("export a.h5 --state J1 -o j.xyz", dir.path, cap.path);
  CHECK(wrong.status == 2);
  CHECK(wrong.err.find("the states it holds are input, minimised") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.file("j.xyz")));
  // Every dataset of the analysis says its units and what it is.
  const DescribedDatasets d = described_datasets(dir.file("a.h5"));
  CHECK(d.datasets > 40);
  CHECK(d.units == d.datasets);
  CHECK(d.descriptions == d.datasets);
  // ... and says it in words, not in whatever bytes a dangling view pointed at.
  const std::string listing = dir.file("a.txt");
  REQUIRE(std::system(("h5dump -a /analysis/input/P/units '" + dir.file("a.h5") + "' > '" +
                       listing + "'")
                          .c_str()) == 0);
  CHECK(slurp(listing).find("\"F_0/d_L\"") != std::string::npos);
  REQUIRE(std::system(("h5dump -a /analysis/input/pruned_n_S/description '" +
                       dir.file("a.h5") + "' > '" + listing + "'")
                          .c_str()) == 0);
  CHECK(slurp(listing).find("N_S^c / N_S under the pruned rule") != std::string::npos);
}

TEST_CASE("analyse: bad input is one line, exit 2, nothing written") {
  TempDir dir("analyse_bad"), cap("analyse_bad_cap");
  const std::string data = (lammps_dir / "lattice.data").string();
  write(dir.path / "mine.txt", "not an analysis\n");
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"missing.data -o a.h5", "missing.data"},
      {data + " --state J1 -o a.h5", "--state applies to a bijam HDF5 file"},
      {data + " --minimiser fire -o a.h5", "--minimiser applies with --minimise"},
      {data + " --minimise --minimiser nope -o a.h5", "nope"},
      {data + " --energy-threshold -1 -o a.h5", "--energy-threshold"},
      {data + " --backbone z5 -o a.h5", "z5"},
      {data + " --contact glue -o a.h5", "glue"},
      {data + " --json --quiet -o a.h5", "--json excludes --quiet"},
      {data + " -o mine.txt", "not a bijam analysis file"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Outcome o = run_bijam("analyse " + c.args, dir.path, cap.path);
    CHECK(o.status == 2);
    CHECK(o.err.find(c.says) != std::string::npos);
    CHECK(lines(o.err) == 1);
    CHECK_FALSE(fs::exists(dir.file("a.h5")));
  }
  CHECK(slurp(dir.path / "mine.txt") == "not an analysis\n");
}
