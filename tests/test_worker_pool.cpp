// The worker pool under both runners (sweeps/worker_pool.hpp), the part-file scheme it writes
// (sweeps/run_parts.hpp) and the one progress format (sweeps/progress_lines.hpp), on real
// FIRE runs of 32 disks and one run that throws.
#include "backends/run_packing.hpp"
#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "sweeps/batch_runner.hpp"
#include "sweeps/progress_lines.hpp"
#include "sweeps/run_parts.hpp"
#include "sweeps/worker_pool.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace bijam;

namespace {

struct Folder {
  fs::path path;
  explicit Folder(const std::string& tag)
      : path(fs::temp_directory_path() /
             ("bijam-worker-pool-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

RunSpec small_run(std::uint64_t seed) {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 32);
  r.seed = seed;
  return make_run_spec(r);
}

// What the backend refuses before any work: phi0 above the densest box.
RunSpec refused_run() {
  RunSpec s = small_run(1);
  s.request.phi0 = 0.96;
  return s;
}

std::vector<BatchTask> three_and_a_refusal(const std::vector<RunSpec>& specs) {
  std::vector<BatchTask> tasks;
  const char* names[] = {"seed1", "seed2", "seed3", "refused"};
  for (std::size_t k = 0; k < specs.size(); ++k)
    tasks.push_back({names[k], {"--seed", names[k]}, specs[k], "fire", 1.0});
  return tasks;
}

} // namespace

TEST_CASE("the worker pool writes one part per run, a failure's error beside them, and says so "
          "in the one progress format",
          "[sweeps][pool]") {
  Folder dir("lines");
  const std::vector<RunSpec> specs = {small_run(1), small_run(2), small_run(3), refused_run()};
  const std::vector<BatchTask> tasks = three_and_a_refusal(specs);
  std::vector<std::string> lines;
  std::vector<std::pair<std::size_t, std::size_t>> counts;
  BatchOptions options;
  options.parts = dir.path.string();
  options.jobs = 2;
  options.label = "pooltest";
  options.progress = [&](const std::string& line) { lines.push_back(line); };
  options.on_count = [&](std::size_t done, std::size_t total) { counts.emplace_back(done, total); };
  const BatchOutcome first = run_batch(tasks, options);

  CHECK(first.ran == 4);
  CHECK(first.failed == 1);
  CHECK(first.already_done == 0);
  const RunParts parts(options.parts);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO(tasks[k].name);
    CHECK(first.parts[k] == parts.finished_path(batch_task_key(tasks[k].name, tasks[k].arguments)));
    CHECK(first.errors[k].empty());
    CHECK(read_run_file(first.parts[k]).transitions.phi_j1 == execute(specs[k]).transitions.phi_j1);
  }
  CHECK(first.parts[3].empty());
  CHECK_FALSE(first.errors[3].empty());
  const FoundPart refused = parts.find(batch_task_key("refused", tasks[3].arguments));
  CHECK(refused.state == FoundPart::State::Failed);
  CHECK(refused.error == first.errors[3]);

  // A start line, one line per run (redrawn on a terminal), an end line.
  REQUIRE(lines.size() == 6);
  CHECK(lines[0] ==
        "pooltest: 4 tasks, 0 already done (in " + options.parts + "), 4 to run on 2 job(s)");
  const std::regex ended(R"(pooltest: [1-4]/4 done, [01] failed, elapsed \S+, ETA \S+; last: )"
                         R"((seed[123] in \S+: phi_J1 0\.\d{5}.*|refused in \S+: failed: .+))");
  for (std::size_t k = 1; k <= 4; ++k) {
    INFO(lines[k]);
    CHECK(std::regex_match(lines[k], ended));
    CHECK(is_finished_line(lines[k]));
  }
  CHECK_THAT(lines[4], Catch::StartsWith("pooltest: 4/4 done, 1 failed, "));
  CHECK_THAT(lines[5], Catch::StartsWith("pooltest: ran 4 task(s) this time, 1 failed in all, "));
  CHECK_FALSE(is_finished_line(lines[0]));
  CHECK_FALSE(is_finished_line(lines[5]));
  REQUIRE(counts.size() == 5);
  CHECK(counts.front() == std::make_pair(std::size_t{0}, std::size_t{4}));
  CHECK(counts.back() == std::make_pair(std::size_t{4}, std::size_t{4}));

  // Run again: every run, the failed one too, is found ended and none runs.
  lines.clear();
  const BatchOutcome second = run_batch(tasks, options);
  CHECK(second.ran == 0);
  CHECK(second.already_done == 4);
  CHECK(second.failed == 1);
  CHECK(second.parts == first.parts);
  CHECK(second.errors == first.errors);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] ==
        "pooltest: 4 tasks, 4 already done (in " + options.parts + "), 0 to run on 1 job(s)");
}

TEST_CASE("what the runner cannot record stops the pool: no task is claimed after it",
          "[sweeps][pool]") {
  Folder dir("fatal");
  const RunParts parts(dir.path.string());
  parts.create();
  const std::vector<RunSpec> specs = {small_run(1), small_run(2), small_run(3)};
  std::vector<PoolTask> tasks;
  for (std::size_t k = 0; k < specs.size(); ++k)
    tasks.push_back({&specs[k], grid_task_key(k), "task " + std::to_string(k), "", 1.0});
  PoolOptions options;
  options.jobs = 1;
  options.label = "sweep";
  options.total = tasks.size();
  std::size_t told = 0;
  options.on_ended = [&](const PoolOutcome&) {
    ++told;
    throw WriteError("the table cannot be written");
  };
  CHECK_THROWS_WITH(run_pool(tasks, parts, options), "the table cannot be written");
  CHECK(told == 1);
  // The part was written before the runner was told: the run is not lost.
  CHECK(parts.find("task-000000").state == FoundPart::State::Finished);
  CHECK(parts.find("task-000001").state == FoundPart::State::Missing);
}

TEST_CASE("the part-file scheme: its names, a finished part over a failure, temporaries removed",
          "[sweeps][parts]") {
  Folder dir("scheme");
  const RunParts parts(dir.path.string());
  CHECK_NOTHROW(parts.remove_temporaries()); // an absent folder holds none
  parts.create();
  CHECK(grid_task_key(47) == "task-000047");
  // The names converge has always written (a literal: a changed hash would orphan old parts).
  CHECK(batch_task_key("fire-seed1", {"--delta", "0.15", "--xs", "0.1", "-N", "64", "--contact",
                                      "harmonic", "--backend", "fire", "--seed", "1"}) ==
        "fire-seed1-a9abeaf73ce8");
  CHECK(parts.finished_path("task-000047") == dir.path.string() + "/task-000047.h5");
  CHECK(parts.failed_path("task-000047") == dir.path.string() + "/task-000047.failed");
  CHECK(parts.find("task-000047").state == FoundPart::State::Missing);
  parts.record_failed("task-000047", "it threw");
  CHECK(parts.find("task-000047").error == "it threw");
  parts.record_finished("task-000047", execute(small_run(1)));
  CHECK(parts.find("task-000047").state == FoundPart::State::Finished);
  CHECK_FALSE(parts.marker("grid_hash"));
  parts.write_marker("grid_hash", "abc");
  CHECK(parts.marker("grid_hash") == std::optional<std::string>("abc"));
  { std::ofstream(dir.path / "task-000048.h5.tmp-123") << "half a part"; }
  parts.remove_temporaries();
  CHECK_FALSE(fs::exists(dir.path / "task-000048.h5.tmp-123"));
  CHECK(fs::exists(dir.path / "task-000047.h5"));
}

TEST_CASE("progress durations", "[sweeps][progress]") {
  CHECK(progress_duration(42.2) == "42s");
  CHECK(progress_duration(187) == "3m07s");
  CHECK(progress_duration(2 * 3600 + 5 * 60 + 10) == "2h05m");
  CHECK(progress_duration(-1) == "?");
  CHECK(progress_duration(std::nan("")) == "?");
}
