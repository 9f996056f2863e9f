// The units and descriptions that run and analysis files carry on every dataset, in the words
// of the packing's dimension (io/dimension_words.hpp, issue 26): a 3D file's pressure is in
// F_0/d_L^2, its phi a sum of sphere volumes, its classes the 3D ones (Z < 4, Z = 4, Z >= 5, the
// k = 4 core); a 2D file says what it said before 3D, to the byte.
#include "backbone/packing_analysis.hpp"
#include "backends/run_packing.hpp"
#include "io/analysis_file.hpp"
#include "io/dimension_words.hpp"
#include "io/parameter_units.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/contact_law.hpp"
#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

using namespace bijam;
using bijam::test::TempDir;
namespace fs = std::filesystem;

namespace {

// Every `units` and `description` attribute of the file, by the path of what carries it
// ("/traces/decompression/P/units"), as h5dump reads them (unwrapped: -w 0).
std::map<std::string, std::string> documentation(const std::string& h5) {
  const std::string listing = h5 + ".txt";
  std::map<std::string, std::string> out;
  if (std::system(("h5dump -A -w 0 '" + h5 + "' > '" + listing + "'").c_str()) != 0)
    return out;
  std::ifstream in(listing);
  std::vector<std::string> path; // the open GROUP / DATASET / ATTRIBUTE names
  std::vector<bool> named;       // whether each open block pushed a name
  std::string attribute;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos)
      continue;
    const std::string text = line.substr(first);
    if (text.rfind("GROUP \"", 0) == 0 || text.rfind("DATASET \"", 0) == 0 ||
        text.rfind("ATTRIBUTE \"", 0) == 0) {
      const auto open = text.find('"') + 1;
      const std::string name = text.substr(open, text.find('"', open) - open);
      path.push_back(name == "/" ? "" : name);
      named.push_back(true);
      if (text.rfind("ATTRIBUTE", 0) == 0)
        attribute = name;
    } else if (text.back() == '{') {
      named.push_back(false);
    } else if (text[0] == '}' && !named.empty()) {
      if (named.back())
        path.pop_back();
      named.pop_back();
    } else if ((attribute == "units" || attribute == "description") &&
               text.rfind("(0): \"", 0) == 0) {
      std::string where;
      for (const std::string& p : path)
        where += (p.empty() ? "" : "/") + p;
      out[where] = text.substr(6, text.rfind('"') - 6);
      attribute.clear();
    }
  }
  fs::remove(listing);
  return out;
}

RunResult small_run(int dimension) {
  RunRequest request;
  // Enough spheres for a periodic cube twice the interaction range at phi_max.
  request.composition = composition_from_xs(0.5, 0.3, dimension == 3 ? 100 : 32, dimension);
  request.seed = 1;
  if (dimension == 3) {
    request.phi0 = RunRequest::sphere_phi0;
    request.phi_max = RunRequest::sphere_phi_max;
  }
  return run_packing(request, FireSettings{});
}

AnalysisRecord analysis_of(const RunResult& r) {
  AnalysisRecord record;
  record.input = "a run";
  record.input_format = "bijam";
  record.contact = r.contact;
  record.rule = "pruned";
  AnalysedState s;
  s.name = "input";
  s.analysis = analyse_packing(r.state_j1->packing, contact_law_from_name(r.contact),
                               NetworkOptions{}, 1e-16);
  record.states.push_back(s);
  return record;
}

// Words a 3D file must not use, and a 2D one must not use in their place.
const std::vector<std::string> words_2d = {"disk",       "area",     "Z < 3",   "Z = 3", "Z >= 4",
                                           "k = 3 core", "2 N' - 1", "delta^2", "(x, y)"};
const std::vector<std::string> words_3d = {"sphere",   "volume",  "Z < 4",
                                           "Z = 4",    "Z >= 5",  "k = 4 core",
                                           "3 N' - 2", "delta^3", "(x, y, z)"};

void check_words(const std::map<std::string, std::string>& docs,
                 const std::vector<std::string>& banned) {
  for (const auto& [where, text] : docs) {
    INFO(where << ": " << text);
    for (const std::string& w : banned)
      CHECK(text.find(w) == std::string::npos);
    // A pressure's unit is never the other dimension's.
    CHECK(text != (banned == words_2d ? "F_0/d_L" : "F_0/d_L^2"));
  }
}

} // namespace

TEST_CASE("the words of each dimension", "[units][three_dimensions]") {
  const DimensionWords& two = dimension_words(2);
  const DimensionWords& three = dimension_words(3);
  CHECK(two.pressure == "F_0/d_L");
  CHECK(three.pressure == "F_0/d_L^2");
  CHECK(two.xy == "(x, y)");
  CHECK(three.xy == "(x, y, z)");
  CHECK((two.core == 3 && two.marginal == 3 && two.rigid == 4));
  CHECK((three.core == 4 && three.marginal == 4 && three.rigid == 5));
  CHECK(three.isostatic == "3 N' - 2");
  CHECK(in_words("sum of {disk} {areas} / box {area}, {disks} in a {square} box", two) ==
        "sum of disk areas / box area, disks in a square box");
  CHECK(in_words("sum of {disk} {areas} / box {area}, {disks} in a {square} box", three) ==
        "sum of sphere volumes / box volume, spheres in a cubic box");
  CHECK(in_words("no placeholder", three) == "no placeholder");
  CHECK_THROWS(dimension_words(4));
}

TEST_CASE("units of parameters and summary keys follow the physics in 3D",
          "[units][three_dimensions]") {
  // Pressures are forces per (d - 1)-area ...
  CHECK(parameter_units("pressure_threshold", 3) == "F_0/d_L^2");
  CHECK(parameter_units("gas_pressure_below_j1", 3) == "F_0/d_L^2");
  CHECK(parameter_units("pressure_threshold") == "F_0/d_L");
  CHECK(summary_key_doc("P1", 3).units == "F_0/d_L^2");
  CHECK(summary_key_doc("P2", 2).units == "F_0/d_L");
  // ... while the contact constants and energies keep their units: the laws are the same.
  CHECK(parameter_units("k", 3) == "F_0/d_L");
  CHECK(parameter_units("E_star", 3) == "F_0/d_L^2");
  CHECK(parameter_units("energy_threshold", 3) == "F_0 d_L");
  CHECK(summary_key_doc("E1", 3).units == "F_0 d_L");
  CHECK(summary_key_doc("N", 3).description == "number of spheres");
  CHECK(summary_key_doc("isostatic_contacts1", 3).description ==
        "3 N' - 2, the contacts of an isostatic periodic packing at phi_J1");
  CHECK(analysis_key_doc("z4_marginal_S", 3).description ==
        "small marginal spheres (Z = 4; none under the pruned rule) under the z4 rule (the "
        "paper's Z >= 5)");
}

TEST_CASE("a 3D run file and its analysis are described in 3D words", "[units][three_dimensions]") {
  const TempDir dir("units_3d");
  const RunResult r = small_run(3);
  REQUIRE(r.state_j1);
  write_run_file(dir.file("run.h5"), r);
  const auto docs = documentation(dir.file("run.h5"));
  REQUIRE(docs.size() > 40);
  CHECK(docs.at("/traces/decompression/P/units") == "F_0/d_L^2");
  CHECK(docs.at("/traces/decompression/phi/description") ==
        "packing fraction, sum of sphere volumes / box volume");
  CHECK(docs.at("/traces/decompression/E/description") ==
        "elastic energy per sphere (minimised energy for fire)");
  CHECK(docs.at("/traces/decompression/pruned_n_L/description") ==
        "N_L^c / N_L under the pruned rule (rigid cluster, iterative removal of Z < 4)");
  CHECK(docs.at("/traces/decompression/z4_n_L/description") ==
        "N_L^c / N_L under the z4 rule (the paper's class Z >= 5)");
  CHECK(docs.at("/states/J1/class_z4/description") ==
        "0 rattler (Z < 4), 1 marginal (Z = 4), 2 backbone (Z >= 5): the paper's classes");
  CHECK(docs.at("/states/J1/class_pruned/description") ==
        "0 rattler, 2 backbone under the pruned rule (k = 4 core; it has no marginal class)");
  CHECK(docs.at("/states/J1/positions/description") ==
        "sphere centres, one row (x, y, z) per sphere; not wrapped into the box: a centre may "
        "lie outside [0, box), x mod box is its image inside");
  check_words(docs, words_2d);
  // The units groups beside /result and /parameters are attributes, read back in-process.
  const hdf5::File f = hdf5::File::open(dir.file("run.h5"));
  CHECK(f.open_group("result").open_group("units").get_string("P1") == "F_0/d_L^2");

  write_analysis_file(dir.file("analysis.h5"), analysis_of(r));
  const auto adocs = documentation(dir.file("analysis.h5"));
  REQUIRE(adocs.size() > 40);
  CHECK(adocs.at("/analysis/input/P/units") == "F_0/d_L^2");
  CHECK(adocs.at("/analysis/input/box/description") == "side of the periodic cubic box");
  CHECK(adocs.at("/analysis/input/xs/description") ==
        "realised X_S = N_S delta^3 / (N_L + N_S delta^3)");
  CHECK(adocs.at("/analysis/input/pruned_isostatic_contacts/description") ==
        "3 N' - 2, the contacts of an isostatic periodic backbone under the pruned rule (k = 4 "
        "core)");
  CHECK(adocs.at("/states/input/class_z4/description") ==
        "0 rattler (Z < 4), 1 marginal (Z = 4), 2 backbone (Z >= 5): the paper's classes");
  check_words(adocs, words_2d);
}

TEST_CASE("a 2D run file and its analysis keep the words they had before 3D",
          "[units][three_dimensions]") {
  const TempDir dir("units_3d");
  const RunResult r = small_run(2);
  REQUIRE(r.state_j1);
  write_run_file(dir.file("run.h5"), r);
  const auto docs = documentation(dir.file("run.h5"));
  REQUIRE(docs.size() > 40);
  CHECK(docs.at("/traces/decompression/P/units") == "F_0/d_L");
  CHECK(docs.at("/traces/decompression/phi/description") ==
        "packing fraction, sum of disk areas / box area");
  CHECK(docs.at("/traces/decompression/pruned_n_L/description") ==
        "N_L^c / N_L under the pruned rule (rigid cluster, iterative removal of Z < 3)");
  CHECK(docs.at("/states/J1/class_z4/description") ==
        "0 rattler (Z < 3), 1 marginal (Z = 3), 2 backbone (Z >= 4): the paper's classes");
  CHECK(docs.at("/states/J1/class_pruned/description") ==
        "0 rattler, 2 backbone under the pruned rule (k = 3 core; it has no marginal class)");
  CHECK(docs.at("/states/J1/positions/description") ==
        "disk centres, one row (x, y) per disk; not wrapped into the box: a centre may lie "
        "outside [0, box), x mod box is its image inside");
  CHECK(docs.at("/states/J1/radii/description") == "disk radii (r_L = 1/2, r_S = delta/2)");
  check_words(docs, words_3d);

  write_analysis_file(dir.file("analysis.h5"), analysis_of(r));
  const auto adocs = documentation(dir.file("analysis.h5"));
  REQUIRE(adocs.size() > 40);
  CHECK(adocs.at("/analysis/input/P/units") == "F_0/d_L");
  CHECK(adocs.at("/analysis/input/box/description") == "side of the periodic square box");
  CHECK(adocs.at("/analysis/input/xs/description") ==
        "realised X_S = N_S delta^2 / (N_L + N_S delta^2)");
  CHECK(adocs.at("/analysis/input/pruned_marginal_L/description") ==
        "large marginal disks (Z = 3; none under the pruned rule) under the pruned rule (k = 3 "
        "core)");
  CHECK(adocs.at("/analysis/input/z4_isostatic_contacts/description") ==
        "2 N' - 1, the contacts of an isostatic periodic backbone under the z4 rule (the paper's "
        "Z >= 4)");
  check_words(adocs, words_3d);
}
