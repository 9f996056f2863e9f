#include "app/study_driver.hpp"
#include "io/file_ends.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string scratch_file(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / ("bijam-file-ends-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

} // namespace

TEST_CASE("head_of and tail_of give the first and last bytes of a file") {
  const std::string text("\x89PNG\r\n\x1a\n-middle-%%EOF", 21);
  const std::string path = scratch_file("picture", text);
  CHECK(bijam::head_of(path, 8) == text.substr(0, 8));
  CHECK(bijam::tail_of(path, 5) == "%%EOF");
  // Fewer bytes than asked where the file is shorter.
  CHECK(bijam::head_of(path, 4096) == text);
  CHECK(bijam::tail_of(path, 4096) == text);
  CHECK(bijam::head_of(path, 0).empty());
  CHECK(bijam::tail_of(path, 0).empty());
  fs::remove(path);
}

TEST_CASE("head_of and tail_of of an empty or missing file are empty") {
  const std::string empty = scratch_file("empty", "");
  CHECK(bijam::head_of(empty, 8).empty());
  CHECK(bijam::tail_of(empty, 8).empty());
  const std::string missing = (fs::path(empty).parent_path() / "missing").string();
  CHECK(bijam::head_of(missing, 8).empty());
  CHECK(bijam::tail_of(missing, 8).empty());
  fs::remove_all(fs::path(empty).parent_path());
}

TEST_CASE("option_values lists every value an option is given") {
  using bijam::app::option_values;
  CHECK(option_values({"--init", "a.data", "-N", "64", "--init", "b.xyz"}, "--init") ==
        std::vector<std::string>{"a.data", "b.xyz"});
  CHECK(option_values({"-N", "64"}, "--init").empty());
  // A trailing option without a value gives none.
  CHECK(option_values({"-N", "64", "--init"}, "--init").empty());
}
