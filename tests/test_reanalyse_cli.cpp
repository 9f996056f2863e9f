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
  // The count rule by name; a wrong one is refused before anything is read or written.
  const Outcome every =
      run_bijam("equivalence f.h5 d.h5 -o report --count-rule every-seed", dir.path, cap.path);
  REQUIRE(every.status == 0);
  CHECK_THAT(every.out, Catch::Contains("(every-seed;"));
  CHECK_THAT(slurp(dir.path / "report" / "report.md"), Catch::Contains("--count-rule every-seed"));
  const Outcome bad =
      run_bijam("equivalence f.h5 d.h5 -o other --count-rule majority", dir.path, cap.path);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("unknown --count-rule 'majority': allowed are every-seed"));
  CHECK(!fs::exists(dir.path / "other"));
}

TEST_CASE("reanalyse a convergence file: every run re-located, the fits and verdicts made again",
          "[reanalysis][cli]") {
  TempDir dir("reanalyse_convergence");
  TempDir cap("reanalyse_convergence_capture");
  // FIRE and overdamped DEM at one fast rate, two seeds: four runs of 64 disks.
  const Outcome made = run_bijam("converge --delta 0.15 --xs 0.1 -N 64 --contact harmonic --seeds "
                                 "1-2 --rates 3e-3 --damping overdamped --jobs 2 --json -o conv.h5",
                                 dir.path, cap.path);
  REQUIRE(made.status == 0);
  const std::string before = slurp(dir.path / "conv.h5");
  // Under the runs' own definitions nothing moves; n_S* = 1 leaves no second transition.
  const Outcome same = run_bijam("reanalyse conv.h5 -o same.h5 --json", dir.path, cap.path);
  REQUIRE(same.status == 0);
  CHECK_THAT(same.out, Catch::Contains("\"runs\":4") && Catch::Contains("\"lines\":"));
  // The same verdicts as the study's own, word for word.
  const auto verdicts = [](const std::string& json) {
    std::vector<std::string> out;
    for (std::size_t at = json.find("\"verdict\":\""); at != std::string::npos;
         at = json.find("\"verdict\":\"", at + 1)) {
      const std::size_t from = at + 11;
      out.push_back(json.substr(from, json.find('"', from) - from));
    }
    return out;
  };
  REQUIRE_FALSE(verdicts(made.out).empty());
  CHECK(verdicts(same.out) == verdicts(made.out));
  const Outcome none =
      run_bijam("reanalyse conv.h5 -o none.h5 --ns-threshold 1", dir.path, cap.path);
  REQUIRE(none.status == 0);
  CHECK_THAT(none.out, Catch::Contains("re-analysed 4 of 4 runs of conv.h5"));
  CHECK(slurp(dir.path / "conv.h5") == before);
  // The outputs are convergence files with the same runs: h5dump-free check through
  // the table command's refusal (not a sweep) and a second re-analysis of the first.
  const Outcome again = run_bijam("reanalyse same.h5 -o again.h5 --json", dir.path, cap.path);
  REQUIRE(again.status == 0);
  CHECK(again.out.substr(again.out.find("\"runs\"")) == same.out.substr(same.out.find("\"runs\"")));
  // A convergence output never replaces a run file, and the input never.
  REQUIRE(
      run_bijam("run --delta 0.5 --xs 0.3 -N 64 --quiet -o run.h5", dir.path, cap.path).status ==
      0);
  CHECK(run_bijam("reanalyse conv.h5 -o run.h5", dir.path, cap.path).status == 2);
  CHECK(run_bijam("reanalyse conv.h5 -o conv.h5", dir.path, cap.path).status == 2);
}
