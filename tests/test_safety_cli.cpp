// Issue 12's bad inputs, each through the real executable: exit 2, one line on
// stderr, and no file made, replaced or removed. Every input here was seen to run
// forever, crash, clamp, or destroy a user's file before.

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <sys/file.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace bijam::test;

namespace {

const std::string quick = "--delta 0.714285714 --fn 0.5 -N 16";

// Every file under dir with its contents, so "nothing touched" is one comparison.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    m[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
  return m;
}

// Runs `args` in dir and checks the contract for bad input.
void refused(const std::string& args, const TempDir& dir, const std::string& says = "") {
  TempDir capture("capture");
  const auto before = snapshot(dir.path);
  const Outcome o = run_bijam(args, dir.path, capture.path);
  INFO("bijam " << args << "\nstdout: " << o.out << "\nstderr: " << o.err);
  CHECK(o.status == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.rfind("bijam: ", 0) == 0);
  CHECK(o.err.find("CLI11") == std::string::npos);
  if (!says.empty())
    CHECK(o.err.find(says) != std::string::npos);
  CHECK(snapshot(dir.path) == before);
}

const char* small_grid = "backend = \"fire\"\nN = 16\ndelta = [0.714285714]\nfn = [0.5]\n"
                         "seeds = [1]\n";

} // namespace

TEST_CASE("resolutions, steps and rates that cannot end are refused with their bound", "[cli]") {
  TempDir dir("bounds");
  refused("run " + quick + " --j1-resolution 1e-17", dir, "1e-12");
  refused("run " + quick + " --j1-resolution 1e-300", dir, "--j1-resolution");
  refused("run " + quick + " --j2-resolution 1e-17", dir, "--j2-resolution");
  refused("run " + quick + " --phi-step 1e-300", dir, "1e-06");
  refused("run " + quick + " --max-iterations 100000000000", dir, "--max-iterations");
  refused("run " + quick + " --backend dem --sample-dphi 1e-300", dir, "--sample-dphi");
  refused("run " + quick + " --backend dem --rate 1e-300", dir, "--rate");
  refused("run " + quick + " --backend dem --compaction-rate 1e-20", dir, "--compaction-rate");
  refused("run " + quick + " --persistence 2000000", dir, "--persistence");
}

TEST_CASE("numbers are decimal, finite and in range, never clamped or read as 0", "[cli]") {
  TempDir dir("numbers");
  refused("run --delta 0.5 --xs 0.1 -N 2000000000000", dir, "at most 10000000");
  refused("run --delta 0.5 --xs 0.1 -N 99999999999999999999", dir, "-N");
  refused("run --delta 0.5 --xs 0.1 -N 0x40", dir, "0x40");
  refused("run --delta 0x10 --xs 0.1 -N 16", dir, "0x10");
  refused("run --delta '' --xs 0.1 -N 16", dir, "--delta");
  refused("run " + quick + " --persistence 99999999999999999999", dir, "--persistence");
  refused("run " + quick + " --ftol inf", dir, "--ftol");
  refused("run " + quick + " --skin inf", dir, "--skin");
  refused("run " + quick + " --skin 2", dir, "--skin");
  refused("run " + quick + " --seed -1", dir, "--seed");
  refused("run " + quick + " --seed 1.5", dir, "--seed");
  refused("run " + quick + " --seed 18446744073709551616", dir, "--seed");
  refused("run " + quick + " --phi-max nan", dir, "--phi-max");
  // The commands registered last follow the same rule, each numeric option of theirs.
  refused("reanalyse in.h5 -o out.h5 --min-gap 0x1", dir, "0x1");
  refused("reanalyse in.h5 -o out.h5 --ns-threshold nan", dir, "--ns-threshold");
  refused("reanalyse in.h5 -o out.h5 --min-rise inf", dir, "--min-rise");
  refused("reanalyse in.h5 -o out.h5 --min-nl 0x1", dir, "0x1");
  refused("reanalyse in.h5 -o out.h5 --ns1-window ''", dir, "--ns1-window");
  refused("equivalence a.h5 b.h5 -o eq --tolerance inf", dir, "--tolerance");
  refused("equivalence a.h5 b.h5 -o eq --sigmas 0x2", dir, "0x2");
  refused("analyse in.xyz --energy-threshold 0x10", dir, "0x10");
  // An option with a range check of its own is held to the rule too.
  refused("sweep grid.toml -o o.h5 --jobs 0x2", dir, "0x2");
  refused("converge --delta 0.5 --xs 0.3 -o c.h5 --jobs 0x2", dir, "0x2");
  refused("scaling --delta 0.5 --xs 0.3 -o s.h5 --jobs 0x2", dir, "0x2");
  refused("run " + quick + " --threads 0x2", dir, "0x2");
  refused("sweep grid.toml -o o.h5 --threads 0x2", dir, "0x2");
  refused("converge --delta 0.5 --xs 0.3 -o c.h5 --threads 0x2", dir, "0x2");
  refused("scaling --delta 0.5 --xs 0.3 -o s.h5 --threads 0x2", dir, "0x2");
  refused("diagram sweep.h5 -o rep --resolution 0x40", dir, "0x40");
}

TEST_CASE("an unknown option is named as typed, with the closest one", "[cli]") {
  TempDir dir("unknown");
  refused("run --detla 0.15 --xs 0.1 -N 16", dir,
          "unknown option '--detla' for 'bijam run' (did "
          "you mean --delta?)");
  refused("sweep grid.toml -o o.h5 --job 2", dir, "did you mean --jobs?");
  write(dir.path / "grid.toml", std::string(small_grid) + "[options]\nphi-stpe = 0.01\n");
  refused("sweep grid.toml -o o.h5", dir, "did you mean --phi-step?");
}

TEST_CASE("a device or coincident disks as the --init file are refused", "[cli]") {
  TempDir dir("init");
  refused("run --init /dev/zero", dir, "not a regular file");
  refused("run --init missing.xyz", dir, "no such file");
  const std::string head = "3\nLattice=\"4 0 0 0 4 0 0 0 1\" "
                           "Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"T T F\"\n";
  write(dir.path / "two.xyz", head + "L 1 1 0 0.5\nL 1 1 0 0.5\nS 3 3 0 0.25\n");
  refused("run --init two.xyz", dir, "same point");
  // Across the periodic boundary is the same point too.
  write(dir.path / "wrap.xyz", head + "L 0 1 0 0.5\nL 4 1 0 0.5\nS 3 3 0 0.25\n");
  refused("run --init wrap.xyz", dir, "same point");
}

TEST_CASE("no command replaces its input or a file it did not write", "[cli]") {
  TempDir dir("overwrite"), capture("capture");
  write(dir.path / "grid.toml", small_grid);
  write(dir.path / "notes.txt", "a user's notes\n");
  REQUIRE(run_bijam("run " + quick + " --quiet -o run.h5", dir.path, capture.path).status == 0);
  REQUIRE(run_bijam("sweep grid.toml -o sweep.h5 --quiet", dir.path, capture.path).status == 0);
  REQUIRE(run_bijam("export run.h5 -o j1.xyz", dir.path, capture.path).status == 0);

  refused("export run.h5 -o run.h5 --format xyz", dir, "also an input");
  refused("export run.h5 -o run.h5 --format xyz --force", dir, "also an input");
  refused("export run.h5 -o grid.toml --format xyz", dir, "--force");
  refused("run " + quick + " -o sweep.h5", dir, "not a bijam run file");
  refused("run " + quick + " -o grid.toml", dir, "not a bijam run file");
  refused("run --init j1.xyz -o j1.xyz", dir, "also an input");
  refused("merge grid.toml sweep.h5", dir, "not a bijam sweep file");
  refused("merge sweep.h5 sweep.h5", dir, "also an input");
  refused("sweep grid.toml -o grid.toml", dir, "not a bijam sweep file");
  refused("sweep grid.toml -o notes.txt --resume", dir, "not a bijam sweep file");
  write(dir.path / "photo.png", "\x89PNG\r\n\x1a\n a user's picture");
  refused("render run.h5 -o photo.png", dir, "not a bijam picture");
  write(dir.path / "j1.gp", "set terminal png\n");
  refused("render run.h5 -o j1.png", dir, "not a bijam picture");

  // What bijam wrote it may replace; anything else with --force.
  CHECK(run_bijam("export run.h5 -o j1.xyz", dir.path, capture.path).status == 0);
  CHECK(run_bijam("run " + quick + " --quiet -o run.h5", dir.path, capture.path).status == 0);
  CHECK(
      run_bijam("export run.h5 -o notes.txt --format xyz --force", dir.path, capture.path).status ==
      0);
  CHECK(slurp(dir.path / "grid.toml") == small_grid);
}

TEST_CASE("bad paths get bijam's one line and exit 2, and make no folder", "[cli]") {
  TempDir dir("paths");
  write(dir.path / "grid.toml", small_grid);
  fs::create_directories(dir.path / "folder");
  refused("sweep grid.toml -o ''", dir, "empty");
  refused("sweep grid.toml -o /proc/x.h5", dir, "/proc/x.h5");
  refused("sweep grid.toml -o nodir/o.h5", dir, "does not exist");
  refused("merge /proc/x.h5 grid.toml", dir, "/proc/x.h5");
  refused("merge out.h5 folder", dir, "is a folder");
  refused("merge out.h5 ''", dir, "no such file");
  refused("merge out.h5 /proc/x.h5", dir, "no such file");
  refused("sweep grid.toml -o o.h5 --shard ''", dir, "shard");
  refused("sweep grid.toml -o o.h5 --jobs 0", dir, "--jobs");
  refused("sweep grid.toml -o o.h5 --jobs -1", dir, "--jobs");
  refused("compare a.h5 b.h5 -o out --worst -1", dir, "--worst");
  refused("diagram a.h5 -o /proc/x", dir);
  refused("converge --delta 0.5 --xs 0.1 -N 16 -o c.h5 --report /proc/x", dir, "/proc");
}

TEST_CASE("grid files: exact unsigned seeds, no repeats, sizes that fit", "[cli]") {
  TempDir dir("grids");
  const std::string head = "backend = \"fire\"\nN = 16\nfn = [0.5]\n";
  auto refused_grid = [&](const std::string& body, const std::string& says) {
    write(dir.path / "g.toml", head + body);
    refused("sweep g.toml -o o.h5", dir, says);
  };
  refused_grid("delta = [0.7]\nseeds = [inf]\n", "seeds must be whole numbers");
  refused_grid("delta = [0.7]\nseeds = [1e30]\n", "seeds must be whole numbers");
  refused_grid("delta = [0.7]\nseeds = [1.5]\n", "seeds must be whole numbers");
  refused_grid("delta = [0.7]\nseeds = [-2]\n", "negative");
  refused_grid("delta = [0.7]\nseeds = [3, 1, 3]\n", "names 3 twice");
  refused_grid("delta = [0.7, 0.5, 0.7]\n", "names 0.7 twice");
  refused_grid("delta = [0.7]\nrealisations = 10000000000\n", "realisations");
  refused_grid("delta = { from = 0.00001, to = 1, step = 0.00001 }\nrealisations = 20\n",
               "at most 1000000");
  write(dir.path / "g.toml", "backend = \"fire\"\nN = 2000000000000\nfn = [0.5]\ndelta = [0.7]\n");
  refused("sweep g.toml -o o.h5", dir, "N must be an integer from 2 to 10000000");
}

TEST_CASE("a seed beyond 2^63 stays unsigned in a grid", "[cli]") {
  TempDir dir("bigseed"), capture("capture");
  write(dir.path / "g.toml", "backend = \"fire\"\nN = 16\nfn = [0.5]\ndelta = [0.714285714]\n"
                             "seeds = [\"18446744073709551615\"]\n");
  const Outcome o = run_bijam("sweep g.toml -o o.h5 --quiet", dir.path, capture.path);
  INFO(o.err);
  REQUIRE(o.status == 0);
  const Outcome t = run_bijam("table o.h5 --csv", dir.path, capture.path);
  CHECK(t.out.find("18446744073709551615") != std::string::npos);
  const Outcome j = run_bijam("table o.h5 --json", dir.path, capture.path);
  CHECK(j.out.find("\"seed\":18446744073709551615") != std::string::npos);
  const Outcome r = run_bijam("run " + quick + " --seed 9223372036854775808 --quiet --json -o r.h5",
                              dir.path, capture.path);
  CHECK(r.out.find("\"seed\":9223372036854775808") != std::string::npos);
}

TEST_CASE("sweeps: a lock against a second writer, stale temporaries removed, missing tasks "
          "said",
          "[cli]") {
  TempDir dir("lock"), capture("capture");
  write(dir.path / "grid.toml", "backend = \"fire\"\nN = 16\ndelta = [0.714285714]\n"
                                "fn = [0.5]\nseeds = [1, 2]\n");
  // Another process holds the output.
  const std::string lock = (dir.path / "o.h5.lock").string();
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, "4242\n", 5) == 5);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  refused("sweep grid.toml -o o.h5", dir, "PID 4242");
  ::close(fd); // the lock is the flock, not the file: a file left behind blocks nothing
  write(dir.path / "o.h5.tmp-999999", "half of a gather");
  const Outcome shard =
      run_bijam("sweep grid.toml -o o.h5 --shard 1/2 --quiet", dir.path, capture.path);
  INFO(shard.err);
  REQUIRE(shard.status == 0);
  CHECK_FALSE(fs::exists(dir.path / "o.h5.tmp-999999"));
  CHECK_FALSE(fs::exists(dir.path / "o.h5.lock"));
  REQUIRE(run_bijam("merge m.h5 o.h5", dir.path, capture.path).status == 0);
  const Outcome t = run_bijam("table m.h5", dir.path, capture.path);
  CHECK(t.status == 0);
  CHECK(t.err.find("1 of its 2 tasks missing") != std::string::npos);
}

TEST_CASE("an interrupted sweep says how far it got", "[cli]") {
  TempDir dir("interrupt"), capture("capture");
  write(dir.path / "grid.toml", "backend = \"fire\"\nN = 400\ndelta = [0.714285714]\n"
                                "fn = [0.5]\nrealisations = 8\n");
  const fs::path err = capture.path / "stderr";
  Background sweep({"sweep", "grid.toml", "-o", "o.h5", "--jobs", "1", "--quiet"}, dir.path, err);
  // A finished packing in o.h5.parts/ means the sweep is under way with its handler set,
  // with the packings after it left for the signal to interrupt.
  if (!wait_for(
          [&] { return count_files(dir.path / "o.h5.parts", ".h5") > 0 || !sweep.running(); }))
    FAIL("the sweep finished no packing within 60 s");
  if (!sweep.running())
    FAIL("bijam ended before it was signalled, saying: " << slurp(err));
  sweep.signal(SIGTERM);
  sweep.wait();
  const std::string said = slurp(err);
  INFO(said);
  CHECK(said.find("packings done; rerun with --resume") != std::string::npos);
  CHECK(lines(said) == 1);
}

TEST_CASE("export and render take --task K for a run stored in a sweep file", "[cli]") {
  TempDir dir("task"), capture("capture");
  write(dir.path / "grid.toml", small_grid);
  REQUIRE(run_bijam("sweep grid.toml -o sweep.h5 --quiet", dir.path, capture.path).status == 0);
  refused("export sweep.h5 -o a.xyz", dir, "give --task K");
  refused("export sweep.h5 --task 5 -o a.xyz", dir, "no stored run for task 5");
  refused("render sweep.h5 -o a.png", dir, "give --task K");
  const Outcome e = run_bijam("export sweep.h5 --task 0 -o a.xyz", dir.path, capture.path);
  INFO(e.err);
  CHECK(e.status == 0);
  CHECK(slurp(dir.path / "a.xyz").rfind("16\n", 0) == 0);
  const Outcome r =
      run_bijam("render sweep.h5 --task 0 --fractions -o f.png", dir.path, capture.path);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(fs::exists(dir.path / "f.png"));
  refused("export a.xyz --task 0 -o b.xyz", dir, "not one");
}

TEST_CASE("output names up to the file system's 255 characters can be written", "[cli]") {
  TempDir dir("longname"), capture("capture");
  write(dir.path / "grid.toml", small_grid);
  const std::string run_name = std::string(250, 'r') + ".h5";   // 253 characters
  const std::string sweep_name = std::string(249, 's') + ".h5"; // 252 characters
  const Outcome r = run_bijam("run " + quick + " --quiet -o " + run_name, dir.path, capture.path);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(fs::exists(dir.path / run_name));
  const Outcome s = run_bijam("sweep grid.toml --quiet -o " + sweep_name, dir.path, capture.path);
  INFO(s.err);
  CHECK(s.status == 0);
  CHECK(fs::exists(dir.path / sweep_name));
  // Nothing else is left: no temporary, no lock, no parts folder.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path))
    entries += e.path().filename() != "grid.toml";
  CHECK(entries == 2);
}
