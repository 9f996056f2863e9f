// Parts folders as earlier versions of bijam left them resume with this one. Long studies
// kill and resume their sweeps and converge runs across upgrades, so each layout is built
// here by hand, under the literal names those versions wrote, from tiny real runs of
// `bijam run`, and resumed:
// - a sweep's, OUTPUT.parts/grid_hash and task-NNNNNN.h5 / task-NNNNNN.failed;
// - converge's (and scaling's), OUTPUT.parts/NAME-<hash of the run's arguments>.h5 / .failed.
#include "tests/cli_support.hpp"

#include "sweeps/grid.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using bijam::test::Outcome;
using bijam::test::run_bijam;
using bijam::test::slurp;
using bijam::test::TempDir;
using bijam::test::write;

namespace {

const char* grid_text = "backend = \"fire\"\nN = 32\ndelta = [0.5, 0.6, 0.7]\nxs = [0.3]\n"
                        "[options]\ncontact = \"harmonic\"\n";

std::string quoted(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args)
    s += " '" + a + "'";
  return s;
}

// The study's JSON summary without what differs between two folders and two runs.
nlohmann::json comparable(nlohmann::json j) {
  for (const char* key : {"output", "report", "ran", "already_done", "wall_s"})
    j.erase(key);
  return j;
}

} // namespace

TEST_CASE("a sweep's parts folder in the layout of earlier versions resumes: grid_hash, "
          "task-NNNNNN.h5 and .failed",
          "[cli][sweeps][parts]") {
  TempDir dir("old_sweep_parts"), cap("old_sweep_parts_cap");
  write(dir.path / "g.toml", grid_text);
  REQUIRE(run_bijam("sweep g.toml -o fresh.h5 --quiet", dir.path, cap.path).status == 0);

  // Task 0 finished, task 1 failed, task 2 never started.
  const bijam::Grid grid = bijam::load_grid(dir.file("g.toml"));
  const fs::path parts = dir.path / "resumed.h5.parts";
  fs::create_directories(parts);
  write(parts / "grid_hash", grid.hash);
  const std::vector<bijam::Task> tasks = bijam::grid_tasks(grid);
  REQUIRE(tasks.size() == 3);
  const Outcome part = run_bijam("run" + quoted(tasks[0].run_arguments(grid)) +
                                     " -o resumed.h5.parts/task-000000.h5",
                                 dir.path, cap.path);
  INFO(part.err);
  REQUIRE(part.status == 0);
  write(parts / "task-000001.failed", "an earlier version failed here");

  const Outcome resumed =
      run_bijam("sweep g.toml -o resumed.h5 --resume --json", dir.path, cap.path);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  const nlohmann::json j = nlohmann::json::parse(resumed.out);
  CHECK(j["already_done"] == 2);
  CHECK(j["ran"] == 1);
  CHECK(j["failed"] == 1);
  CHECK_THAT(resumed.err, Catch::Contains("3 tasks, 2 already done"));
  CHECK_FALSE(fs::exists(parts));

  // The finished part and the run made now are the fresh sweep's rows; the failure is kept.
  const std::vector<std::string> fresh = rows_without_timing(dir, cap, "fresh.h5");
  const std::vector<std::string> rows = rows_without_timing(dir, cap, "resumed.h5");
  REQUIRE(rows.size() == 4);
  REQUIRE(fresh.size() == 4);
  CHECK(rows[0] == fresh[0]);
  CHECK(rows[1] == fresh[1]);
  CHECK(rows[3] == fresh[3]);
  CHECK_THAT(rows[2], Catch::StartsWith("1,failed,an earlier version failed here,"));
  // Its full run was gathered from the part: its J1 state is the fresh sweep's.
  REQUIRE(run_bijam("export resumed.h5 --task 0 -o resumed0.xyz", dir.path, cap.path).status == 0);
  REQUIRE(run_bijam("export fresh.h5 --task 0 -o fresh0.xyz", dir.path, cap.path).status == 0);
  CHECK(slurp(dir.path / "resumed0.xyz") == slurp(dir.path / "fresh0.xyz"));
}

TEST_CASE("a converge parts folder in the layout of earlier versions resumes: "
          "NAME-<hash of arguments>.h5 and .failed",
          "[cli][converge][parts]") {
  TempDir dir("old_batch_parts"), cap("old_batch_parts_cap");
  const std::string study = "converge --delta 0.15 --xs 0.1 -N 64 --contact harmonic --seeds 1 "
                            "--rates 3e-3 --damping overdamped --jobs 1 --json";
  const Outcome fresh = run_bijam(study + " -o fresh.h5", dir.path, cap.path);
  INFO(fresh.err);
  REQUIRE(fresh.status == 0);

  // The names earlier versions gave this study's two runs, FIRE and DEM at rate 3e-3.
  const std::string fire_part = "fire-seed1-a9abeaf73ce8.h5";
  const std::string dem_part = "dem-overdamped-rate0.003-seed1-bd2b29fe50e5";
  const std::string fire_run = "run --delta 0.15 --xs 0.1 -N 64 --contact harmonic --backend fire "
                               "--seed 1";

  SECTION("a finished part is reused and the missing run made") {
    fs::create_directories(dir.path / "conv.h5.parts");
    REQUIRE(run_bijam(fire_run + " -o conv.h5.parts/" + fire_part, dir.path, cap.path).status == 0);
    const Outcome resumed = run_bijam(study + " -o conv.h5 --resume", dir.path, cap.path);
    INFO(resumed.err);
    REQUIRE(resumed.status == 0);
    CHECK_THAT(resumed.err, Catch::Contains("2 tasks, 1 already done"));
    const nlohmann::json j = nlohmann::json::parse(resumed.out);
    CHECK(j["already_done"] == 1);
    CHECK(j["ran"] == 1);
    CHECK(comparable(j) == comparable(nlohmann::json::parse(fresh.out)));
    CHECK(fs::exists(dir.path / "conv.h5.parts" / (dem_part + ".h5")));
  }
  SECTION("a failed part is kept as that run's failure") {
    fs::create_directories(dir.path / "conv.h5.parts");
    REQUIRE(run_bijam(fire_run + " -o conv.h5.parts/" + fire_part, dir.path, cap.path).status == 0);
    write(dir.path / "conv.h5.parts" / (dem_part + ".failed"), "an earlier version failed here");
    const Outcome resumed = run_bijam(study + " -o conv.h5 --resume", dir.path, cap.path);
    INFO(resumed.err);
    CHECK(resumed.status == 3); // done, but a run failed
    const nlohmann::json j = nlohmann::json::parse(resumed.out);
    CHECK(j["already_done"] == 2);
    CHECK(j["ran"] == 0);
    CHECK(j["failed"] == 1);
    CHECK_THAT(resumed.out, Catch::Contains("an earlier version failed here"));
  }
}
