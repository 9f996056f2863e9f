// `bijam compare` through the real executable: two small real sweeps (FIRE and DEM) and a
// single run file, planted sweeps whose differences are known, and refusals (no common
// point, files that are not bijam results or of another schema) that leave no folder.
#include "cli_support.hpp"
#include "io/hdf5_file.hpp"
#include "sweeps/sweep_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace bijam::test;

namespace {

const char* fire_grid = R"(backend = "fire"
N = 64
delta = [0.5, 0.8]
xs = [0.3, 0.5]
realisations = 2
[options]
contact = "harmonic"
phi-step = 0.01
)";

// One more composition than the FIRE grid: a point that only one file has.
const char* dem_grid = R"(backend = "dem"
N = 64
delta = [0.5, 0.8]
xs = [0.3, 0.5, 0.7]
realisations = 2
[options]
contact = "harmonic"
rate = 3e-3
damping = "overdamped"
)";

// Rows of a sweep over deltas x {0.3, 0.5} x seeds 1-3, with phi_J1 = 0.84 + 0.001 seed +
// 0.01 delta, plus `shift` at (0.8, 0.3), and two transitions at (0.5, 0.5) if `two`.
// failed: every packing failed (no phi_J), as a sweep whose runs all crashed.
void write_planted(const std::string& path, const std::vector<double>& deltas, double shift,
                   bool two, bool failed = false) {
  std::vector<bijam::TableRow> rows;
  std::size_t task = 0;
  for (double delta : deltas)
    for (double xs : {0.3, 0.5})
      for (int seed = 1; seed <= 3; ++seed) {
        bijam::TableRow r;
        r.task = task++;
        r.status = failed ? "failed" : "ok";
        r.error = failed ? "planted failure" : "";
        const bool second = two && delta == 0.5 && xs == 0.5;
        const double phi =
            0.84 + 0.001 * seed + 0.01 * delta + (delta == 0.8 && xs == 0.3 ? shift : 0.0);
        r.values = {{"backend", std::string("fire")},
                    {"contact", std::string("harmonic")},
                    {"delta", delta},
                    {"xs_requested", xs},
                    {"xs", xs},
                    {"fn", xs / (xs + (1 - xs) * delta * delta)},
                    {"N", std::int64_t{64}},
                    {"seed", std::int64_t{seed}},
                    {"transitions", std::int64_t{failed ? 0 : (second ? 2 : 1)}}};
        if (!failed)
          r.values.emplace_back("phi_J1", phi);
        if (second && !failed)
          r.values.emplace_back("phi_J2", phi + 0.03);
        rows.push_back(std::move(r));
      }
  bijam::SweepHeader h;
  h.grid_text = "# planted by test_compare_cli\n";
  h.grid_hash = "0123456789abcdef";
  h.grid_path = "planted.toml";
  h.backend = "fire";
  h.shard = "all";
  h.grid_tasks = rows.size();
  bijam::write_sweep_file(path, h, rows);
}

std::vector<std::string> table_rows(const std::string& md) {
  std::vector<std::string> rows;
  std::size_t start = 0;
  while (start < md.size()) {
    std::size_t end = md.find('\n', start);
    if (end == std::string::npos)
      end = md.size();
    const std::string line = md.substr(start, end - start);
    if (line.rfind("| 0.", 0) == 0)
      rows.push_back(line);
    start = end + 1;
  }
  return rows;
}

bool is_png(const fs::path& p) {
  const std::string s = slurp(p);
  return s.size() > 8 && s.compare(1, 3, "PNG") == 0;
}

} // namespace

TEST_CASE("Two small real sweeps, and a run file against a sweep", "[compare][cli]") {
  TempDir work("compare"), capture("compare_capture");
  std::ofstream(work.file("fire.toml")) << fire_grid;
  std::ofstream(work.file("dem.toml")) << dem_grid;
  REQUIRE(
      run_bijam("sweep fire.toml -o fire.h5 --jobs 2 --quiet", work.path, capture.path).status ==
      0);
  REQUIRE(run_bijam("sweep dem.toml -o dem.h5 --jobs 2 --quiet", work.path, capture.path).status ==
          0);

  const Outcome o = run_bijam("compare dem.h5 fire.h5 -o cross", work.path, capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("4 common grid point(s), 2 only in A, 0 only in B"));
  CHECK_THAT(o.out, Catch::Contains("max |dphi_J1|"));
  const std::string md = slurp(work.path / "cross" / "report.md");
  CHECK(table_rows(md).size() == 4);
  for (const char* point : {"| 0.5 | 0.3 |", "| 0.5 | 0.5 |", "| 0.8 | 0.3 |", "| 0.8 | 0.5 |"})
    CHECK_THAT(md, Catch::Contains(point));
  CHECK_THAT(md, Catch::Contains("rate 0.003"));
  CHECK(is_png(work.path / "cross" / "delta_phi.png"));
  CHECK(fs::file_size(work.path / "cross" / "delta_phi.png") > 1000);
  CHECK(fs::file_size(work.path / "cross" / "crosscheck.dat") > 0);

  // A single run is a one-point input.
  REQUIRE(run_bijam("run --backend fire --delta 0.5 --xs 0.3 -N 64 --seed 1 --contact harmonic "
                    "--phi-step 0.01 -o one.h5",
                    work.path, capture.path)
              .status == 0);
  const Outcome one = run_bijam("compare one.h5 fire.h5 -o cross", work.path, capture.path);
  INFO(one.out << one.err);
  REQUIRE(one.status == 0);
  CHECK_THAT(one.out, Catch::Contains("1 common grid point(s), 0 only in A, 3 only in B"));
  CHECK(table_rows(slurp(work.path / "cross" / "report.md")).size() == 1);
  // The zero line is plotted as a curve, so autoscaling keeps it in range.
  CHECK_THAT(slurp(work.path / "cross" / "delta_phi.gp"),
             Catch::Contains("plot 0 with lines lt -1 lw 1 notitle"));
}

TEST_CASE("Planted differences are reported, worst first", "[compare][cli]") {
  TempDir work("compare_planted"), capture("compare_planted_capture");
  write_planted(work.file("a.h5"), {0.5, 0.8}, 0.0, false);
  write_planted(work.file("b.h5"), {0.5, 0.8}, 0.004, true);
  const Outcome o = run_bijam("compare a.h5 b.h5 -o cross", work.path, capture.path);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("max |dphi_J1| = 0.00400 at delta = 0.8, X_S = 0.3"));
  CHECK_THAT(o.out, Catch::Contains("transition counts differ at 1 point(s)"));
  const std::vector<std::string> rows = table_rows(slurp(work.path / "cross" / "report.md"));
  REQUIRE(rows.size() == 4);
  // The count mismatch first (every seed differs), then the largest phi_J1 difference,
  // exact per seed, so paired with no spread.
  CHECK_THAT(rows[0], Catch::StartsWith("| 0.5 | 0.5 |"));
  CHECK_THAT(rows[0], Catch::Contains("3 seed(s) differ"));
  CHECK_THAT(rows[1], Catch::StartsWith("| 0.8 | 0.3 |"));
  CHECK_THAT(rows[1], Catch::Contains("-0.00400 ± 0.00000"));
  CHECK_THAT(rows[2], Catch::Contains("+0.00000 ± 0.00000"));
  CHECK_THAT(rows[3], Catch::Contains("agree"));

  // The same comparison again replaces the report; a folder that is not one is refused.
  CHECK(run_bijam("compare a.h5 b.h5 -o cross", work.path, capture.path).status == 0);
  fs::create_directories(work.path / "mine");
  std::ofstream(work.file("mine/notes.txt")) << "keep\n";
  const Outcome refused = run_bijam("compare a.h5 b.h5 -o mine", work.path, capture.path);
  CHECK(refused.status == 2);
  CHECK(lines(refused.err) == 1);
  CHECK(slurp(work.path / "mine" / "notes.txt") == "keep\n");
}

TEST_CASE("No common grid point, or not a bijam result: exit 2 and no folder", "[compare][cli]") {
  TempDir work("compare_bad"), capture("compare_bad_capture");
  write_planted(work.file("a.h5"), {0.5, 0.8}, 0.0, false);
  write_planted(work.file("far.h5"), {0.3}, 0.0, false);
  std::ofstream(work.file("notes.txt")) << "delta xs phi\n0.5 0.3 0.84\n";
  {
    bijam::hdf5::File f = bijam::hdf5::File::create(work.file("other.h5"));
    f.set_string("program", "someone-else");
    f.close();
  }
  {
    bijam::hdf5::File f = bijam::hdf5::File::create(work.file("oldrun.h5"));
    f.set_string("program", "bijam");
    f.set_int64("schema_version", 0);
    f.close();
  }
  {
    bijam::hdf5::File f = bijam::hdf5::File::create(work.file("study.h5"));
    f.set_string("program", "bijam");
    f.set_string("kind", "convergence");
    f.close();
  }
  write_planted(work.file("oldsweep.h5"), {0.5, 0.8}, 0.0, false);
  {
    bijam::hdf5::File f =
        bijam::hdf5::File::open(work.file("oldsweep.h5"), bijam::hdf5::Access::ReadWrite);
    f.set_int64("schema", 0);
    f.close();
  }
  for (const char* other :
       {"far.h5", "notes.txt", "other.h5", "oldrun.h5", "study.h5", "oldsweep.h5", "none.h5"}) {
    INFO(other);
    const Outcome o =
        run_bijam(std::string("compare a.h5 ") + other + " -o cross", work.path, capture.path);
    INFO(o.err);
    CHECK(o.status == 2);
    CHECK(lines(o.err) == 1);
    CHECK(o.out.empty());
    CHECK_FALSE(fs::exists(work.path / "cross"));
  }
  const Outcome far = run_bijam("compare a.h5 far.h5 -o cross", work.path, capture.path);
  CHECK_THAT(far.err, Catch::Contains("no grid point"));
}

TEST_CASE("Sweeps whose packings all failed: nothing to compare, exit 2, no folder",
          "[compare][cli]") {
  TempDir work("compare_failed"), capture("compare_failed_capture");
  write_planted(work.file("a.h5"), {0.5, 0.8}, 0.0, false, true);
  write_planted(work.file("b.h5"), {0.5, 0.8}, 0.0, false, true);
  const Outcome o = run_bijam("compare a.h5 b.h5 -o cross", work.path, capture.path);
  INFO(o.out << o.err);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("nothing to compare"));
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(work.path / "cross"));
}
