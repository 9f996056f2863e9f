// README's layout table and docs/architecture.md's both name every source folder of the tree,
// and name no folder that is not there: the layout a newcomer reads is the layout that builds.
#include "cli_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

using bijam::test::slurp;
namespace fs = std::filesystem;

namespace {

// The top-level folders holding C++ sources.
std::set<std::string> source_folders(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& dir : fs::directory_iterator(root)) {
    const std::string name = dir.path().filename().string();
    if (!dir.is_directory() || name.front() == '.' || name.rfind("build", 0) == 0)
      continue;
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (f.path().extension() == ".cpp" || f.path().extension() == ".hpp") {
        out.insert(name);
        break;
      }
  }
  return out;
}

// The folders a Markdown table names in its first column as `name/`.
std::set<std::string> table_folders(const std::string& text) {
  std::set<std::string> out;
  static const std::regex row(R"(\n\| ([^|\n]*)\|)");
  static const std::regex folder("`([a-z]+)/`");
  for (auto r = std::sregex_iterator(text.begin(), text.end(), row); r != std::sregex_iterator();
       ++r) {
    const std::string first = (*r)[1];
    for (auto f = std::sregex_iterator(first.begin(), first.end(), folder);
         f != std::sregex_iterator(); ++f)
      out.insert((*f)[1]);
  }
  return out;
}

} // namespace

TEST_CASE("the layout tables of README and architecture.md match the source folders") {
  const fs::path root = BIJAM_SOURCE_DIR;
  const std::set<std::string> tree = source_folders(root);
  REQUIRE(tree.count("packing") == 1);
  REQUIRE(tree.count("app") == 1);
  for (const char* doc : {"README.md", "docs/architecture.md"}) {
    const std::set<std::string> named = table_folders(slurp(root / doc));
    for (const std::string& f : tree) {
      INFO(doc << " has no layout row for " << f << "/");
      CHECK(named.count(f) == 1);
    }
    for (const std::string& f : named) {
      INFO(doc << " names " << f << "/, which is not a folder of the tree");
      CHECK(fs::is_directory(root / f));
    }
  }
}
