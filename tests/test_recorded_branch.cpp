// The one branch recorder: a dynamic branch keeps only the configurations a
// transition can sit on, and every transition the locator finds on any trace,
// with any persistence, is among them.
#include "backbone/transitions.hpp"
#include "protocol/recorded_branch.hpp"

#include <catch2/catch.hpp>
#include <cstddef>
#include <random>

using namespace bijam;

namespace {

// A decompression of `n` states (phi falling) whose rigidity and n_S flip at
// random, so the rigid stretch and the n_S run end anywhere.
Trace random_branch(std::size_t n, std::mt19937_64& rng, double flip) {
  std::bernoulli_distribution flips(flip);
  Trace t{"decompression", {}};
  bool rigid = true, joined = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (flips(rng))
      rigid = !rigid;
    if (flips(rng))
      joined = !joined;
    StateObservables s;
    s.phi = 0.9 - 1e-4 * static_cast<double>(k);
    s.energy_per_particle = rigid ? 1e-6 : 1e-20;
    s.pressure = rigid ? 1e-3 : 1e-9;
    s.n_large = rigid ? 0.9 : 0.0;
    s.n_small = joined ? 0.8 : 0.1;
    s.n_large_of_all = 0.5 * s.n_large;
    s.n_small_of_all = 0.5 * s.n_small;
    t.states.push_back(s);
  }
  return t;
}

} // namespace

TEST_CASE("a dynamic branch keeps the configurations of every state a transition can sit on",
          "[recorder]") {
  std::mt19937_64 rng(7);
  Packing p;
  p.box = 3.0;
  p.radius = {0.5, 0.5};
  p.species = {Species::Large, Species::Large};
  for (double flip : {0.01, 0.1, 0.5})
    for (std::size_t persistence : {1u, 3u})
      for (int trial = 0; trial < 50; ++trial) {
        LocatorOptions loc;
        loc.persistence = persistence;
        loc.min_gap = 0.0;
        loc.min_rise = 0.0;
        const Trace t = random_branch(200, rng, flip);
        RecordedBranch kept("decompression", loc);
        RecordedBranch all("decompression");
        for (std::size_t k = 0; k < t.states.size(); ++k) {
          p.pos = {0.1 * static_cast<double>(k), 1.0, 2.0, 2.0};
          kept.add(t.states[k], p, static_cast<double>(k));
          all.add(t.states[k], p);
        }
        // Exactly the first, the last, and both sides of every flag change.
        std::size_t expected = 0;
        for (std::size_t k = 0; k < t.states.size(); ++k) {
          const auto f = [&](std::size_t i) { return transition_flags(t.states[i], loc); };
          const bool keep =
              k == 0 || k + 1 == t.states.size() || f(k) != f(k - 1) || f(k) != f(k + 1);
          INFO("state " << k);
          CHECK((kept.kept(k) == keep));
          CHECK(all.kept(k));
          if (keep) {
            ++expected;
            CHECK(kept.positions[k] == all.positions[k]);
            CHECK(kept.kinetic[k] == static_cast<double>(k));
          }
        }
        CHECK((expected < t.states.size() || flip == 0.5));
        const Transitions tr = locate_transitions(t, loc);
        if (tr.count > 0)
          CHECK(kept.kept(tr.index_j1));
        if (tr.index_j2)
          CHECK(kept.kept(*tr.index_j2));
      }
}

TEST_CASE("a trace-only branch keeps no configuration", "[recorder]") {
  Packing p;
  p.box = 2.0;
  p.radius = {0.5};
  p.species = {Species::Large};
  p.pos = {1.0, 1.0};
  RecordedBranch b = RecordedBranch::trace_only("compression");
  for (int k = 0; k < 5; ++k)
    b.add(StateObservables{}, p);
  CHECK(b.trace.states.size() == 5);
  for (std::size_t k = 0; k < 5; ++k)
    CHECK_FALSE(b.kept(k));
}
