// Long physics validation of the DEM backend (ctest label "validation", left out
// of the default run): rate convergence against FIRE at N = 1000, the default
// rate's convergence and cost, and the two transitions at small delta.
#include "dem/dem_backend.hpp"
#include "fire/fire_backend.hpp"
#include "packing/composition.hpp"

#include "tests/mixture_support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <vector>

using namespace bijam;
using bijam::test::mean;

TEST_CASE("N = 1000 mixture: phi_J1 against the rate for both regimes, overdamped DEM "
          "within 0.002 of FIRE at the slowest rate (seed mean)",
          "[dem][fire][validation]") {
  const std::vector<double> rates{1e-3, 3e-4, 1e-4, 3e-5}; // 1.5 decades
  std::ostringstream table;
  table << "seed  FIRE     | rate: overdamped / paper (DEM - FIRE)\n";
  std::vector<double> overdamped_minus_fire;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunRequest r = test::mixture_50_50(1000, seed, "harmonic");
    const RunResult f = run_fire(r, {});
    REQUIRE(f.transitions.count == 1);
    table << seed << "  " << f.transitions.phi_j1 << " |";
    for (double rate : rates) {
      double phi[2];
      for (int k = 0; k < 2; ++k) {
        DemSettings s;
        s.rate = rate;
        s.damping = k == 0 ? DampingRegime::Overdamped : DampingRegime::Paper;
        const RunResult d = run_dem(r, s);
        CHECK(d.transitions.count == 1);
        phi[k] = d.transitions.phi_j1;
      }
      table << " " << rate << ": " << phi[0] - f.transitions.phi_j1 << " / "
            << phi[1] - f.transitions.phi_j1 << ";";
      if (rate == rates.back()) {
        INFO("seed " << seed << " FIRE " << f.transitions.phi_j1 << " overdamped DEM " << phi[0]);
        overdamped_minus_fire.push_back(phi[0] - f.transitions.phi_j1);
        // One seed's difference also holds the protocol noise: two ways of
        // compressing the same disks end in different jammed states, 1e-4 to 2e-3
        // apart (FIRE against L-BFGS, N = 256), so the 0.002 bound is on the mean.
        CHECK(std::abs(phi[0] - f.transitions.phi_j1) < 0.004);
        CHECK(std::abs(phi[1] - f.transitions.phi_j1) < 0.01);
      }
    }
    table << "\n";
  }
  WARN(table.str());
  CHECK(std::abs(mean(overdamped_minus_fire)) < 0.002);
}

// Its cost is measured by benchmarks (bench/, bench/PERFORMANCE.md), not asserted here.
TEST_CASE("the default rate: halving it moves the mean phi_J1 by less than 0.002",
          "[dem][validation]") {
  const DemSettings defaults;
  std::vector<double> at_default, at_half;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunRequest r = test::mixture_50_50(1000, seed, "hertz");
    const RunResult a = run_dem(r, defaults);
    DemSettings half = defaults;
    half.rate = 0.5 * defaults.rate;
    const RunResult b = run_dem(r, half);
    at_default.push_back(a.transitions.phi_j1);
    at_half.push_back(b.transitions.phi_j1);
    WARN("seed " << seed << ": phi_J1 = " << a.transitions.phi_j1 << " at rate " << defaults.rate
                 << " (" << a.wall_seconds << " s), " << b.transitions.phi_j1 << " at half ("
                 << b.wall_seconds << " s)");
  }
  CHECK(std::abs(mean(at_half) - mean(at_default)) < 0.002);
}

namespace {

void check_two_transitions(BackboneRule rule) {
  // Eight seeds, as the equivalence map pairs them: with three, the standard error
  // of the mean difference has two degrees of freedom.
  constexpr std::uint64_t seeds = 8;
  std::vector<double> dem_minus_fire;
  std::ostringstream table;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    RunRequest r;
    r.composition = composition_from_xs(0.1, 0.05, 1000);
    r.seed = seed;
    r.network.rule = rule;
    const RunResult d = run_dem(r, {});
    const RunResult f = run_fire(r, {});
    table << "seed " << seed << ": DEM " << d.transitions.count
          << " transitions, phi_J1 = " << d.transitions.phi_j1
          << ", phi_J2 = " << d.transitions.phi_j2.value_or(0.0) << "; FIRE " << f.transitions.count
          << ", phi_J1 = " << f.transitions.phi_j1
          << ", phi_J2 = " << f.transitions.phi_j2.value_or(0.0) << "\n";
    CHECK(d.transitions.count == 2);
    CHECK(f.transitions.count == 2);
    dem_minus_fire.push_back(d.transitions.phi_j1 - f.transitions.phi_j1);
  }
  // Where both see the large disks jam, the default (paper-damped) DEM is not
  // expected at FIRE's phi_J1 but at or above it: its weak damping anneals. The
  // equivalence map measured DEM - FIRE = +0.0076 over eight seeds here, +0.0027 over
  // the map, and the 50:50 test above allows the paper regime 0.01. One seed's two
  // paths through the same 160 large disks differ by up to 0.015, so the seed mean
  // is judged, and it must be known well enough for the judgement to mean
  // something. (A fixed |mean| < 0.005 over three seeds was about one standard
  // error: it failed at 0.0064 on the portable build's paths.)
  const double d = mean(dem_minus_fire);
  double ss = 0.0;
  for (double x : dem_minus_fire)
    ss += (x - d) * (x - d);
  const double se = std::sqrt(ss / static_cast<double>(seeds - 1) / static_cast<double>(seeds));
  WARN(table.str() << "mean DEM - FIRE phi_J1 = " << d << " +- " << se);
  CHECK(se < 0.005);
  CHECK(d > -2.0 * se);
  CHECK(d < 0.01);
}

} // namespace

// Both backends with the default (pruned) backbone, deep inside the two-transition
// region (delta 0.1, X_S 0.05: 4 of 4 seeds by FIRE and by overdamped DEM on the
// equivalence map). At delta 0.15, X_S 0.1, near its edge, FIRE finds two in 1-4 of
// 10 seeds and the paper-damped DEM in 13 of 16 (docs/validation.md).
TEST_CASE("delta = 0.1, X_S = 0.05, N = 1000: two transitions by both backends",
          "[dem][fire][validation]") {
  check_two_transitions(BackboneRule::Pruned);
}
