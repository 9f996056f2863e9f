// `bijam scaling`: the study end to end at small N, resuming, and refusing bad input.
#include "cli_support.hpp"
#include "fire/fire_protocols.hpp"
#include "in_process_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace bijam::test;
using bijam::test::InProcess;

namespace {

const std::string study = "scaling --delta 0.714285714 --fn 0.5 --contact harmonic --sizes "
                          "64,96,128 --seeds 1-2 --protocols quench,decompress --above-points 5 "
                          "--jobs 2 --quiet --json ";

bool non_empty(const fs::path& p) {
  return fs::exists(p) && fs::file_size(p) > 0;
}

} // namespace

TEST_CASE("scaling: phi_J against N for both protocols, exponents above J1, report, resume",
          "[cli][scaling]") {
  TempDir dir("scaling");
  const Outcome o = run_bijam(study + "-o s.h5", dir.path, dir.path.parent_path());
  INFO(o.err);
  REQUIRE(o.status == 0);
  const auto j = nlohmann::json::parse(o.out);
  const DescribedDatasets d = described_datasets(dir.file("s.h5"));
  CHECK(d.datasets > 100);
  CHECK(d.units == d.datasets);
  CHECK(d.descriptions == d.datasets);
  CHECK(j["runs"] == 12);
  CHECK(j["ran"] == 12);
  REQUIRE(j["lines"].size() == 2); // J1 of each protocol; no second transition at 50:50
  for (const auto& line : j["lines"]) {
    CHECK(line["transition"] == 1);
    REQUIRE(line["sizes"].size() == 3);
    for (const auto& row : line["sizes"]) {
      CHECK(row["found"] == 2);
      CHECK(row["mean"].get<double>() > 0.80);
      CHECK(row["mean"].get<double>() < 0.87);
    }
    CHECK(line["fixed_nu"]["ok"] == true);
    CHECK(line["free_nu"]["ok"] == true);
    // Harmonic: P linear in phi - phi_J (N = 128 is small, so a wide margin).
    CHECK(line["exponents"]["P"]["mean"].get<double>() == Approx(1.0).margin(0.15));
    CHECK(line["exponents"]["P"]["runs"] == 2); // N >= 1000 absent: the largest N is used
  }
  for (const char* f : {"report.md", "size.png", "size.gp", "size.dat", "response_J1.png"})
    CHECK(non_empty(dir.path / "s" / f));
  CHECK(!fs::exists(dir.path / "s" / "response_J2.png"));
  CHECK(slurp(dir.path / "s" / "report.md").find("phi_J(inf)") != std::string::npos);

  // Resumed: every run is already done, and the same numbers come out.
  const Outcome again = run_bijam(study + "-o s.h5 --resume", dir.path, dir.path.parent_path());
  REQUIRE(again.status == 0);
  const auto k = nlohmann::json::parse(again.out);
  CHECK(k["ran"] == 0);
  CHECK(k["already_done"] == 12);
  CHECK(k["lines"] == j["lines"]);
  // Without --resume an existing study is not replaced.
  const Outcome refused = run_bijam(study + "-o s.h5", dir.path, dir.path.parent_path());
  CHECK(refused.status == 2);
  CHECK(lines(refused.err) == 1);
}

TEST_CASE("scaling: the second transition and the small disks' sub-network above it",
          "[cli][scaling]") {
  TempDir dir("scaling_j2");
  const Outcome o = run_bijam("scaling --delta 0.15 --xs 0.1 --sizes 300 --seeds 1-3 "
                              "--protocols quench --above-points 5 --jobs 2 --quiet --json -o "
                              "j2.h5",
                              dir.path, dir.path.parent_path());
  INFO(o.err);
  REQUIRE(o.status == 0);
  const auto j = nlohmann::json::parse(o.out);
  REQUIRE(j["lines"].size() == 2);
  const auto& j2 = j["lines"][1];
  CHECK(j2["transition"] == 2);
  CHECK(j2["sizes"][0]["found"].get<int>() >= 1);
  for (const char* name : {"P_excess", "Z_excess", "P_small", "Z_small"})
    CHECK(j2["exponents"].contains(name));
  // One size: no N -> infinity fit, said so.
  CHECK(j2["fixed_nu"]["ok"] == false);
  CHECK(non_empty(dir.path / "j2" / "response_J2.png"));
}

TEST_CASE("scaling: bad input is refused before anything runs", "[cli][scaling]") {
  TempDir dir("scaling_bad");
  const std::string base = "scaling --delta 0.714285714 --fn 0.5 -o x.h5 ";
  for (const std::string& bad :
       {std::string("--sizes 10"), std::string("--sizes 64,64"), std::string("--sizes 64,abc"),
        std::string("--protocols anneal"), std::string("--seeds 3-1"), std::string("-N 100"),
        std::string("--seed 2"), std::string("--protocol quench"), std::string("--above-points 2"),
        std::string("--nu 0"), std::string("--z-fit-min 1"), std::string("--phi-step -1")}) {
    const Outcome o = run_bijam(base + bad, dir.path, dir.path.parent_path());
    INFO(bad << ": " << o.err);
    CHECK(o.status == 2);
    CHECK(lines(o.err) == 1);
    CHECK(!fs::exists(dir.file("x.h5")));
    CHECK(!fs::exists(dir.file("x.h5.parts")));
  }
}

TEST_CASE("scaling: a FIRE protocol registered in the table is accepted by --protocols",
          "[cli][scaling]") {
  // The decompression protocol's row again, under a name of this test's (a word: the report
  // names gnuplot functions after the protocols).
  const bijam::FireProtocolEntry* decompress =
      bijam::fire_protocols().find_if_present("decompress");
  REQUIRE(decompress);
  bijam::fire_protocols().add("again", *decompress);
  TempDir dir("scaling_registered");
  const InProcess o = run_in_process(
      words("scaling --delta 0.714285714 --fn 0.5 --contact harmonic --sizes 32,48 --seeds 1 "
            "--protocols again --above-points 3 --jobs 1 --quiet --json -o " +
            dir.file("s.h5")));
  INFO(o.err);
  REQUIRE(o.status == 0);
  const auto j = nlohmann::json::parse(o.out);
  CHECK(j["runs"] == 2);
  REQUIRE(j["lines"].size() == 1);
  CHECK(j["lines"][0]["protocol"] == "again");

  const InProcess unknown = run_in_process({"scaling", "--protocols", "anneal", "-o", "x.h5"});
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("allowed are decompress, quench or again, "
                                          "or several, comma-separated"));
}
