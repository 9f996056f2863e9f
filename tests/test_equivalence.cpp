// The equivalence verdicts on hand-made sides, where every difference is known.
#include "compare/equivalence.hpp"
#include "stats/sign_test.hpp"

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
  EquivalenceOptions every_seed;
  every_seed.count_rule = CountRule::EverySeed;
  const Equivalence e = equivalence(f, d, &p, every_seed);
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

  // By default one differing seed of two is no evidence either way (sign test).
  const Equivalence by_default = equivalence(f, d, &p);
  CHECK(by_default.overdamped.counts_agree == 10);
  CHECK(by_default.overdamped.counts_agree_every_seed == 9);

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
  EquivalenceOptions every_seed;
  every_seed.count_rule = CountRule::EverySeed;
  const RegimeVerdict near = equivalence(f, d, nullptr, every_seed).points[0].overdamped_verdict;
  CHECK_FALSE(near.counts_agree);
  CHECK_THAT(near.verdict, Catch::Contains("n_S1 DEM 0.55, FIRE 0.65") &&
                               Catch::Contains("borderline second transition"));
  // Far from n_S* (0.2 and 0.9), the cause is not the threshold's edge.
  const CrosscheckSide f2 = side("fire", {with_ns1(run(0.2, 0.1, 1, 1, 0.88), 0.9)});
  const CrosscheckSide d2 = side("dem", {with_ns1(run(0.2, 0.1, 1, 2, 0.881, 0.9), 0.2)});
  const RegimeVerdict far = equivalence(f2, d2, nullptr, every_seed).points[0].overdamped_verdict;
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

TEST_CASE("sign test: exact two-sided binomial p-values", "[equivalence]") {
  CHECK(sign_test_p(0, 0) == 1.0);
  CHECK(sign_test_p(3, 3) == 1.0);
  CHECK(sign_test_p(1, 0) == 1.0);
  CHECK(sign_test_p(6, 0) == Approx(2.0 / 64.0).epsilon(1e-12));
  CHECK(sign_test_p(0, 5) == Approx(2.0 / 32.0).epsilon(1e-12));
  // 2 (1 + 12 + 66) / 4096: the two tails of 10 : 2 out of 12.
  CHECK(sign_test_p(10, 2) == Approx(2.0 * 79.0 / 4096.0).epsilon(1e-12));
  CHECK(sign_test_p(2, 10) == sign_test_p(10, 2));
}

TEST_CASE("equivalence: counts by every seed or by the sign test, at the point and over the map",
          "[equivalence]") {
  // Twenty points of six seeds, phi_J1 equal. Borderline points, where each side
  // finds a second transition on a different seed, fail every-seed but not the
  // sign test. Then: the same borderline points, but DEM's extra transitions
  // outnumber FIRE's over the map (13 : 1), which the map-wide test rejects; and
  // one point where DEM has a second transition on all six seeds and FIRE on none.
  auto grid = [](int borderline, int one_sided, bool all_six) {
    std::vector<CrosscheckRun> fire, dem;
    for (int k = 0; k < 20; ++k) {
      const double delta = 0.04 * (k + 1);
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        int f = 1, d = 1;
        if (k < borderline) {
          f = seed == 1 ? 2 : 1; // one seed each way
          d = seed == 2 ? 2 : 1;
        } else if (k < borderline + one_sided) {
          d = seed <= 2 ? 2 : 1; // DEM only, two seeds
        }
        if (all_six && k == 19)
          d = 2;
        fire.push_back(run(delta, 0.1, seed, f, 0.9, f == 2 ? 0.91 : std::nan("")));
        dem.push_back(run(delta, 0.1, seed, d, 0.9, d == 2 ? 0.91 : std::nan("")));
      }
    }
    return std::pair{side("fire", fire), side("dem", dem)};
  };
  EquivalenceOptions sign;
  sign.count_rule = CountRule::SignTest;

  const auto [f1, d1] = grid(3, 0, false);
  EquivalenceOptions every_seed;
  every_seed.count_rule = CountRule::EverySeed;
  const Equivalence strict = equivalence(f1, d1, nullptr, every_seed);
  CHECK(strict.overdamped.counts_agree == 17);
  CHECK(strict.overdamped.counts_agree_every_seed == 17);
  CHECK(strict.overdamped.counts_agree_sign_test == 20);
  CHECK_FALSE(strict.overdamped.passes); // 85 %
  CHECK(strict.overdamped.paired_seeds == 120);
  CHECK(strict.overdamped.dem_more == 3);
  CHECK(strict.overdamped.fire_more == 3);
  CHECK(strict.overdamped.count_p == 1.0);
  const Equivalence tested = equivalence(f1, d1, nullptr, sign);
  CHECK(tested.overdamped.counts_agree == 20);
  CHECK(tested.overdamped.passes);
  CHECK(tested.points[0].overdamped_verdict.verdict == "agree");
  CHECK(tested.points[0].overdamped_verdict.count_p == 1.0);

  // Over the map DEM's extra transitions win 3 + 2 x 5 = 13 to 3 (p = 0.021):
  // no point alone is significant, the map is.
  const auto [f2, d2] = grid(3, 5, false);
  const Equivalence biased = equivalence(f2, d2, nullptr, sign);
  // Each point alone passes its sign test; with the map's excess shown, every point
  // whose seeds differ disagrees.
  CHECK(biased.overdamped.counts_agree == 12);
  CHECK(biased.overdamped.counts_agree_sign_test == 12);
  CHECK_THAT(biased.points[0].overdamped_verdict.verdict,
             Catch::Contains("over the map 13 : 3, one side finds more"));
  CHECK(biased.overdamped.dem_more == 13);
  CHECK(biased.overdamped.fire_more == 3);
  CHECK(biased.overdamped.count_p == Approx(sign_test_p(13, 3)));
  CHECK(biased.overdamped.count_p < 0.05);
  CHECK_FALSE(biased.overdamped.passes);

  // Six of six seeds one way fails the point's own test (p = 1/32).
  const auto [f3, d3] = grid(0, 0, true);
  const Equivalence six = equivalence(f3, d3, nullptr, sign);
  const RegimeVerdict& last = six.points.back().overdamped_verdict;
  CHECK_FALSE(last.counts_agree);
  CHECK(last.count_p == Approx(1.0 / 32.0));
  CHECK_THAT(last.verdict, Catch::Contains("seeds differing: 6 DEM's, 0 FIRE's"));
}

TEST_CASE("crosscheck: sides with different seeds are paired on the seeds both hold",
          "[equivalence]") {
  // FIRE seeds 1-3, DEM seeds 1-2 (+0.001 and +0.002 above FIRE's): paired on 1
  // and 2, seed 3 left out. Sharing a single seed, the sides are compared by their
  // means instead.
  const CrosscheckSide f = side("fire", {run(0.5, 0.3, 1, 1, 0.850), run(0.5, 0.3, 2, 1, 0.852),
                                         run(0.5, 0.3, 3, 2, 0.860, 0.87)});
  const CrosscheckSide d = side("dem", {run(0.5, 0.3, 1, 1, 0.851), run(0.5, 0.3, 2, 1, 0.854)});
  const Crosscheck c = crosscheck(d, f);
  REQUIRE(c.points.size() == 1);
  const CrosscheckPoint& p = c.points[0];
  CHECK(p.paired);
  CHECK(p.unshared == 1);
  CHECK(c.unshared == 1);
  CHECK(p.b.runs == 2);
  CHECK(p.j1.pairs == 2);
  CHECK(p.j1.value == Approx(0.0015));
  CHECK(p.count_mismatch == 0);
  const CrosscheckSide d1 = side("dem", {run(0.5, 0.3, 1, 1, 0.851), run(0.5, 0.3, 4, 1, 0.853)});
  const CrosscheckPoint q = crosscheck(d1, f).points[0];
  CHECK_FALSE(q.paired);
  CHECK(q.unshared == 0);
  CHECK(q.j1.pairs == 0);
  CHECK(q.j1.value == Approx(0.852 - (0.850 + 0.852 + 0.860) / 3.0));
}
