// `bijam run --protocol`: the quench protocol behind the same command, file and keys.
#include "cli_support.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

using namespace bijam::test;

namespace {

const std::string mixture = "run --delta 0.714285714 --fn 0.5 -N 64 --seed 2 --contact harmonic ";

std::vector<std::string> keys(const std::string& json_line) {
  std::vector<std::string> out;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(json_line);
  for (auto it = j.begin(); it != j.end(); ++it)
    out.push_back(it.key());
  return out;
}

} // namespace

TEST_CASE("run --protocol quench: same JSON keys as decompress, protocol in the file",
          "[cli][quench]") {
  TempDir dir("quench_cli");
  const Outcome q = run_bijam(mixture + "--protocol quench --json --quiet -o q.h5", dir.path,
                              dir.path.parent_path());
  REQUIRE(q.status == 0);
  const Outcome d = run_bijam(mixture + "--json --quiet", dir.path, dir.path.parent_path());
  REQUIRE(d.status == 0);
  CHECK(keys(q.out) == keys(d.out));
  CHECK(nlohmann::json::parse(q.out)["transitions"].get<int>() >= 1);
  const std::string cmd = "h5dump -a /parameters/protocol '" + dir.file("q.h5") + "'";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe))
    text += buf;
  ::pclose(pipe);
  CHECK(text.find("\"quench\"") != std::string::npos);
}

TEST_CASE("run --protocol and --above-points reject what is not allowed", "[cli][quench]") {
  TempDir dir("quench_bad");
  for (const std::string& bad :
       {std::string("--protocol anneal"), std::string("--above-points -1"),
        std::string("--above-points 1001"), std::string("--backend dem --protocol quench")}) {
    const Outcome o = run_bijam(mixture + bad + " -o x.h5", dir.path, dir.path.parent_path());
    INFO(bad << ": " << o.err);
    CHECK(o.status == 2);
    CHECK(lines(o.err) == 1);
    CHECK(!fs::exists(dir.file("x.h5")));
  }
}
