#include "dem/dem_backend.hpp"
#include "fire/fire_backend.hpp"
#include "packing/composition.hpp"

#include "tests/mixture_support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

using namespace bijam;
using bijam::test::mean;

namespace {

// FIRE's result for a seed, computed once for all the test cases of this file.
const RunResult& fire_result(std::size_t n, std::uint64_t seed) {
  static std::map<std::pair<std::size_t, std::uint64_t>, RunResult> cache;
  auto it = cache.find({n, seed});
  if (it == cache.end())
    it = cache
             .emplace(std::make_pair(n, seed),
                      run_fire(test::mixture_50_50(n, seed, "harmonic"), {}))
             .first;
  return it->second;
}

RunResult dem_result(std::size_t n, std::uint64_t seed, DampingRegime regime, double rate) {
  DemSettings s;
  s.damping = regime;
  s.rate = rate;
  return run_dem(test::mixture_50_50(n, seed, "harmonic"), s);
}

// The rate of the default (not validation) comparison: slow enough that the mean
// overdamped difference to FIRE is within the per-seed scatter, fast enough for ctest.
constexpr double kRate = 1e-4;

} // namespace

TEST_CASE("N = 256 mixture: DEM with the paper's damping within 0.01 of FIRE, one transition each",
          "[dem][fire][physics]") {
  std::vector<double> diffs;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RunResult& f = fire_result(256, seed);
    const RunResult d = dem_result(256, seed, DampingRegime::Paper, kRate);
    INFO("seed " << seed << ": FIRE phi_J1 = " << f.transitions.phi_j1
                 << ", DEM (paper) phi_J1 = " << d.transitions.phi_j1);
    CHECK(f.transitions.count == 1);
    CHECK(d.transitions.count == 1);
    CHECK(std::abs(d.transitions.phi_j1 - f.transitions.phi_j1) < 0.01);
    diffs.push_back(d.transitions.phi_j1 - f.transitions.phi_j1);
  }
  WARN("paper damping, rate " << kRate << ": mean DEM - FIRE = " << mean(diffs));
}

// The same disks mostly jam within 5e-4 of each other in both backends, but now
// and then one of them ends in another basin: with the disks labelled along the
// Hilbert curve, seeds 1, 2, 4, 5 differ by +3e-4, -3e-4, +2e-4, +5e-4 and seed 3
// by -3.6e-3. So four of the five seeds must agree within 0.003.
TEST_CASE("N = 256 mixture: overdamped DEM within 0.003 of FIRE seed by seed in 4 of 5 seeds",
          "[dem][fire][physics]") {
  std::vector<double> diffs;
  int agree = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RunResult& f = fire_result(256, seed);
    const RunResult d = dem_result(256, seed, DampingRegime::Overdamped, kRate);
    UNSCOPED_INFO("seed " << seed << ": FIRE phi_J1 = " << f.transitions.phi_j1
                          << ", DEM (overdamped) phi_J1 = " << d.transitions.phi_j1);
    CHECK(d.transitions.count == 1);
    agree += std::abs(d.transitions.phi_j1 - f.transitions.phi_j1) < 0.003 ? 1 : 0;
    diffs.push_back(d.transitions.phi_j1 - f.transitions.phi_j1);
  }
  CHECK(agree >= 4);
  WARN("overdamped, rate " << kRate << ": mean DEM - FIRE = " << mean(diffs));
}
