// The output flags every command shares: --force where it writes, --json and
// --quiet where it prints results; the report folders' --force (another kind of
// report, never foreign files); render reading an analysis file; progress lines
// stamped off a terminal and cut to its width on one.

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace bijam::test;
namespace fs = std::filesystem;

namespace {

const std::string lattice =
    (fs::path(BIJAM_SOURCE_DIR) / "tests" / "data" / "lammps" / "lattice.data").string();

} // namespace

TEST_CASE("every command that writes takes --force, every one that prints takes --json and "
          "--quiet") {
  TempDir dir("flags_help"), cap("flags_help_cap");
  const std::vector<std::string> writers = {"run",     "sweep",     "merge",       "diagram",
                                            "export",  "render",    "converge",    "scaling",
                                            "compare", "reanalyse", "equivalence", "analyse"};
  for (const std::string& c : writers) {
    INFO(c);
    const Outcome o = run_bijam(c + " --help", dir.path, cap.path);
    REQUIRE(o.status == 0);
    CHECK(o.out.find("--force") != std::string::npos);
    CHECK(o.out.find("--json") != std::string::npos);
    CHECK(o.out.find("--quiet") != std::string::npos);
  }
}

TEST_CASE("the JSON says what was written, --quiet says nothing, both at once is refused") {
  TempDir dir("flags_json"), cap("flags_json_cap");
  REQUIRE(run_bijam("run --backend fire --contact harmonic --delta 0.5 --xs 0.3 -N 32 --seed 1 "
                    "-o run.h5 --quiet",
                    dir.path, cap.path)
              .status == 0);
  const Outcome j = run_bijam("export run.h5 -o j1.xyz --json", dir.path, cap.path);
  INFO(j.err);
  REQUIRE(j.status == 0);
  const nlohmann::json e = nlohmann::json::parse(j.out);
  CHECK(e["output"] == "j1.xyz");
  CHECK(e["format"] == "xyz");
  CHECK(e["state"] == "J1");
  CHECK(e["N"] == 32);
  const Outcome q = run_bijam("export run.h5 -o j2.xyz --quiet", dir.path, cap.path);
  CHECK(q.status == 0);
  CHECK(q.out.empty());
  CHECK(fs::exists(dir.file("j2.xyz")));
  const Outcome both = run_bijam("export run.h5 -o j3.xyz --quiet --json", dir.path, cap.path);
  CHECK(both.status == 2);
  CHECK(lines(both.err) == 1);
  CHECK_FALSE(fs::exists(dir.file("j3.xyz")));

  // render draws a state of an analysis file and says so as JSON.
  REQUIRE(run_bijam("analyse " + lattice + " -o a.h5 --quiet", dir.path, cap.path).status == 0);
  const Outcome r = run_bijam("render a.h5 -o a.png --json", dir.path, cap.path);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out)["picture"] == "a.png");
  CHECK(fs::file_size(dir.file("a.png")) > 1000);
  const Outcome f = run_bijam("render a.h5 --fractions -o f.png", dir.path, cap.path);
  CHECK(f.status == 2);
  CHECK(f.err.find("analysis file") != std::string::npos);
}

TEST_CASE(
    "a forced output replaces a user's file only when given, and a report of another kind, never "
    "a folder with foreign files") {
  TempDir dir("flags_force"), cap("flags_force_cap");
  write(dir.path / "grid.toml", "backend = \"fire\"\nN = 32\ndelta = [0.5]\nxs = [0.3]\n"
                                "[options]\ncontact = \"harmonic\"\n");
  write(dir.path / "mine.h5", "a user's file\n");
  const Outcome no = run_bijam("sweep grid.toml -o mine.h5 --quiet", dir.path, cap.path);
  CHECK(no.status == 2);
  CHECK(slurp(dir.path / "mine.h5") == "a user's file\n");
  const Outcome yes = run_bijam("sweep grid.toml -o mine.h5 --json --force", dir.path, cap.path);
  INFO(yes.err);
  REQUIRE(yes.status == 0);
  CHECK(nlohmann::json::parse(yes.out)["packings"] == 1);

  // A diagram report folder is not a compare report: compare replaces it only with --force.
  REQUIRE(make_small_sweep(dir.path, cap.path, "small.h5"));
  REQUIRE(run_bijam("diagram small.h5 -o rep --quiet", dir.path, cap.path).status == 0);
  const Outcome refused = run_bijam("compare small.h5 small.h5 -o rep", dir.path, cap.path);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("--force") != std::string::npos);
  const Outcome forced =
      run_bijam("compare small.h5 small.h5 -o rep --force --json", dir.path, cap.path);
  INFO(forced.err);
  REQUIRE(forced.status == 0);
  CHECK(nlohmann::json::parse(forced.out)["files"][0] == "report.md");
  // A folder holding a user's file is refused even with --force.
  fs::create_directory(dir.path / "notes");
  write(dir.path / "notes" / "report.md", "my notes\n");
  write(dir.path / "notes" / "data.csv", "1,2\n");
  const Outcome foreign =
      run_bijam("compare small.h5 small.h5 -o notes --force", dir.path, cap.path);
  CHECK(foreign.status == 2);
  CHECK(slurp(dir.path / "notes" / "data.csv") == "1,2\n");
}

TEST_CASE("progress off a terminal carries a UTC stamp, on one it fits the width") {
  TempDir dir("flags_progress"), cap("flags_progress_cap");
  const Outcome o = run_bijam("run --backend fire --contact harmonic --delta 0.5 --xs 0.3 -N 32 "
                              "--seed 1",
                              dir.path, cap.path);
  REQUIRE(o.status == 0);
  const std::regex stamped(R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ fire: .*)");
  std::istringstream err(o.err);
  std::size_t n = 0;
  for (std::string line; std::getline(err, line); ++n) {
    INFO(line);
    CHECK(std::regex_match(line, stamped));
  }
  CHECK(n > 3);
  // `script` gives the sweep a terminal; COLUMNS is its width when the pty has none.
  write(dir.path / "grid.toml", "backend = \"fire\"\nN = 32\ndelta = [0.5, 0.6]\nxs = [0.3]\n"
                                "[options]\ncontact = \"harmonic\"\n");
  const std::string cmd = "cd '" + dir.path.string() +
                          "' && COLUMNS=40 script -qec \"stty cols 40; '" + BIJAM_EXECUTABLE +
                          "' sweep grid.toml -o s.h5 --jobs 1\" /dev/null > tty.txt 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string tty = slurp(dir.path / "tty.txt");
  REQUIRE(tty.find("done, ") != std::string::npos);
  std::size_t widest = 0;
  for (std::size_t start = 0; start < tty.size();) {
    std::size_t end = tty.find_first_of("\r\n", start);
    if (end == std::string::npos)
      end = tty.size();
    std::string piece = tty.substr(start, end - start);
    if (piece.rfind("\033[K", 0) == 0)
      piece = piece.substr(3);
    // The redrawn per-packing lines ("sweep: K/N done, ... elapsed ...").
    if (piece.rfind("sweep: ", 0) == 0 && piece.find(" done, ") != std::string::npos &&
        piece.find("already done") == std::string::npos)
      widest = std::max(widest, piece.size());
    start = end + 1;
  }
  CHECK(widest > 0);
  CHECK(widest <= 39);
}
