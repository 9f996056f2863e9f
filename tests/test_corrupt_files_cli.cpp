// A damaged file is refused in one line with exit 2, never a crash: 16 random bytes
// of a run file or a sweep file overwritten, 30 times each (a fixed seed, so a
// failure reproduces), read back by the commands that read them.

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using namespace bijam::test;

namespace {

void damage(const fs::path& from, const fs::path& to, std::mt19937_64& rng) {
  std::string bytes = slurp(from);
  std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  for (int k = 0; k < 16; ++k)
    bytes[where(rng)] = static_cast<char>(value(rng));
  std::ofstream(to, std::ios::binary) << bytes;
}

// Exit 0 (the bytes hit numbers only) or 2 with one line; anything else (a signal,
// exit 1, a message from libhdf5) fails.
void survives(const std::string& args, const fs::path& cwd, int round) {
  TempDir capture("capture");
  const Outcome o = run_bijam(args, cwd, capture.path);
  INFO("round " << round << ": bijam " << args << "\nstatus " << o.status << "\nstderr: " << o.err);
  CHECK((o.status == 0 || o.status == 2));
  if (o.status == 2) {
    CHECK(lines(o.err) == 1);
    CHECK(o.err.rfind("bijam: ", 0) == 0);
  }
}

} // namespace

TEST_CASE("byte-flipped run and sweep files never crash a reader", "[cli]") {
  TempDir dir("corrupt"), capture("capture");
  {
    std::ofstream(dir.path / "grid.toml")
        << "backend = \"fire\"\nN = 16\ndelta = [0.714285714]\nfn = [0.5]\nseeds = [1, 2]\n";
  }
  REQUIRE(
      run_bijam("run --delta 0.714285714 --fn 0.5 -N 16 --quiet -o run.h5", dir.path, capture.path)
          .status == 0);
  REQUIRE(
      run_bijam("sweep grid.toml -o sweep.h5 --quiet --jobs 1", dir.path, capture.path).status ==
      0);
  std::mt19937_64 rng(12);
  for (int round = 0; round < 30; ++round) {
    damage(dir.path / "run.h5", dir.path / "bad-run.h5", rng);
    survives("export bad-run.h5 -o bad.xyz --force", dir.path, round);
    damage(dir.path / "sweep.h5", dir.path / "bad-sweep.h5", rng);
    survives("table bad-sweep.h5", dir.path, round);
    survives("export bad-sweep.h5 --task 1 -o bad.xyz --force", dir.path, round);
  }
}
