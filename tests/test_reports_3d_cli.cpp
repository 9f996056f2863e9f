// The commands that read run and sweep files (compare, equivalence, converge, reanalyse,
// diagram) on spheres in a periodic cube (issue 26), through the built executable: their
// numbers are those of the 3D runs they read, every run they start is 3D, their reports name
// spheres, the re-analysed backbone follows the 3D thresholds (pruned k = 4 core; the paper's
// classes at Z >= 5, 4 and < 4), and a file of disks beside one of spheres is refused.
#include "backbone/contact_network.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_record.hpp"
#include "sweeps/sweep_file.hpp"

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

using namespace bijam;
using namespace bijam::test;

namespace {

// Every 3D phi_J of these tiny packings lies here: above random loose packing of spheres
// (~0.55) and below what a bidisperse mixture of delta >= 0.5 reaches (~0.72).
constexpr double phi_low = 0.55, phi_high = 0.72;

// One composition for every run, so that the files share a grid point. Harmonic, so that the
// energy floor turns into an overlap the test can apply to the stored positions.
const std::string composition = "--delta 0.5 --xs 0.3 -N 128 --contact harmonic --seed 1";

// The sweep holds the runs' point (0.5, 0.3) and three others: a 2 x 2 grid, the smallest a
// diagram draws.
const char* sphere_grid = "backend = \"fire\"\nN = 128\ndelta = [0.5, 0.7]\nxs = [0.3, 0.5]\n"
                          "[options]\ncontact = \"harmonic\"\ndimension = 3\n";

// The inputs, made once: FIRE and overdamped DEM runs of spheres, FIRE of disks at the same
// grid point and seed, and a FIRE sweep of spheres.
struct Inputs {
  TempDir dir{"reports3d"};
  TempDir capture{"reports3d_capture"};
  Inputs() {
    write(dir.path / "spheres.toml", sphere_grid);
    for (const std::string& args :
         {"run --dimension 3 --backend fire " + composition + " --quiet -o fire.h5",
          "run --dimension 3 --backend dem --damping overdamped --rate 1e-3 " + composition +
              " --quiet -o dem.h5",
          "run --backend fire " + composition + " --quiet -o disks.h5",
          std::string("sweep spheres.toml -o sweep.h5 --jobs 1 --quiet")}) {
      const Outcome o = run_bijam(args, dir.path, capture.path);
      INFO(args << ": " << o.err);
      REQUIRE(o.status == 0);
    }
  }
  std::string file(const std::string& name) const { return dir.file(name); }
};

const Inputs& inputs() {
  static Inputs in;
  return in;
}

// A run file's or run group's dimension as the file itself says it (absent: disks).
int dimension_attribute(const hdf5::Group& g) {
  return g.has_attribute("dimension") ? static_cast<int>(g.get_int64("dimension")) : 2;
}

// The J1 state's positions as stored: rows x columns.
std::pair<std::size_t, std::size_t> j1_positions(const hdf5::Group& run) {
  const hdf5::Matrix m = run.open_group("states").open_group("J1").read_matrix("positions");
  return {m.rows, m.cols};
}

double phi_j1(const std::string& run_file) {
  const RunResult r = read_run_file(run_file);
  REQUIRE(r.transitions.count >= 1);
  return r.transitions.phi_j1;
}

bool mentions_disks(const std::string& text) {
  return text.find("disk") != std::string::npos;
}

// Contacts found afresh from the stored positions, the way bijam defines them: harmonic pairs
// (k = 1) whose energy alpha^2 / 2 lies above the run's floor, nearest periodic image.
struct Network {
  std::vector<int> z;
  std::vector<std::uint32_t> i, j;
};

Network contacts_of(const Packing& p, double energy_floor) {
  Network net;
  const std::size_t n = p.size();
  net.z.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        double dx = p.pos[3 * a + k] - p.pos[3 * b + k];
        dx -= p.box * std::round(dx / p.box);
        d2 += dx * dx;
      }
      const double alpha = p.radius[a] + p.radius[b] - std::sqrt(d2);
      if (alpha > 0.0 && 0.5 * alpha * alpha > energy_floor) {
        ++net.z[a];
        ++net.z[b];
        net.i.push_back(static_cast<std::uint32_t>(a));
        net.j.push_back(static_cast<std::uint32_t>(b));
      }
    }
  return net;
}

// The k-core by repeated peeling, written here apart from bijam's own.
std::vector<bool> k_core(const Network& net, int k) {
  const std::size_t n = net.z.size();
  std::vector<bool> alive(n, true);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> degree(n, 0);
    for (std::size_t c = 0; c < net.i.size(); ++c)
      if (alive[net.i[c]] && alive[net.j[c]]) {
        ++degree[net.i[c]];
        ++degree[net.j[c]];
      }
    for (std::size_t v = 0; v < n; ++v)
      if (alive[v] && degree[v] < k) {
        alive[v] = false;
        changed = true;
      }
  }
  return alive;
}

double parameter_number(const RunResult& r, const char* key) {
  const ParameterValue* v = r.parameters.find(key);
  REQUIRE(v);
  REQUIRE(std::holds_alternative<double>(*v));
  return std::get<double>(*v);
}

} // namespace

TEST_CASE("the 3D inputs are spheres: root dimension 3 and positions N x 3", "[cli][3d]") {
  const Inputs& in = inputs();
  for (const char* name : {"fire.h5", "dem.h5"}) {
    INFO(name);
    const hdf5::File f = hdf5::File::open(in.file(name));
    CHECK(dimension_attribute(f) == 3);
    CHECK(j1_positions(f) == std::pair<std::size_t, std::size_t>{128, 3});
    const double phi = phi_j1(in.file(name));
    CHECK(phi > phi_low);
    CHECK(phi < phi_high);
  }
  const hdf5::File disks = hdf5::File::open(in.file("disks.h5"));
  CHECK(dimension_attribute(disks) == 2);
  CHECK(j1_positions(disks).second == 2);
  // The sweep's grid options reach its runs: each stored run is one of spheres.
  const SweepContents sweep = read_sweep_file(in.file("sweep.h5"));
  REQUIRE(sweep.rows.size() == 4);
  for (const TableRow& row : sweep.rows) {
    const RunResult r = read_sweep_run(in.file("sweep.h5"), row.task);
    CHECK(r.composition.dimension == 3);
    REQUIRE(r.state_j1);
    CHECK(r.state_j1->packing.dimension == 3);
  }
}

TEST_CASE("compare of a 3D FIRE and a 3D DEM run: A - B of the runs' phi_J1, a report of spheres",
          "[cli][compare][3d]") {
  const Inputs& in = inputs();
  const Outcome o =
      run_bijam("compare fire.h5 dem.h5 -o cross --json", in.dir.path, in.capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  CHECK(j["points"] == 1);
  CHECK(j["compared_J1"] == 1);

  // crosscheck.dat: 10 dphi_J1, 14 phi_J1_A, 15 phi_J1_B (1-based, its header).
  const auto rows = dat_rows(slurp(in.dir.path / "cross" / "crosscheck.dat"));
  REQUIRE(rows.size() == 1);
  REQUIRE(rows[0].size() >= 15);
  const double fire = phi_j1(in.file("fire.h5")), dem = phi_j1(in.file("dem.h5"));
  CHECK(rows[0][0] == Approx(0.5));
  CHECK(rows[0][3] == 128);
  CHECK(rows[0][13] == Approx(fire).margin(1e-8));
  CHECK(rows[0][14] == Approx(dem).margin(1e-8));
  CHECK(rows[0][9] == Approx(fire - dem).margin(1e-8));

  const std::string md = slurp(in.dir.path / "cross" / "report.md");
  CHECK_THAT(md, Catch::Contains("a run file, 3D spheres, fire") &&
                     Catch::Contains("a run file, 3D spheres, dem") &&
                     Catch::Contains("the same initial spheres"));
  CHECK_FALSE(mentions_disks(md));
  CHECK_THAT(j["summary"][0].get<std::string>(), Catch::Contains("(3D spheres, fire"));
}

TEST_CASE("compare of a 3D sweep and a 3D run: the sweep's dimension from its grid, the same "
          "packing at the shared point",
          "[cli][compare][3d]") {
  const Inputs& in = inputs();
  const Outcome o =
      run_bijam("compare sweep.h5 fire.h5 -o sweep_cross --json", in.dir.path, in.capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  CHECK(j["points"] == 1);
  CHECK_THAT(j["summary"][0].get<std::string>(), Catch::Contains("3 only in A, 0 only in B"));
  // The sweep's task at (0.5, 0.3), seed 1, is `run --dimension 3` with the same options: the
  // same packing, so the same phi_J1 to the last digit the .dat file keeps.
  const auto rows = dat_rows(slurp(in.dir.path / "sweep_cross" / "crosscheck.dat"));
  REQUIRE(rows.size() == 1);
  REQUIRE(rows[0].size() >= 15);
  CHECK(rows[0][9] == 0.0);
  CHECK(rows[0][13] == Approx(phi_j1(in.file("fire.h5"))).margin(1e-8));
}

TEST_CASE("files of disks beside files of spheres are refused, naming both files and both "
          "dimensions",
          "[cli][compare][equivalence][3d]") {
  const Inputs& in = inputs();
  struct Case {
    std::string args, spheres, disks;
  };
  const std::vector<Case> cases = {
      {"compare fire.h5 disks.h5 -o mixed", "fire.h5", "disks.h5"},
      {"compare disks.h5 fire.h5 -o mixed", "fire.h5", "disks.h5"},
      {"compare sweep.h5 disks.h5 -o mixed", "sweep.h5", "disks.h5"},
      {"equivalence disks.h5 dem.h5 -o mixed", "dem.h5", "disks.h5"},
      {"equivalence fire.h5 dem.h5 --add-fire disks.h5 -o mixed", "fire.h5", "disks.h5"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Outcome o = run_bijam(c.args, in.dir.path, in.capture.path);
    INFO(o.err);
    CHECK(o.status == 2);
    CHECK(lines(o.err) == 1);
    CHECK(o.out.empty());
    CHECK_THAT(o.err, Catch::Contains(c.spheres + " holds 3D runs (spheres)") &&
                          Catch::Contains(c.disks + " holds 2D runs (disks)"));
    CHECK_FALSE(fs::exists(in.dir.path / "mixed"));
  }
}

TEST_CASE("equivalence of a 3D FIRE and a 3D overdamped DEM run: DEM - FIRE of the runs, a "
          "report of spheres",
          "[cli][equivalence][3d]") {
  const Inputs& in = inputs();
  const Outcome o =
      run_bijam("equivalence fire.h5 dem.h5 -o equivalence", in.dir.path, in.capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  const double difference = phi_j1(in.file("dem.h5")) - phi_j1(in.file("fire.h5"));
  CHECK_THAT(o.out, Catch::Contains("overdamped DEM - FIRE: counts agree at") &&
                        Catch::Contains(fmt::format("mean DEM - FIRE {:+.4f}", difference)));
  const std::string md = slurp(in.dir.path / "equivalence" / "report.md");
  CHECK_THAT(md, Catch::Contains("same initial spheres in every file") &&
                     Catch::Contains("1 runs of 3D spheres") &&
                     Catch::Contains("--min-nl of the large spheres") &&
                     Catch::Contains("minimised energy per sphere"));
  CHECK_FALSE(mentions_disks(md));
}

TEST_CASE("converge --dimension 3: every run it starts is 3D, and its record and report say so",
          "[cli][converge][3d]") {
  TempDir work("converge3d"), capture("converge3d_capture");
  const Outcome o = run_bijam("converge --dimension 3 --delta 0.5 --xs 0.3 -N 100 --contact "
                              "harmonic --seeds 1-2 --rates 3e-3,1e-3 --damping overdamped "
                              "--jobs 1 -o conv.h5 --json --quiet",
                              work.path, capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);

  // Two FIRE runs and two DEM runs at each of two rates, each of spheres.
  std::size_t parts = 0;
  for (const auto& e : fs::directory_iterator(work.path / "conv.h5.parts")) {
    INFO(e.path());
    ++parts;
    const hdf5::File f = hdf5::File::open(e.path().string());
    CHECK(dimension_attribute(f) == 3);
    CHECK(j1_positions(f) == std::pair<std::size_t, std::size_t>{100, 3});
  }
  CHECK(parts == 6);

  {
    const hdf5::File f = hdf5::File::open(work.file("conv.h5"));
    CHECK(dimension_attribute(f) == 3);
    const hdf5::Group runs = f.open_group("runs");
    REQUIRE(runs.links().size() == 6);
    for (const std::string& name : runs.links()) {
      INFO(name);
      const hdf5::Group run = runs.open_group(name);
      CHECK(dimension_attribute(run) == 3);
      CHECK(j1_positions(run).second == 3);
    }
    for (double phi : f.open_group("table").read_doubles("phi_J1")) {
      CHECK(phi > phi_low);
      CHECK(phi < phi_high);
    }
  }
  const std::string md = slurp(work.path / "conv" / "report.md");
  CHECK_THAT(md, Catch::Contains("N = 100 spheres (3D)") &&
                     Catch::Contains("FIRE once per seed on the same initial spheres") &&
                     Catch::Contains("--dimension 3"));
  CHECK_FALSE(mentions_disks(md));

  // A re-analysed record is still one of spheres.
  const Outcome re =
      run_bijam("reanalyse conv.h5 -o conv-paper.h5 --backbone paper", work.path, capture.path);
  INFO(re.err);
  REQUIRE(re.status == 0);
  const hdf5::File f = hdf5::File::open(work.file("conv-paper.h5"));
  CHECK(dimension_attribute(f) == 3);
}

TEST_CASE("reanalyse of a 3D run: the paper's classes at Z >= 5, 4, < 4 and the pruned k = 4 "
          "core, from the stored positions",
          "[cli][reanalysis][3d]") {
  const Inputs& in = inputs();
  // Both runs' J1 states: in FIRE's, minimised, the 3-core and the 4-core are the same spheres
  // here; in DEM's they are not, so the two tell the 3D core (k = 4) from the 2D one (k = 3).
  bool cores_differ = false;
  for (const char* name : {"dem.h5", "fire.h5"}) {
    INFO(name);
    const RunResult r = read_run_file(in.file(name));
    REQUIRE(r.state_j1);
    const FullState& s = *r.state_j1;
    REQUIRE(s.packing.dimension == 3);
    const Network net = contacts_of(s.packing, parameter_number(r, "contact_energy_floor"));
    // The contacts found here are the run's: the classes below are then checked on them.
    REQUIRE(net.z == s.z);
    // Spheres with Z = 4 are backbone under the 2D rule (Z >= 4) and marginal under the 3D
    // one: with none, the test could not tell the two apart.
    REQUIRE(std::count(net.z.begin(), net.z.end(), 4) > 0);
    const std::size_t n = net.z.size();
    const std::vector<bool> core = k_core(net, 4);
    cores_differ |= k_core(net, 3) != core;
    REQUIRE(s.cls_pruned.size() == n);
    REQUIRE(s.cls_z4.size() == n);
    for (std::size_t k = 0; k < n; ++k) {
      INFO("sphere " << k << ", Z = " << net.z[k]);
      CHECK((s.cls_pruned[k] == ParticleClass::Backbone) == core[k]);
      const ParticleClass paper = net.z[k] >= 5   ? ParticleClass::Backbone
                                  : net.z[k] == 4 ? ParticleClass::Marginal
                                                  : ParticleClass::Rattler;
      CHECK(s.cls_z4[k] == paper);
    }
  }
  CHECK(cores_differ);

  const RunResult run = read_run_file(in.file("fire.h5"));
  const FullState& j1 = *run.state_j1;
  std::size_t paper_backbone = 0, paper_large = 0;
  for (std::size_t k = 0; k < j1.z.size(); ++k) {
    paper_backbone += j1.z[k] >= 5;
    paper_large += j1.z[k] >= 5 && j1.packing.species[k] == Species::Large;
  }

  const Outcome o = run_bijam("reanalyse fire.h5 -o paper.h5 --backbone paper --json", in.dir.path,
                              in.capture.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  CHECK(j["dimension"] == 3);
  const RunResult paper = read_run_file(in.file("paper.h5"));
  CHECK(paper.composition.dimension == 3);
  REQUIRE(paper.transitions.count >= 1);
  // Where the re-analysis finds J1 at the same stored state, that state is rebuilt under the
  // new rule and its counts are those of Z >= 5.
  if (paper.transitions.phi_j1 == run.transitions.phi_j1) {
    REQUIRE(paper.state_j1);
    CHECK(paper.state_j1->cls == j1.cls_z4);
    CHECK(j["backbone_disks1"] == paper_backbone);
    CHECK(j["n_L1"].get<double>() ==
          Approx(static_cast<double>(paper_large) / static_cast<double>(run.composition.n_large))
              .epsilon(1e-12));
  } else {
    WARN("the re-analysis moved phi_J1: the rebuilt state's counts are not checked");
  }
  // Every stored state of the branch now follows the paper's fractions the run measured.
  const Trace* before = run.trace("decompression");
  const Trace* after = paper.trace("decompression");
  REQUIRE(before);
  REQUIRE(after);
  REQUIRE(before->states.size() == after->states.size());
  for (std::size_t k = 0; k < before->states.size(); ++k) {
    CHECK(after->states[k].n_large == before->states[k].z4_n_large);
    CHECK(after->states[k].n_small == before->states[k].z4_n_small);
  }

  const Outcome text =
      run_bijam("reanalyse fire.h5 -o pruned.h5 --backbone pruned", in.dir.path, in.capture.path);
  REQUIRE(text.status == 0);
  CHECK_THAT(text.out, Catch::Contains("spheres in a periodic cube") &&
                           Catch::Contains("backbone rule pruned") && Catch::Contains("F_0/d_L^2"));
}

TEST_CASE("diagram of a 3D sweep: the paper's claims not testable on spheres, phi_J1 the "
          "sweep's",
          "[cli][diagram][3d]") {
  const Inputs& in = inputs();
  const Outcome o = run_bijam("diagram sweep.h5 -o diagram --json", in.dir.path, in.capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  REQUIRE_FALSE(j["paper_claims"].empty());
  for (const auto& claim : j["paper_claims"]) {
    INFO(claim["id"]);
    CHECK(claim["verdict"] == "not testable");
    CHECK_THAT(claim["measured"].get<std::string>(), Catch::Contains("spheres (--dimension 3)"));
  }
  double highest = 0.0;
  for (const TableRow& row : read_sweep_file(in.file("sweep.h5")).rows)
    highest = std::max(highest, row.number("phi_J1"));
  CHECK(highest > phi_low);
  CHECK(highest < phi_high);
  bool found = false;
  for (const auto& line : j["findings"])
    if (line.get<std::string>().rfind("maximum of phi_J1: ", 0) == 0) {
      found = true;
      CHECK(std::stod(line.get<std::string>().substr(19)) == Approx(highest).margin(6e-6));
    }
  CHECK(found);
}
