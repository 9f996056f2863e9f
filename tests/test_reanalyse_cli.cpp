// `bijam reanalyse` and `bijam equivalence` through the real executable.
#include "cli_support.hpp"

#include <catch2/catch.hpp>

using namespace bijam::test;

TEST_CASE("reanalyse a run and a sweep; never its input, never an existing file",
          "[reanalysis][cli]") {
  TempDir dir("reanalyse");
  TempDir cap("reanalyse_capture");
  REQUIRE(run_bijam("run --backend fire --delta 0.15 --xs 0.1 -N 200 --seed 2 --backbone paper "
                    "--quiet -o run.h5",
                    dir.path, cap.path)
              .status == 0);
  const std::string before = slurp(dir.path / "run.h5");
  { std::ofstream(dir.path / "notes.txt") << "mine"; }

  const Outcome re = run_bijam("reanalyse run.h5 -o re.h5 --backbone pruned --ns-fraction all "
                               "--json",
                               dir.path, cap.path);
  REQUIRE(re.status == 0);
  CHECK(lines(re.out) == 1);
  CHECK_THAT(re.out, Catch::Contains("\"n_S1_window\":") &&
                         Catch::Contains("re-located on the stored trace states") &&
                         Catch::Contains("backbone pruned"));
  CHECK(fs::exists(dir.path / "re.h5"));

  // Its input, an existing output without --force, a bad option: exit 2, one line,
  // nothing touched.
  for (const char* args :
       {"reanalyse run.h5 -o run.h5", "reanalyse run.h5 -o notes.txt",
        "reanalyse run.h5 -o x.h5 --backbone z4", "reanalyse run.h5 -o x.h5 --ns-threshold 0",
        "reanalyse run.h5 -o x.h5 --ns1-window 0.2", "reanalyse nothing.h5 -o x.h5"}) {
    const Outcome bad = run_bijam(args, dir.path, cap.path);
    INFO(args);
    CHECK(bad.status == 2);
    CHECK(lines(bad.err) == 1);
    CHECK_FALSE(fs::exists(dir.path / "x.h5"));
  }
  CHECK(slurp(dir.path / "run.h5") == before);
  CHECK(slurp(dir.path / "notes.txt") == "mine");
  // An earlier re-analysis (a bijam run file) is replaced, as every command does.
  CHECK(run_bijam("reanalyse run.h5 -o re.h5", dir.path, cap.path).status == 0);
  CHECK(run_bijam("reanalyse run.h5 -o re.h5 --force", dir.path, cap.path).status == 0);

  // A sweep: every stored run re-analysed, the table rebuilt, the grid text annotated.
  {
    std::ofstream grid(dir.path / "grid.toml");
    grid << "name = \"tiny\"\nbackend = \"fire\"\nN = 100\ndelta = [0.5]\nxs = [0.3]\nseeds = "
            "[1, 2]\n";
  }
  REQUIRE(run_bijam("sweep grid.toml -o sweep.h5 --jobs 1 --quiet", dir.path, cap.path).status ==
          0);
  const Outcome sw =
      run_bijam("reanalyse sweep.h5 -o sweep-all.h5 --ns-fraction all", dir.path, cap.path);
  REQUIRE(sw.status == 0);
  CHECK_THAT(sw.out, Catch::Contains("re-analysed 2 of 2 runs"));
  const Outcome table = run_bijam("table sweep-all.h5 --json", dir.path, cap.path);
  REQUIRE(table.status == 0);
  CHECK_THAT(table.out, Catch::Contains("n_S1_window"));
}

TEST_CASE("equivalence of a FIRE and an overdamped DEM run of the same disks",
          "[equivalence][cli]") {
  TempDir dir("equivalence");
  TempDir cap("equivalence_capture");
  REQUIRE(run_bijam("run --backend fire --delta 0.5 --xs 0.3 -N 100 --seed 1 --quiet -o f.h5",
                    dir.path, cap.path)
              .status == 0);
  REQUIRE(run_bijam("run --backend dem --damping overdamped --rate 1e-3 --delta 0.5 --xs 0.3 "
                    "-N 100 --seed 1 --quiet -o d.h5",
                    dir.path, cap.path)
              .status == 0);
  const Outcome e = run_bijam("equivalence f.h5 d.h5 -o report", dir.path, cap.path);
  REQUIRE(e.status == 0);
  CHECK_THAT(e.out, Catch::Contains("overdamped DEM - FIRE: counts agree at"));
  const std::string md = slurp(dir.path / "report" / "report.md");
  CHECK_THAT(md, Catch::StartsWith("<!-- bijam equivalence report -->") &&
                     Catch::Contains("| 0.5 | 0.3 |") && Catch::Contains("(1 seed)"));
  CHECK(fs::file_size(dir.path / "report" / "maps.png") > 1000);
  // A folder that is not an equivalence report is never replaced.
  fs::create_directories(dir.path / "mine");
  { std::ofstream(dir.path / "mine" / "notes.txt") << "mine"; }
  const Outcome refused = run_bijam("equivalence f.h5 d.h5 -o mine", dir.path, cap.path);
  CHECK(refused.status == 2);
  CHECK(slurp(dir.path / "mine" / "notes.txt") == "mine");
}
