// `--threads T` on the command line (run, sweep, converge, scaling): every run's loops split over
// T threads (RunSpec::threads, opened as a LoopThreads scope by execute(), on whichever thread
// runs it: bijam run's own, or a sweep's or study's worker), the results the same bits for any
// T; a T outside [1, 64], not a plain whole number, or more threads than CPUs is refused in one
// line with exit status 2; and T is no part of any run's identity, so a study resumed with
// another T reuses what it has.
#include "cli_support.hpp"

#include "app/study_driver.hpp"
#include "backends/backend_registry.hpp"
#include "backends/run_spec.hpp"
#include "packing/error.hpp"
#include "packing/loop_threads.hpp"
#include "sweeps/batch_runner.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/sweep_runner.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace bijam::test;

namespace {

// A test-only backend that says, as its failure, how many threads its loops were given: what
// a run of the real ones would split its loops over.
const char* const probe = "threads-probe";
bool register_probe() {
  bijam::Backend b;
  b.name = probe;
  b.summary = "reports loop_threads() (a test)";
  b.run = [](const bijam::RunRequest&, const bijam::BackendSettings&) -> bijam::RunResult {
    throw std::runtime_error("loops on " + std::to_string(bijam::loop_threads()) + " threads");
  };
  return bijam::register_backend(std::move(b));
}
bijam::RunSpec probe_spec(std::size_t threads) {
  static const bool registered = register_probe();
  REQUIRE(registered);
  bijam::RunSpec spec;
  spec.backend = probe;
  spec.threads = threads;
  return spec;
}
std::string probe_says(const bijam::RunSpec& spec) {
  try {
    bijam::execute(spec);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no failure";
}

// The CPUs this process may use, as bijam counts them.
std::size_t cpus() {
  return bijam::app::usable_cpus();
}

// The threads compared with 1: 2 where this process may use 2 CPUs.
std::string many() {
  return std::to_string(std::min<std::size_t>(2, cpus()));
}

// A harmonic quench of N disks, printed as JSON: under a second at N = 300 (where no loop is long
// enough to split: that takes 2 x 2048 items, the 2 N coordinates of N = 2048 disks).
std::string quench(int n) {
  return "run --delta 0.714285714 --fn 0.5 -N " + std::to_string(n) +
         " --contact harmonic --protocol quench --quiet --json";
}
// The small run the refusals are tried on.
const std::string quick = "run --delta 0.714285714 --fn 0.5 -N 32 --contact harmonic --quiet";
const char* grid = "backend = \"fire\"\nN = 32\ndelta = [0.5, 0.7]\nxs = [0.3]\n"
                   "[options]\ncontact = \"harmonic\"\n";
const std::string study = "converge --delta 0.15 --xs 0.1 -N 64 --contact harmonic --seeds 1 "
                          "--rates 3e-3 --damping overdamped --jobs 1 --quiet --json -o c.h5";

// The summary without what depends on how it ran: the threads and the wall time.
nlohmann::json computed(const std::string& json_line) {
  nlohmann::json j = nlohmann::json::parse(json_line);
  j.erase("threads");
  j.erase("wall_s");
  return j;
}

// `args` exits with status 2 and one line on stderr that contains `says`, and writes nothing.
void refused(const std::string& args, const std::string& says) {
  TempDir dir("threads_refused"), cap("threads_refused_cap");
  write(dir.path / "g.toml", grid);
  const Outcome o = run_bijam(args, dir.path, cap.path);
  INFO(args << "\n" << o.err);
  CHECK(o.status == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.find(says) != std::string::npos);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path))
    files += e.path().filename() != "g.toml";
  CHECK(files == 0);
}

// `bijam run` with --threads 1, T and none prints the same numbers (all but threads, wall_s).
void same_numbers(int n) {
  TempDir dir("threads_run"), cap("threads_run_cap");
  const Outcome one = run_bijam(quench(n) + " --threads 1", dir.path, cap.path, "", "timeout 900");
  INFO(one.err);
  REQUIRE(one.status == 0);
  const Outcome t =
      run_bijam(quench(n) + " --threads " + many(), dir.path, cap.path, "", "timeout 900");
  INFO(t.err);
  REQUIRE(t.status == 0);
  CHECK(nlohmann::json::parse(one.out)["threads"] == 1);
  CHECK(nlohmann::json::parse(t.out)["threads"] == std::stoi(many()));
  CHECK(computed(t.out) == computed(one.out));
  CHECK(computed(t.out)["transitions"].get<int>() >= 1);
  // The default is one thread.
  const Outcome plain = run_bijam(quench(n), dir.path, cap.path, "", "timeout 900");
  REQUIRE(plain.status == 0);
  CHECK(nlohmann::json::parse(plain.out)["threads"] == 1);
  CHECK(computed(plain.out) == computed(one.out));
}

} // namespace

TEST_CASE("execute() runs the backend with spec.threads loop threads, and only inside it",
          "[threads]") {
  CHECK(probe_says(probe_spec(1)) == "loops on 1 threads");
  CHECK(probe_says(probe_spec(3)) == "loops on 3 threads");
  {
    // A scope of the caller's is replaced by the spec's inside the run, and is back after it.
    const bijam::LoopThreads outer(5);
    CHECK(probe_says(probe_spec(2)) == "loops on 2 threads");
    CHECK(bijam::loop_threads() == 5);
  }
  CHECK(bijam::loop_threads() == 1);
  CHECK_THROWS_AS(bijam::execute(probe_spec(0)), bijam::InputError);
  CHECK_THROWS_AS(bijam::execute(probe_spec(bijam::max_loop_threads + 1)), bijam::InputError);
}

TEST_CASE("a batch's and a sweep's workers run each task with its threads", "[threads]") {
  TempDir dir("threads_pool");
  std::vector<bijam::BatchTask> tasks(3);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    tasks[k].name = "probe-" + std::to_string(k);
    tasks[k].spec = probe_spec(k + 2);
  }
  bijam::BatchOptions batch;
  batch.parts = dir.file("batch.parts");
  batch.jobs = 2;
  const bijam::BatchOutcome outcome = bijam::run_batch(tasks, batch);
  REQUIRE(outcome.errors.size() == 3);
  CHECK(outcome.errors[0] == "loops on 2 threads");
  CHECK(outcome.errors[1] == "loops on 3 threads");
  CHECK(outcome.errors[2] == "loops on 4 threads");

  const bijam::Grid grid = bijam::parse_grid(
      "backend = \"fire\"\nN = 16\ndelta = [0.5, 0.7]\nxs = [0.3]\n", dir.file("g.toml"));
  bijam::SweepOptions sweep;
  sweep.output = dir.file("s.h5");
  sweep.jobs = 2;
  sweep.threads = 3;
  const bijam::SweepReport report =
      bijam::run_sweep(grid, sweep, [](const std::vector<std::string>&) { return probe_spec(1); });
  CHECK(report.failed == 2);
  for (const bijam::TableRow& row : bijam::read_sweep_file(sweep.output).rows)
    CHECK(row.error == "loops on 3 threads");
}

TEST_CASE("run --threads T prints the same numbers as --threads 1", "[cli][threads]") {
  same_numbers(300);
}

TEST_CASE("run --threads T prints the same numbers as --threads 1 where the loops split",
          "[cli][threads][validation]") {
  same_numbers(2048);
}

TEST_CASE("threads outside 1 to 64, not a whole number or beyond the CPUs are refused",
          "[cli][threads]") {
  const std::size_t n = cpus();
  const std::string cpu_count = std::to_string(n) + (n == 1 ? " CPU" : " CPUs");
  refused(quick + " --threads 0", "--threads 0 is outside [1, 64]");
  refused(quick + " --threads 65", "--threads 65 is outside [1, 64]");
  refused(quick + " --threads 1.5", "'1.5' is not a whole number");
  refused(quick + " --threads abc", "'abc' is not a whole number");
  refused(quick + " --threads -1", "--threads");
  refused(quick + " --threads 0x2", "0x2");
  if (n < 64)
    refused(quick + " --threads " + std::to_string(n + 1), "more than the " + cpu_count);
  for (const std::string& command :
       {std::string("sweep g.toml -o s.h5"),
        std::string("converge --delta 0.15 --xs 0.1 -N 64 -o c.h5"),
        std::string("scaling --delta 0.5 --fn 0.5 --sizes 32 -o sc.h5")}) {
    refused(command + " --threads 0", "--threads 0 is outside [1, 64]");
    refused(command + " --threads 1.5", "'1.5' is not a whole number");
    refused(command + " --jobs " + std::to_string(n) + " --threads 2",
            "--jobs " + std::to_string(n) + " x --threads 2 = " + std::to_string(2 * n) +
                " threads, more than the " + cpu_count + " this process may use");
    if (n < 64)
      refused(command + " --threads " + std::to_string(n + 1), "more than the " + cpu_count);
  }
  // Not a grid's or a study's run option: it would change their identity.
  TempDir dir("threads_grid"), cap("threads_grid_cap");
  write(dir.path / "g.toml", std::string(grid) + "threads = 1\n");
  const Outcome o = run_bijam("sweep g.toml -o s.h5", dir.path, cap.path);
  INFO(o.err);
  CHECK(o.status == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.find("pass --threads to bijam sweep") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "s.h5"));
}

TEST_CASE("the threads are no part of a sweep's or a study's identity: a resume with another "
          "--threads reuses every finished run",
          "[cli][threads]") {
  TempDir dir("threads_resume"), cap("threads_resume_cap");
  write(dir.path / "g.toml", grid);
  const std::string t = " --threads " + many();

  // A sweep with T threads gives the table of one thread, and resumes a sweep made with one.
  REQUIRE(run_bijam("sweep g.toml -o one.h5 --jobs 1 --quiet", dir.path, cap.path).status == 0);
  REQUIRE(run_bijam("sweep g.toml -o many.h5 --jobs 1 --quiet" + t, dir.path, cap.path).status ==
          0);
  CHECK(rows_without_timing(dir, cap, "many.h5") == rows_without_timing(dir, cap, "one.h5"));
  const Outcome swept =
      run_bijam("sweep g.toml -o one.h5 --jobs 1 --resume" + t, dir.path, cap.path);
  INFO(swept.err);
  REQUIRE(swept.status == 0);
  CHECK(swept.err.find("2 tasks, 2 already done") != std::string::npos);
  CHECK(swept.err.find("ran 0 task(s) this time") != std::string::npos);

  // A study's parts are named by a hash of its runs' arguments, which T is not among.
  const Outcome first = run_bijam(study, dir.path, cap.path);
  INFO(first.err);
  REQUIRE(first.status == 0);
  const Outcome again = run_bijam(study + " --resume" + t, dir.path, cap.path);
  INFO(again.err);
  REQUIRE(again.status == 0);
  const nlohmann::json j = nlohmann::json::parse(again.out);
  CHECK(j["already_done"] == 2);
  CHECK(j["ran"] == 0);
  CHECK(j["lines"] == nlohmann::json::parse(first.out)["lines"]);
}
