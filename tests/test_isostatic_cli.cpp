// The J1 record counts the backbone's contacts against Maxwell's 2 N' - 1 of a
// jammed periodic packing. With a force tolerance well below the contact forces at
// J1 (~1e-8 there), FIRE's J1 state is isostatic or one above.

#include "tests/cli_support.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <string>

using namespace bijam::test;

TEST_CASE("the J1 state of a tight minimisation is isostatic", "[cli]") {
  TempDir dir("iso"), capture("capture");
  for (int seed : {1, 2, 3}) {
    const Outcome o = run_bijam("run --delta 0.714285714 --fn 0.5 -N 128 --quiet --json --ftol "
                                "1e-13 --seed " +
                                    std::to_string(seed),
                                dir.path, capture.path);
    INFO("seed " << seed << ": " << o.err);
    REQUIRE(o.status == 0);
    const auto j = nlohmann::json::parse(o.out);
    const long disks = j["backbone_disks1"].get<long>();
    const long contacts = j["backbone_contacts1"].get<long>();
    INFO("N' = " << disks << ", N_c = " << contacts);
    CHECK(j["isostatic_contacts1"].get<long>() == 2 * disks - 1);
    CHECK(disks > 100); // of 128: a handful of rattlers
    CHECK(contacts >= 2 * disks - 1);
    CHECK(contacts <= 2 * disks + 1);
    // z_backbone is the same count: 2 N_c / N'.
    CHECK(j["Z1_backbone"].get<double>() * static_cast<double>(disks) / 2.0 ==
          Approx(static_cast<double>(contacts)).margin(1e-6));
  }
}
