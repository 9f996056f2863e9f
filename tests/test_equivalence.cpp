// The equivalence verdicts on hand-made sides, where every difference is known.
#include "compare/equivalence.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace bijam;

namespace {

CrosscheckRun run(double delta, double xs, std::uint64_t seed, int transitions, double j1,
                  double j2 = std::nan("")) {
  CrosscheckRun r;
  r.delta = delta;
  r.xs_requested = xs;
  r.xs = xs;
  r.fn = 0.5;
  r.n = 1000;
  r.seed = seed;
  r.finished = true;
  r.transitions = transitions;
  r.phi_j1 = j1;
  r.phi_j2 = j2;
  return r;
}

CrosscheckSide side(const char* name, std::vector<CrosscheckRun> runs) {
  CrosscheckSide s;
  s.source = name;
  s.kind = "sweep";
  s.label = name;
  s.runs = std::move(runs);
  return s;
}

} // namespace

TEST_CASE("equivalence: agreement within the tolerance or the errors, counts per seed",
          "[equivalence]") {
  // Ten points: at nine DEM is within 0.001 of FIRE with the same counts; at the
  // tenth (delta 0.9) it is 0.01 above on both seeds (paired error 0) and finds a
  // second transition on seed 2 that FIRE does not.
  std::vector<CrosscheckRun> fire, dem, paper;
  for (int k = 0; k < 10; ++k) {
    const double delta = 0.1 * (k + 1) - 0.05;
    for (std::uint64_t seed : {1, 2}) {
      const double j1 = 0.84 + 0.001 * k + 0.0005 * static_cast<double>(seed);
      fire.push_back(run(delta, 0.2, seed, 1, j1));
      const bool bad = k == 9;
      dem.push_back(bad ? run(delta, 0.2, seed, seed == 2 ? 2 : 1, j1 + 0.01, j1 + 0.03)
                        : run(delta, 0.2, seed, 1, j1 + 0.001));
      paper.push_back(run(delta, 0.2, seed, 1, j1 + 0.004));
    }
  }
  const CrosscheckSide f = side("fire", fire), d = side("dem", dem), p = side("paper", paper);
  const Equivalence e = equivalence(f, d, &p);
  REQUIRE(e.points.size() == 10);
  CHECK(e.overdamped.points == 10);
  CHECK(e.overdamped.counts_agree == 9);
  CHECK(e.overdamped.j1_agree == 9);
  CHECK(e.overdamped.both_agree == 9);
  CHECK(e.overdamped.passes); // 9 of 10 = 90 %
  CHECK(e.overdamped.mean_j1 == Approx((9 * 0.001 + 0.01) / 10));
  const EquivalencePoint& worst = e.points.back();
  CHECK(worst.delta == Approx(0.95));
  CHECK_FALSE(worst.overdamped_verdict.counts_agree);
  CHECK_FALSE(worst.overdamped_verdict.j1_agree);
  CHECK_THAT(worst.overdamped_verdict.verdict,
             Catch::Contains("transition counts differ") && Catch::Contains("DEM phi_J1 above"));
  // Paper damping: 0.004 above everywhere with no seed scatter in the difference, so
  // no point agrees on phi_J1, while the counts all do.
  CHECK(e.paper.counts_agree == 10);
  CHECK(e.paper.j1_agree == 0);
  CHECK(e.paper.mean_j1 == Approx(0.004));
  CHECK_FALSE(e.paper.passes);

  // A wider tolerance accepts the paper regime's offset.
  EquivalenceOptions loose;
  loose.phi_tolerance = 0.005;
  CHECK(equivalence(f, d, &p, loose).paper.j1_agree == 10);
}

TEST_CASE("equivalence: a difference within two standard errors agrees", "[equivalence]") {
  // Per-seed differences +0.004 and -0.001: mean 0.0015 (within 0.002 anyway); with
  // +0.006 and +0.001 the mean 0.0035 exceeds 0.002 but its error is 0.0025, so
  // 1.4 sigma: agree.
  const CrosscheckSide f = side("fire", {run(0.5, 0.3, 1, 1, 0.85), run(0.5, 0.3, 2, 1, 0.85)});
  const CrosscheckSide d = side("dem", {run(0.5, 0.3, 1, 1, 0.856), run(0.5, 0.3, 2, 1, 0.851)});
  const Equivalence e = equivalence(f, d, nullptr);
  REQUIRE(e.points.size() == 1);
  CHECK(e.points[0].overdamped->j1.value == Approx(0.0035));
  CHECK(e.points[0].overdamped_verdict.j1_agree);
  EquivalenceOptions strict;
  strict.sigmas = 1.0;
  CHECK_FALSE(equivalence(f, d, nullptr, strict).points[0].overdamped_verdict.j1_agree);
  CHECK_FALSE(e.has_paper);
}

TEST_CASE("equivalence: a count mismatch with n_S1 near n_S* is named borderline",
          "[equivalence]") {
  // FIRE: one transition with n_S1 = 0.65 (small disks already in the cluster);
  // DEM: two with n_S1 = 0.55. Both lie within 0.1 of n_S* = 0.6.
  auto with_ns1 = [](CrosscheckRun r, double ns1) {
    r.n_s1 = ns1;
    return r;
  };
  const CrosscheckSide f = side("fire", {with_ns1(run(0.2, 0.1, 1, 1, 0.88), 0.65)});
  const CrosscheckSide d = side("dem", {with_ns1(run(0.2, 0.1, 1, 2, 0.881, 0.9), 0.55)});
  const RegimeVerdict near = equivalence(f, d, nullptr).points[0].overdamped_verdict;
  CHECK_FALSE(near.counts_agree);
  CHECK_THAT(near.verdict, Catch::Contains("n_S1 DEM 0.55, FIRE 0.65") &&
                               Catch::Contains("borderline second transition"));
  // Far from n_S* (0.2 and 0.9), the cause is not the threshold's edge.
  const CrosscheckSide f2 = side("fire", {with_ns1(run(0.2, 0.1, 1, 1, 0.88), 0.9)});
  const CrosscheckSide d2 = side("dem", {with_ns1(run(0.2, 0.1, 1, 2, 0.881, 0.9), 0.2)});
  const RegimeVerdict far = equivalence(f2, d2, nullptr).points[0].overdamped_verdict;
  CHECK_THAT(far.verdict, Catch::Contains("n_S1 DEM 0.20, FIRE 0.90"));
  CHECK_THAT(far.verdict, !Catch::Contains("borderline second transition"));
}

TEST_CASE("equivalence: standard errors pooled over the points, or each point's own",
          "[equivalence]") {
  // Nine points whose two seeds differ from FIRE by +d and -d (d = 0.003: a mean 0,
  // one seed's scatter 0.003 sqrt(2)); a tenth whose seeds differ by 0.0025 and
  // 0.0026: mean 0.00255 > 0.002, its own error 0.00005 (51 sigma), the pooled
  // one about 0.003 (under 1 sigma).
  std::vector<CrosscheckRun> fire, dem;
  for (int k = 0; k < 10; ++k) {
    const double delta = 0.1 * (k + 1);
    for (std::uint64_t seed : {1, 2}) {
      fire.push_back(run(delta, 0.2, seed, 1, 0.85));
      const double d = k < 9 ? (seed == 1 ? 0.003 : -0.003) : (seed == 1 ? 0.0025 : 0.0026);
      dem.push_back(run(delta, 0.2, seed, 1, 0.85 + d));
    }
  }
  const CrosscheckSide f = side("fire", fire), d = side("dem", dem);
  const Equivalence pooled = equivalence(f, d, nullptr);
  const double s = std::sqrt((9 * 2 * 0.003 * 0.003 + 0.5 * 0.0001 * 0.0001) / 10.0);
  CHECK(pooled.overdamped.pooled_dof == 10);
  CHECK(pooled.overdamped.pooled_sd == Approx(s).epsilon(1e-9));
  const RegimeVerdict& last = pooled.points.back().overdamped_verdict;
  CHECK(last.j1_error == Approx(s / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(last.j1_agree);
  CHECK_FALSE(last.j1_agree_own_error);
  CHECK(pooled.overdamped.j1_agree == 10);
  CHECK(pooled.overdamped.j1_agree_own_error == 9);
  EquivalenceOptions own;
  own.pooled_errors = false;
  const Equivalence separate = equivalence(f, d, nullptr, own);
  CHECK(separate.overdamped.j1_agree == 9);
  CHECK_THAT(separate.points.back().overdamped_verdict.verdict,
             Catch::Contains("DEM phi_J1 above") && Catch::Contains("(51.0 standard errors)"));
}

TEST_CASE("equivalence: files with more seeds pool into one side, the same packing twice is "
          "refused",
          "[equivalence]") {
  const CrosscheckSide a = side("a.h5", {run(0.5, 0.3, 1, 1, 0.85), run(0.5, 0.3, 2, 1, 0.851)});
  const CrosscheckSide b = side("b.h5", {run(0.5, 0.3, 3, 1, 0.852)});
  const CrosscheckSide both = pooled_side({a, b});
  CHECK(both.runs.size() == 3);
  CHECK(both.source == "a.h5 + b.h5");
  const CrosscheckSide again = side("c.h5", {run(0.5, 0.3, 2, 1, 0.851)});
  CHECK_THROWS_WITH(pooled_side({a, again}),
                    Catch::Contains("'a.h5' and 'c.h5' both hold") && Catch::Contains("seed 2"));
}
