// Whole runs on 1, 2 and 3 threads write the same run file: every dataset and every attribute
// of `h5dump` (doubles printed to 17 significant digits, so to the bit), but for what records
// how the run was started and how long it took (provenance_*, wall_s). The default suite runs
// a harmonic quench of 4096 disks (every loop of the FIRE backend split in two); the
// validation set both backends at N = 20000.
#include "cli_support.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace bijam::test;

namespace {

// h5dump of `file` without the file's name and the attribute blocks that say how the run was
// started or how long it took.
std::string dump_without_provenance(const TempDir& dir, const std::string& file) {
  const std::string text = dir.file(file + ".txt");
  REQUIRE(std::system(("h5dump -m %.17g '" + dir.file(file) + "' > '" + text + "'").c_str()) == 0);
  std::istringstream in(slurp(text));
  std::string kept, line, skip_until;
  std::getline(in, line); // HDF5 "path" {
  while (std::getline(in, line)) {
    if (!skip_until.empty()) {
      if (line == skip_until)
        skip_until.clear();
      continue;
    }
    const std::size_t at = line.find("ATTRIBUTE \"");
    if (at != std::string::npos && (line.compare(at, 22, "ATTRIBUTE \"provenance_") == 0 ||
                                    line.compare(at, 18, "ATTRIBUTE \"wall_s\"") == 0)) {
      skip_until = line.substr(0, at) + "}";
      continue;
    }
    kept += line + "\n";
  }
  return kept;
}

void same_file_on_any_threads(const std::string& run, const std::string& tag) {
  TempDir dir(tag), cap(tag + "_cap");
  std::vector<std::string> dumps;
  for (const char* threads : {"1", "2", "3"}) {
    const std::string out = std::string("t") + threads + ".h5";
    const Outcome o = run_bijam(run + " --quiet -o " + out + " --threads " + threads, dir.path,
                                cap.path, "", "timeout 3000");
    INFO(run << " --threads " << threads << "\n" << o.err);
    // Three threads where the process may use fewer CPUs are refused: then 1 and 2 only.
    if (o.status == 2 && o.err.find("CPUs this process may use") != std::string::npos &&
        std::string(threads) == "3") {
      WARN("this process may use 2 CPUs: T = 3 not tried");
      continue;
    }
    REQUIRE((o.status == 0 || o.status == 3));
    dumps.push_back(dump_without_provenance(dir, out));
  }
  REQUIRE(dumps.size() >= 2);
  CHECK(dumps[0].find("DATASET \"positions\"") != std::string::npos);
  for (std::size_t k = 1; k < dumps.size(); ++k)
    CHECK(dumps[k] == dumps[0]);
}

} // namespace

TEST_CASE("a FIRE quench of 4096 disks writes the same file on 1, 2 and 3 threads",
          "[cli][threads]") {
  same_file_on_any_threads(
      "run --delta 0.714285714 --fn 0.5 -N 4096 --contact harmonic --protocol quench",
      "threads_file_fire");
}

TEST_CASE("FIRE and DEM runs of 20000 disks write the same files on 1, 2 and 3 threads",
          "[cli][threads][validation]") {
  same_file_on_any_threads(
      "run --delta 0.714285714 --fn 0.5 -N 20000 --contact harmonic --protocol quench",
      "threads_file_fire_20000");
  same_file_on_any_threads("run --backend dem --delta 0.4 --xs 0.3 -N 20000 --rate 1e-3",
                           "threads_file_dem_20000");
}
