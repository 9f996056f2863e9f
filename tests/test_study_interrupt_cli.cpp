// The studies (converge, scaling) go through app/study_driver.*: one writer of an output at a
// time, and an interrupted batch says how far it got, as an interrupted sweep does, and keeps
// its finished runs for --resume. The tests wait for the progress line of a finished run (the
// batch under way, its handler set and its count taken), never for a guessed time.
#include "cli_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

using namespace bijam::test;

namespace {

// The K of "K of N runs done" on the last line an interrupted study wrote, or -1.
long runs_said_done(const std::string& said, std::size_t total) {
  const std::size_t last = said.rfind('\n', said.size() >= 2 ? said.size() - 2 : 0);
  const std::string line = last == std::string::npos ? said : said.substr(last + 1);
  const std::regex pattern("bijam: terminated \\(SIGTERM\\): ([0-9]+) of " + std::to_string(total) +
                           " runs done; rerun with --resume to run the rest\n");
  std::smatch m;
  return std::regex_match(line, m, pattern) ? std::stol(m[1]) : -1;
}

// Waits until `study` has printed the progress line of its first finished run, then lets
// `while_running` act on it.
template <class Act>
void once_a_run_is_done(Background& study, const std::string& label, std::size_t total,
                        const fs::path& err, Act&& while_running) {
  const std::string first = label + ": 1/" + std::to_string(total) + " done";
  if (!wait_for([&] { return slurp(err).find(first) != std::string::npos || !study.running(); }))
    FAIL("the study finished no run within 60 s");
  if (!study.running())
    FAIL("bijam ended before it was signalled, saying: " << slurp(err));
  while_running();
}

} // namespace

TEST_CASE("an interrupted scaling study says how far it got, refuses a second writer, resumes",
          "[cli][scaling][kill]") {
  TempDir dir("scaling_interrupt"), capture("scaling_interrupt_capture");
  const std::string command = "scaling --delta 0.714285714 --fn 0.5 --contact harmonic --sizes "
                              "128 --seeds 1-12 --protocols quench --above-points 3 --jobs 1 "
                              "-o s.h5";
  std::vector<std::string> args;
  for (std::size_t at = 0, end; at < command.size(); at = end + 1) {
    end = std::min(command.find(' ', at), command.size());
    args.push_back(command.substr(at, end - at));
  }
  const fs::path err = capture.path / "stderr";
  Background study(args, dir.path, err);
  once_a_run_is_done(study, "scaling", 12, err, [&] {
    // Its lock is held: a second writer of the same output is refused.
    const Outcome second = run_bijam(command + " --resume", dir.path, capture.path);
    CHECK(second.status == 2);
    CHECK_THAT(second.err, Catch::Contains("is being written by another bijam"));
    study.signal(SIGTERM);
  });
  const int status = study.wait();
  const std::string said = slurp(err);
  INFO(said);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM));
  const long done = runs_said_done(said, 12);
  REQUIRE(done >= 1);
  REQUIRE(done < 12);
  const std::size_t kept = count_files(dir.path / "s.h5.parts", ".h5");
  CHECK(kept >= static_cast<std::size_t>(done));
  CHECK_FALSE(fs::exists(dir.path / "s.h5"));

  // --resume runs exactly the runs the interrupted study had not finished.
  const Outcome resumed = run_bijam(command + " --resume --quiet --json", dir.path, capture.path);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  const auto j = nlohmann::json::parse(resumed.out);
  CHECK(j["already_done"] == kept);
  CHECK(j["ran"] == 12 - kept);
}

TEST_CASE("an interrupted convergence study says how far it got", "[cli][converge][kill]") {
  TempDir dir("converge_interrupt"), capture("converge_interrupt_capture");
  const fs::path err = capture.path / "stderr";
  Background study({"converge", "--delta", "0.5", "--xs", "0.3", "-N", "200", "--seeds", "1-4",
                    "--rates", "1e-3", "--damping", "overdamped", "--jobs", "1", "-o", "c.h5"},
                   dir.path, err);
  once_a_run_is_done(study, "converge", 8, err, [&] { study.signal(SIGTERM); });
  const int status = study.wait();
  const std::string said = slurp(err);
  INFO(said);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM));
  const long done = runs_said_done(said, 8);
  CHECK(done >= 1);
  CHECK(done < 8);
  CHECK(count_files(dir.path / "c.h5.parts", ".h5") >= static_cast<std::size_t>(done));
  CHECK_FALSE(fs::exists(dir.path / "c.h5"));
}
