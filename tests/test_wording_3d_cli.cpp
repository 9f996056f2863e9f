// What bijam writes about a 3D sweep or run in words and units (issue 26): a sweep's table
// says spheres, F_0/d_L^2 and delta^3 and has a `dimension` column of 3, the diagram of a
// paper-rule sweep says Z >= 5 and draws the N_S/N_L lines and f_n of spheres, the fractions
// plot names the 3D rules, and a diagram of disks pooled with spheres is refused. A 2D sweep's
// table keeps the words and columns it had before 3D.
#include "io/hdf5_file.hpp"
#include "io/run_record.hpp"
#include "sweeps/results_table.hpp"
#include "sweeps/sweep_file.hpp"

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace bijam;
using namespace bijam::test;

namespace {

// Enough spheres for a periodic cube twice the interaction range at every point; the paper's
// rule, so that the diagram's and the plot's backbone is the Z >= d + 2 class.
const char* sphere_grid =
    "backend = \"fire\"\nN = 128\ndelta = [0.5, 0.7]\nxs = [0.3, 0.5]\n"
    "[options]\ncontact = \"harmonic\"\ndimension = 3\nbackbone = \"paper\"\n";

// The inputs, made once: a 3D paper-rule sweep, a 2D sweep, a 3D run under the pruned rule.
struct Inputs {
  TempDir dir{"wording3d"};
  TempDir capture{"wording3d_capture"};
  Inputs() {
    write(dir.path / "spheres.toml", sphere_grid);
    write(dir.path / "disks.toml", small_diagram_grid);
    for (const char* args :
         {"sweep spheres.toml -o spheres.h5 --jobs 1 --quiet",
          "sweep disks.toml -o disks.h5 --jobs 1 --quiet",
          "run --dimension 3 --delta 0.5 --xs 0.3 -N 128 --contact harmonic --seed 1 --quiet "
          "-o run3.h5"}) {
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

// One string attribute of a dataset ("/table/P1/units"), as h5dump prints it unwrapped.
std::string dataset_attribute(const std::string& h5, const std::string& path) {
  const std::string listing = h5 + ".attribute.txt";
  const std::string cmd = "h5dump -w 0 -a '" + path + "' '" + h5 + "' > '" + listing + "'";
  if (std::system(cmd.c_str()) != 0)
    return "(no attribute " + path + ")";
  const std::string text = slurp(listing);
  fs::remove(listing);
  const auto at = text.find("(0): \"");
  if (at == std::string::npos)
    return "(unreadable " + path + ")";
  const auto open = at + 6;
  return text.substr(open, text.find('"', open) - open);
}

std::vector<std::string> csv_header(const std::string& csv) {
  std::vector<std::string> names;
  std::istringstream line(csv.substr(0, csv.find('\n')));
  for (std::string name; std::getline(line, name, ',');)
    names.push_back(name);
  return names;
}

// The text of report.md from a heading to the next one of the same level.
std::string section(const std::string& md, const std::string& heading) {
  const auto at = md.find(heading + "\n");
  if (at == std::string::npos)
    return {};
  const auto level = heading.substr(0, heading.find(' ') + 1);
  const auto end = md.find("\n" + level, at + heading.size());
  return md.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

} // namespace

TEST_CASE("a 3D sweep's table: spheres, F_0/d_L^2, delta^3 and a dimension column of 3",
          "[cli][sweep][3d]") {
  const Inputs& in = inputs();
  const std::string h5 = in.file("spheres.h5");
  CHECK(dataset_attribute(h5, "/table/P1/units") == "F_0/d_L^2");
  CHECK(dataset_attribute(h5, "/table/P2/units") == "F_0/d_L^2");
  CHECK(dataset_attribute(h5, "/table/N/description") == "number of spheres");
  CHECK(dataset_attribute(h5, "/table/xs/description") ==
        "realised X_S = N_S delta^3 / (N_L + N_S delta^3)");
  CHECK(dataset_attribute(h5, "/table/isostatic_contacts1/description") ==
        "3 N' - 2, the contacts of an isostatic periodic packing at phi_J1");
  CHECK(dataset_attribute(h5, "/table/dn_S/description") ==
        "n_S2 - n_S1, the small spheres' jump at the second transition");
  CHECK(dataset_attribute(h5, "/table/dimension/units") == "1");

  const hdf5::File f = hdf5::File::open(h5);
  const hdf5::Group table = f.open_group("table");
  REQUIRE(table.has("dimension"));
  const std::vector<std::int64_t> d = table.read_int64s("dimension");
  REQUIRE(d.size() == 4);
  CHECK(std::all_of(d.begin(), d.end(), [](std::int64_t x) { return x == 3; }));
  CHECK_THAT(table.get_string("columns"), Catch::Contains(",minimiser,dimension,delta,"));
  // Read back, the rows keep their dimension.
  CHECK(table_dimension(read_sweep_file(h5).rows) == 3);

  // `bijam table` prints the column too, with the rows' value.
  const Outcome csv = run_bijam("table --csv spheres.h5", in.dir.path, in.capture.path);
  REQUIRE(csv.status == 0);
  const std::vector<std::string> header = csv_header(csv.out);
  const auto column = std::find(header.begin(), header.end(), "dimension");
  REQUIRE(column != header.end());
  CHECK(header.size() == table_columns(3).size());
  const auto at = static_cast<std::size_t>(column - header.begin());
  std::istringstream lines(csv.out);
  std::string line;
  std::getline(lines, line); // the header
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');)
      cells.push_back(cell);
    REQUIRE(cells.size() > at);
    CHECK(cells[at] == "3");
    ++rows;
  }
  CHECK(rows == 4);
}

TEST_CASE("a 2D sweep's table: no dimension column, the units and words of disks", "[cli][sweep]") {
  const Inputs& in = inputs();
  const std::string h5 = in.file("disks.h5");
  CHECK(dataset_attribute(h5, "/table/P1/units") == "F_0/d_L");
  CHECK(dataset_attribute(h5, "/table/N/description") == "number of disks");
  CHECK(dataset_attribute(h5, "/table/dn_S/description") ==
        "n_S2 - n_S1, the small disks' jump at the second transition");
  const hdf5::File f = hdf5::File::open(h5);
  const hdf5::Group table = f.open_group("table");
  CHECK_FALSE(table.has("dimension"));
  CHECK_THAT(table.get_string("columns"), Catch::Contains(",minimiser,delta,"));
  CHECK(table_dimension(read_sweep_file(h5).rows) == 2);

  const Outcome csv = run_bijam("table --csv disks.h5", in.dir.path, in.capture.path);
  REQUIRE(csv.status == 0);
  const std::vector<std::string> header = csv_header(csv.out);
  CHECK(std::find(header.begin(), header.end(), "dimension") == header.end());
  CHECK(header.size() == table_columns(2).size());
}

TEST_CASE("a failed 3D task's row carries the grid's dimension into the table", "[sweep][3d]") {
  TempDir dir("wording3d_failed");
  Grid grid;
  grid.n = 64;
  grid.options = {{"contact", "harmonic"}, {"dimension", "3"}};
  Task task;
  task.delta = 0.5;
  task.composition = 0.5;
  task.seed = 1;
  const std::vector<TableRow> rows = {row_from_failure(task, grid, "it failed")};
  CHECK(table_dimension(rows) == 3);
  {
    hdf5::File f = hdf5::File::create(dir.file("t.h5"));
    hdf5::Group g = f.create_group("table");
    write_table(g, rows);
    f.close();
  }
  CHECK(dataset_attribute(dir.file("t.h5"), "/table/N/description") == "number of spheres");
  const hdf5::File f = hdf5::File::open(dir.file("t.h5"));
  CHECK(f.open_group("table").read_int64s("dimension") == std::vector<std::int64_t>{3});
  // A grid of disks names no dimension: its failed row has none, its table no such column.
  grid.options = {{"contact", "harmonic"}};
  CHECK(table_dimension({row_from_failure(task, grid, "it failed")}) == 2);
}

TEST_CASE("diagram of a 3D paper-rule sweep: Z >= 5, spheres, the N_S/N_L and f_n of spheres",
          "[cli][diagram][3d]") {
  const Inputs& in = inputs();
  const Outcome o =
      run_bijam("diagram spheres.h5 -o diagram --quiet", in.dir.path, in.capture.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  const fs::path dir = in.dir.path / "diagram";
  const std::string md = slurp(dir / "report.md");
  const std::string sensitivity =
      section(md, "### Definition sensitivity of the second transition");
  CHECK_THAT(sensitivity, Catch::Contains("| Z >= 5 (the runs') |") &&
                              Catch::Contains("these runs are of spheres") &&
                              Catch::Contains("emerging point (X_S*, delta*) ~ (0.21, 0.22)"));
  CHECK_THAT(md, !Catch::Contains("Z >= 4"));
  const std::string figures = section(md, "## Figures");
  CHECK_THAT(figures, Catch::Contains("small (b) spheres in the backbone (Z >= 5)") &&
                          Catch::Contains("Furnas' 3D model") && !Catch::Contains("disk") &&
                          !Catch::Contains("2D"));
  CHECK_THAT(md, Catch::Contains("### Furnas' 3D limits (spheres)") &&
                     Catch::Contains("f_n delta^3 / (1 - f_n + f_n delta^3)"));
  for (const char* script : {"fig2_fractions.gp", "figS3_overlap.gp", "figS4_furnas.gp"}) {
    INFO(script);
    const std::string gp = slurp(dir / script);
    CHECK_THAT(gp, !Catch::Contains("disk") && !Catch::Contains("2D"));
  }
  CHECK_THAT(slurp(dir / "fig2_fractions.gp"), Catch::Contains("large spheres in the backbone"));
  CHECK_THAT(slurp(dir / "furnas.dat"), Catch::Contains("Furnas' 3D (spheres) limits"));
  CHECK_THAT(slurp(dir / "iso.dat"), Catch::Contains("X_S = r delta^3 / (1 + r delta^3)"));

  // points.dat: 1 delta, 2 X_S, 3 f_n, 5 f_n realised, 6 N_S/N_L, by the volumes of spheres.
  const auto rows = dat_rows(slurp(dir / "points.dat"));
  REQUIRE(rows.size() == 4);
  for (const auto& r : rows) {
    const double delta = r[0], xs = r[1], d3 = delta * delta * delta;
    INFO("delta " << delta << ", X_S " << xs);
    CHECK(r[2] == Approx(xs / (xs + (1.0 - xs) * d3)).epsilon(1e-6));
    CHECK(r[5] == Approx(xs / ((1.0 - xs) * d3)).epsilon(1e-6));
    // 128 spheres realise the requested composition to within one sphere.
    CHECK(std::abs(r[4] - r[2]) < 1.0 / 128);
  }
}

TEST_CASE("diagram refuses sweeps of disks pooled with sweeps of spheres, naming both",
          "[cli][diagram][3d]") {
  const Inputs& in = inputs();
  for (const char* args : {"diagram disks.h5 spheres.h5 -o mixed --quiet",
                           "diagram spheres.h5 disks.h5 -o mixed --quiet"}) {
    INFO(args);
    const Outcome o = run_bijam(args, in.dir.path, in.capture.path);
    CHECK(o.status == 2);
    CHECK(line_count(o.err) == 1);
    CHECK_THAT(o.err, Catch::Contains("spheres.h5 holds 3D runs (spheres)") &&
                          Catch::Contains("disks.h5 holds 2D runs (disks)") &&
                          Catch::Contains("only sweeps of one dimension can be pooled"));
    CHECK_FALSE(fs::exists(in.dir.path / "mixed"));
  }
}

TEST_CASE("the fractions plot of a 3D run names the 3D rules: Z < 4 removed, Z >= 5",
          "[cli][render][3d]") {
  const Inputs& in = inputs();
  struct Case {
    const char *args, *gp, *rule;
  };
  for (const Case& c : {Case{"render run3.h5 --fractions -o pruned3.png --quiet", "pruned3.gp",
                             "rigid cluster (pruned: Z < 4 removed)"},
                        Case{"render spheres.h5 --task 0 --fractions -o paper3.png --quiet",
                             "paper3.gp", "backbone (Z ≥ 5)"},
                        Case{"render disks.h5 --task 0 --fractions -o pruned2.png --quiet",
                             "pruned2.gp", "rigid cluster (pruned: Z < 3 removed)"}}) {
    INFO(c.args);
    const Outcome o = run_bijam(c.args, in.dir.path, in.capture.path);
    INFO(o.err);
    REQUIRE(o.status == 0);
    const std::string gp = slurp(in.dir.path / c.gp);
    CHECK_THAT(gp, Catch::Contains(c.rule));
    const bool spheres = std::string(c.gp).find('3') != std::string::npos;
    CHECK_THAT(gp, Catch::Contains(spheres ? "no sphere is in the" : "no disk is in the"));
    if (spheres)
      CHECK_THAT(gp, !Catch::Contains("Z ≥ 4") && !Catch::Contains("Z < 3"));
  }
}

TEST_CASE("help names both dimensions' thresholds, and a re-analysed 3D run's note counts spheres",
          "[cli][3d]") {
  const Inputs& in = inputs();
  const Outcome top = run_bijam("--help", in.dir.path, in.capture.path);
  CHECK_THAT(top.out, Catch::Contains("disks in 2D and spheres in 3D"));
  const Outcome run = run_bijam("run --help", in.dir.path, in.capture.path);
  CHECK_THAT(run.out, Catch::Contains("Z < 4 for spheres") &&
                          Catch::Contains("Z >= 5 for spheres") &&
                          Catch::Contains("spheres in 3D"));
  const Outcome analyse = run_bijam("analyse --help", in.dir.path, in.capture.path);
  CHECK_THAT(analyse.out, Catch::Contains("k = 4 for spheres") &&
                              Catch::Contains("Z >= 5 for spheres") &&
                              Catch::Contains("energy per particle"));

  const Outcome o = run_bijam("reanalyse run3.h5 -o all3.h5 --ns-fraction all --quiet", in.dir.path,
                              in.capture.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  const RunResult r = read_run_file(in.file("all3.h5"));
  const auto note = std::find_if(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.starts_with("transitions re-located");
  });
  REQUIRE(note != r.warnings.end());
  CHECK_THAT(*note, Catch::Contains("n_S of all spheres"));
}

TEST_CASE("reanalyse of a 3D sweep prints and stores its note in the words of spheres",
          "[cli][reanalyse][3d]") {
  const Inputs& in = inputs();
  const Outcome o = run_bijam("reanalyse spheres.h5 -o spheres-all.h5 --ns-fraction all",
                              in.dir.path, in.capture.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("n_S of all spheres") && !Catch::Contains("disks"));
  // The note also lands in the re-analysed sweep's grid text, which `table` and `diagram` show.
  CHECK_THAT(read_sweep_file(in.file("spheres-all.h5")).header.grid_text,
             Catch::Contains("n_S of all spheres"));
}
