#include "fire/fire_backend.hpp"
#include "packing/composition.hpp"

#include "tests/mixture_support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace bijam;
using bijam::test::mean;

namespace {

RunRequest mixture_50_50(std::size_t n, std::uint64_t seed) {
  return test::mixture_50_50(n, seed, "harmonic");
}

} // namespace

TEST_CASE("50:50 mixture at N = 256 jams once, near phi = 0.84", "[fire][physics]") {
  std::vector<double> phis;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RunResult r = run_fire(mixture_50_50(256, seed), FireSettings{});
    INFO("seed " << seed << " phi_J1 = " << r.transitions.phi_j1);
    CHECK(r.converged);
    CHECK(r.transitions.count == 1);
    REQUIRE(r.state_j1);
    // phi_J1 coincides with the jump of n_L: most large disks are in the backbone
    // at phi_J1 (Z >= 4; at isostaticity many have Z = 3, so not all), none just below.
    CHECK(r.state_j1->observables.n_large > 0.5);
    CHECK(r.state_j1->observables.energy_per_particle > 1e-16);
    const Trace* dec = r.trace("decompression");
    REQUIRE(dec);
    const StateObservables* below = nullptr;
    for (const auto& s : dec->states)
      if (s.phi < r.transitions.phi_j1 && (!below || s.phi > below->phi))
        below = &s;
    REQUIRE(below);
    CHECK(below->n_large == 0.0);
    CHECK(r.transitions.phi_j1 - below->phi < 2e-5);
    phis.push_back(r.transitions.phi_j1);
  }
  const double m = mean(phis);
  INFO("mean phi_J1 = " << m);
  CHECK(m >= 0.83);
  CHECK(m <= 0.85);
}

TEST_CASE("phi_J1 is bracketed to the requested resolution", "[fire]") {
  const RunResult r = run_fire(mixture_50_50(128, 4), FireSettings{});
  REQUIRE(r.transitions.count >= 1);
  const Trace* dec = r.trace("decompression");
  REQUIRE(dec);
  // The highest unjammed state below phi_J1 lies within the resolution of it.
  double below = 0.0;
  for (const auto& s : dec->states)
    if (s.phi < r.transitions.phi_j1 && s.energy_per_particle <= 1e-16)
      below = std::max(below, s.phi);
  CHECK(r.transitions.phi_j1 - below <= FireSettings{}.j1_resolution * 1.0000001);
  CHECK(r.transitions.phi_j1 - below > 0.0);
}

TEST_CASE("FIRE and L-BFGS agree on phi_J1, and it is converged in the force tolerance",
          "[fire][convergence]") {
  // Below jamming every overlap-free configuration is a minimum, so two minimisers
  // compressing the same disks stop at different ones and jam in different states
  // (their phi_J1 differ by about the seed-to-seed spread, 1e-3 at N = 256). The
  // claim that can hold, and the one phi_J rests on, is that decompressing one
  // jammed configuration gives the same phi_J1 whichever minimiser follows it.
  const RunRequest request = mixture_50_50(256, 2);
  FireSettings fire;
  FireSettings lbfgs;
  lbfgs.decompression_minimiser = "lbfgs";
  FireSettings tight;
  tight.minimisation.relative_force_tolerance = fire.minimisation.relative_force_tolerance / 100.0;
  const RunResult a = run_fire(request, fire);
  const RunResult b = run_fire(request, lbfgs);
  const RunResult c = run_fire(request, tight);
  INFO("fire " << a.transitions.phi_j1 << " lbfgs " << b.transitions.phi_j1 << " tight "
               << c.transitions.phi_j1);
  REQUIRE(a.transitions.count == 1);
  REQUIRE(b.transitions.count == 1);
  REQUIRE(c.transitions.count == 1);
  CHECK(std::abs(a.transitions.phi_j1 - b.transitions.phi_j1) < 1e-4);
  CHECK(std::abs(a.transitions.phi_j1 - c.transitions.phi_j1) < 1e-5);
}

TEST_CASE("validation: 50:50 mixture at N = 1024 over 10 seeds", "[fire][validation]") {
  std::vector<double> phis;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RunResult r = run_fire(mixture_50_50(1024, seed), FireSettings{});
    CHECK(r.transitions.count == 1);
    phis.push_back(r.transitions.phi_j1);
    WARN("N = 1024 seed " << seed << " phi_J1 = " << r.transitions.phi_j1);
  }
  const double m = mean(phis);
  WARN("mean phi_J1 = " << m);
  CHECK(m >= 0.836);
  CHECK(m <= 0.848);
}

namespace {

void check_two_transitions(BackboneRule rule) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RunRequest r;
    r.composition = composition_from_xs(0.1, 0.05, 1000);
    r.seed = seed;
    r.network.rule = rule;
    const RunResult res = run_fire(r, FireSettings{});
    WARN("seed " << seed << " transitions " << res.transitions.count << " phi_J1 "
                 << res.transitions.phi_j1 << " phi_J2 " << res.transitions.phi_j2.value_or(0.0)
                 << " n_S(J1) of all "
                 << (res.state_j1 ? res.state_j1->observables.n_small_of_all : -1.0)
                 << " alpha(J2) "
                 << (res.state_j2 ? res.state_j2->observables.mean_overlap : -1.0));
    CHECK(res.transitions.count == 2);
    REQUIRE(res.transitions.phi_j2);
    CHECK(*res.transitions.phi_j2 - res.transitions.phi_j1 > 0.005);
    // The paper: overlaps at the second transition stay below 1 % of d_L.
    REQUIRE(res.state_j2);
    CHECK(res.state_j2->observables.mean_overlap < 0.01);
  }
}

} // namespace

// Deep inside the two-transition region: delta 0.1, X_S 0.05 (4 of 4 seeds on the
// equivalence map). At delta 0.15, X_S 0.1, near the region's edge under the default
// definitions since the relative force tolerance, FIRE finds two transitions in only
// 1-4 of 10 seeds (docs/validation.md), so that point no longer tests "jams twice".
TEST_CASE("validation: delta = 0.1, X_S = 0.05 jams twice (default, pruned backbone)",
          "[fire][validation]") {
  check_two_transitions(BackboneRule::Pruned);
}

// The paper's Z >= 4 class counted as the backbone: quasi-static packings sit near
// isostaticity, where much of the rigid cluster has Z = 3, so n_S (of all disks)
// stays below n_S* = 0.6 all the way to phi_max = 0.95 (0.37-0.44, seeds 1-3) and only
// one transition is found. Asserted, so that a change of this finding is seen.
TEST_CASE("validation: with the Z >= 4 backbone delta = 0.15, X_S = 0.1 never reaches n_S*",
          "[fire][validation]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RunRequest r;
    r.composition = composition_from_xs(0.15, 0.1, 1000);
    r.seed = seed;
    r.network.rule = BackboneRule::Paper;
    const RunResult res = run_fire(r, FireSettings{});
    double top_ns = 0.0;
    for (const Trace& t : res.traces)
      for (const StateObservables& s : t.states)
        top_ns = std::max(top_ns, s.n_small_of_all);
    WARN("seed " << seed << ": highest n_S of all " << top_ns << ", phi_J1 "
                 << res.transitions.phi_j1);
    CHECK(res.transitions.count == 1);
    CHECK(top_ns < r.locator.ns_threshold);
    CHECK(top_ns > 0.2); // the small disks do join, only not enough of them
  }
}
