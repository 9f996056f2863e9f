// The include graph against the build graph: every #include "folder/..." in a
// folder's sources must name a library that folder links (directly or through
// what it links, as CMakeLists.txt states it), every bijam library a folder
// links directly must be included by it, and packing/ holds no file IO. Since
// the link graph is checked to be acyclic, so are the includes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// folder -> the bijam folders it links directly, from the bijam_library(...)
// calls and the executable's target_link_libraries line.
std::map<std::string, std::set<std::string>> link_graph(const std::string& cmake) {
  std::map<std::string, std::set<std::string>> g;
  auto deps_of = [](const std::string& list) {
    std::set<std::string> out;
    static const std::regex dep(R"(\bbijam_([a-z]+)\b)");
    for (auto it = std::sregex_iterator(list.begin(), list.end(), dep);
         it != std::sregex_iterator(); ++it)
      out.insert((*it)[1]);
    return out;
  };
  static const std::regex library(R"(bijam_library\(\s*([a-z]+)([^)]*)\))");
  for (auto it = std::sregex_iterator(cmake.begin(), cmake.end(), library);
       it != std::sregex_iterator(); ++it)
    g[(*it)[1]] = deps_of((*it)[2]);
  static const std::regex app(R"(target_link_libraries\(\s*bijam\s+PRIVATE([^)]*)\))");
  std::smatch m;
  if (std::regex_search(cmake, m, app))
    g["app"] = deps_of(m[1]);
  return g;
}

std::set<std::string> reachable(const std::map<std::string, std::set<std::string>>& g,
                                const std::string& from) {
  std::set<std::string> seen;
  std::vector<std::string> todo(g.at(from).begin(), g.at(from).end());
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    if (!seen.insert(n).second || !g.count(n))
      continue;
    todo.insert(todo.end(), g.at(n).begin(), g.at(n).end());
  }
  return seen;
}

// folder -> the folders its sources include (other than itself).
std::map<std::string, std::set<std::string>> include_graph(const fs::path& root,
                                                           const std::set<std::string>& folders,
                                                           std::vector<std::string>& edges) {
  std::map<std::string, std::set<std::string>> g;
  static const std::regex include(R"re(#include\s+"([a-z]+)/[^"]+")re");
  for (const std::string& folder : folders) {
    g[folder];
    for (const auto& entry : fs::directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp")
        continue;
      const std::string text = slurp(entry.path());
      for (auto it = std::sregex_iterator(text.begin(), text.end(), include);
           it != std::sregex_iterator(); ++it) {
        const std::string to = (*it)[1];
        if (to != folder && folders.count(to)) {
          g[folder].insert(to);
          edges.push_back(folder + "/" + entry.path().filename().string() + " -> " + to);
        }
      }
    }
  }
  return g;
}

} // namespace

TEST_CASE("the includes follow the link graph of CMakeLists.txt, one way", "[layering]") {
  const fs::path root = BIJAM_SOURCE_DIR;
  const auto links = link_graph(slurp(root / "CMakeLists.txt"));
  // The rooms as README's layout table names them; each must be in the build. From
  // the bottom: packing, backbone, protocol (the skeleton), fire and dem, backends
  // (registry, RunSpec, execute); io beside them on backbone; stats (on packing) and
  // figures (on io); sweeps; compare, diagram and scaling; app.
  const std::set<std::string> folders = {"packing", "backbone", "protocol", "io",
                                         "fire",    "dem",      "backends", "sweeps",
                                         "stats",   "figures",  "compare",  "diagram",
                                         "scaling", "app"};
  for (const std::string& f : folders) {
    INFO(f);
    REQUIRE(links.count(f) == 1);
  }
  for (const auto& [folder, deps] : links) {
    INFO(folder << " links itself through " << deps.size() << " libraries");
    CHECK(reachable(links, folder).count(folder) == 0);
  }

  std::vector<std::string> edges;
  const auto includes = include_graph(root, folders, edges);
  for (const std::string& e : edges) {
    const std::string from = e.substr(0, e.find('/'));
    const std::string to = e.substr(e.rfind(' ') + 1);
    INFO(e << ": bijam_" << from << " does not link bijam_" << to << ", directly or not");
    CHECK(reachable(links, from).count(to) == 1);
  }
  for (const auto& [folder, deps] : links)
    for (const std::string& dep : deps) {
      INFO("bijam_" << folder << " links bijam_" << dep << " but includes nothing from " << dep
                    << "/");
      CHECK(includes.at(folder).count(dep) == 1);
    }
}

TEST_CASE("packing/ holds physics only: no HDF5, no file formats", "[layering]") {
  const fs::path root = BIJAM_SOURCE_DIR;
  for (const auto& entry : fs::directory_iterator(root / "packing")) {
    const std::string text = slurp(entry.path());
    INFO(entry.path().filename().string());
    CHECK(text.find("hdf5") == std::string::npos);
    CHECK(text.find("<fstream>") == std::string::npos);
    CHECK(text.find("<istream>") == std::string::npos);
  }
}
