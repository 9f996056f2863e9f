// Sweeps through the real executable: resume after SIGKILL, shards and merge,
// determinism across --jobs, and refusals that leave the output untouched.
#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Workdir {
  fs::path path;
  Workdir() {
    path = fs::temp_directory_path() /
           ("bijam-sweep-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    fs::create_directories(path);
  }
  ~Workdir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

int run(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(BIJAM_EXECUTABLE) + " " + args + " 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p))
    text.append(buf, n);
  const int status = ::pclose(p);
  if (out)
    *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// The grid's table without the columns that legitimately differ between runs.
std::string table_without_timing(const std::string& file) {
  std::string csv;
  REQUIRE(run("table " + file + " --csv", &csv) == 0);
  std::stringstream in(csv), out;
  std::string line;
  std::vector<std::size_t> drop;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ','))
      cells.push_back(c);
    if (header) {
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_s")
          drop.push_back(k);
      header = false;
    }
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (std::find(drop.begin(), drop.end(), k) == drop.end())
        out << cells[k] << ',';
    out << '\n';
  }
  return out.str();
}

const char* small_grid = R"(backend = "fire"
N = 48
delta = [0.5, 0.714285714, 0.9]
fn = [0.3, 0.5]
realisations = 2
[options]
contact = "harmonic"
phi-step = 0.01
)";

std::size_t count_parts(const std::string& dir) {
  return bijam::test::count_files(dir, ".h5");
}

} // namespace

TEST_CASE("a sweep killed with SIGKILL and resumed equals an uninterrupted one", "[sweeps][cli]") {
  Workdir w;
  write(w / "g.toml", small_grid);
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / "full.h5") + " --jobs 2") == 0);
  const std::string full = table_without_timing(w / "full.h5");

  // Start the same sweep on one job and kill it once some packings are done.
  const std::string out = w / "killed.h5";
  bijam::test::Background sweep({"sweep", w / "g.toml", "-o", out, "--jobs", "1", "--quiet"},
                                w.path, w / "stderr");
  const std::string parts = out + ".parts";
  if (!bijam::test::wait_for([&] { return count_parts(parts) >= 3 || !sweep.running(); }))
    FAIL("the sweep finished fewer than 3 packings within 60 s");
  if (!sweep.running())
    FAIL("the sweep ended before it was killed, saying: " << bijam::test::slurp(w / "stderr"));
  sweep.signal(SIGKILL);
  REQUIRE(WIFSIGNALED(sweep.wait()));
  const std::size_t finished = count_parts(parts);
  REQUIRE(finished >= 3);
  REQUIRE(finished < 12);

  std::string said;
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + out + " --resume --jobs 2", &said) == 0);
  // Exactly the packings that were not finished ran again.
  CHECK_THAT(said, Catch::Contains(std::to_string(finished) + " already done, " +
                                   std::to_string(12 - finished) + " run now"));
  CHECK(table_without_timing(out) == full);
  CHECK_FALSE(fs::exists(parts));

  // A finished sweep resumed does nothing.
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + out + " --resume", &said) == 0);
  CHECK_THAT(said, Catch::Contains("0 run now"));
}

TEST_CASE("shards merge into the unsharded table, and --jobs does not change results",
          "[sweeps][cli]") {
  Workdir w;
  write(w / "g.toml", small_grid);
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / "one.h5") + " --jobs 1") == 0);
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / "two.h5") + " --jobs 2") == 0);
  const std::string one = table_without_timing(w / "one.h5");
  CHECK(one == table_without_timing(w / "two.h5"));

  for (int k = 1; k <= 3; ++k)
    REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / ("part-" + std::to_string(k) + ".h5")) +
                " --shard " + std::to_string(k) + "/3") == 0);
  std::string said;
  REQUIRE(run("merge " + (w / "merged.h5") + " " + (w / "part-1.h5") + " " + (w / "part-2.h5") +
                  " " + (w / "part-3.h5"),
              &said) == 0);
  CHECK(table_without_timing(w / "merged.h5") == one);

  // A missing shard is reported; overlapping inputs and another grid are refused.
  REQUIRE(run("merge " + (w / "partial.h5") + " " + (w / "part-1.h5") + " " + (w / "part-2.h5"),
              &said) == 0);
  CHECK_THAT(said, Catch::Contains("missing"));
  CHECK(run("merge " + (w / "dup.h5") + " " + (w / "part-1.h5") + " " + (w / "part-1.h5")) == 2);
  CHECK_FALSE(fs::exists(w / "dup.h5"));
  write(w / "other.toml", std::string(small_grid) + "phi-max = 0.94\n");
  REQUIRE(run("sweep " + (w / "other.toml") + " -o " + (w / "other.h5") + " --shard 1/3") == 0);
  CHECK(run("merge " + (w / "mix.h5") + " " + (w / "part-2.h5") + " " + (w / "other.h5")) == 2);
  CHECK_FALSE(fs::exists(w / "mix.h5"));
}

TEST_CASE("bad sweep input is refused and leaves the output untouched", "[sweeps][cli]") {
  Workdir w;
  write(w / "g.toml", small_grid);
  write(w / "unknown.toml", std::string(small_grid) + "colour = \"red\"\n");
  write(w / "broken.toml", "delta = [0.5\n");
  write(w / "empty.toml", "delta = []\nxs = [0.1]\n");
  write(w / "range.toml", "delta = [1.5]\nxs = [0.1]\n");
  // An [options] key must be a `bijam run` option.
  write(w / "runopt.toml", "delta = [0.5]\nxs = [0.1]\nN = 48\n[options]\nfrobnicate = 1\n");
  for (const char* g : {"unknown", "broken", "empty", "range", "runopt"}) {
    INFO(g);
    CHECK(run("sweep " + (w / (std::string(g) + ".toml")) + " -o " + (w / "x.h5")) == 2);
    CHECK_FALSE(fs::exists(w / "x.h5"));
  }
  for (const char* shard : {"0/4", "5/4", "x"}) {
    CHECK(run("sweep " + (w / "g.toml") + " -o " + (w / "x.h5") + " --shard " + shard) == 2);
    CHECK_FALSE(fs::exists(w / "x.h5"));
  }
  // --resume onto a sweep of another grid: refused, and the file is unchanged.
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / "done.h5") + " --shard 1/6") == 0);
  const auto before = fs::last_write_time(w / "done.h5");
  const auto size = fs::file_size(w / "done.h5");
  write(w / "other.toml", std::string(small_grid) + "phi-max = 0.94\n");
  CHECK(run("sweep " + (w / "other.toml") + " -o " + (w / "done.h5") + " --shard 1/6 --resume") ==
        2);
  CHECK(run("sweep " + (w / "g.toml") + " -o " + (w / "done.h5") + " --shard 1/6") == 2);
  CHECK(fs::last_write_time(w / "done.h5") == before);
  CHECK(fs::file_size(w / "done.h5") == size);
  CHECK(run("table " + (w / "g.toml")) == 2);
}
