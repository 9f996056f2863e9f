#include "compare/equivalence.hpp"

#include "stats/sign_test.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <tuple>

namespace bijam {

namespace {

using Key = std::tuple<double, double, std::size_t>;

Key key_of(const CrosscheckPoint& p) {
  return {p.delta, p.xs_requested, p.n};
}

// The most common transition count of one side's seeds at a point.
std::string count_text(const CrosscheckCell& c) {
  return fmt::format("{} of {} seed(s) with two transitions", c.two, c.runs);
}

// The scatter of one seed's difference about its point's mean, pooled over the
// points with at least two paired seeds: sum (n_i - 1) s_i^2 / sum (n_i - 1).
struct Pooled {
  double sd = std::numeric_limits<double>::quiet_NaN();
  std::size_t dof = 0;
};

Pooled pooled_scatter(const std::vector<CrosscheckPoint>& points) {
  double sum = 0.0;
  Pooled out;
  for (const CrosscheckPoint& p : points) {
    if (!p.j1.present || p.j1.pairs < 2 || !std::isfinite(p.j1.error))
      continue;
    const auto n = static_cast<double>(p.j1.pairs);
    sum += (n - 1.0) * p.j1.error * p.j1.error * n; // s_i^2 = n sem_i^2
    out.dof += p.j1.pairs - 1;
  }
  if (out.dof > 0)
    out.sd = std::sqrt(sum / static_cast<double>(out.dof));
  return out;
}

bool within(double value, double error, const EquivalenceOptions& o) {
  return std::fabs(value) <= o.phi_tolerance ||
         (std::isfinite(error) && error > 0.0 && std::fabs(value) <= o.sigmas * error);
}

// Over the paired seeds of every point: how many differ each way, and whether that
// split shows one side finding more second transitions than the other.
struct MapSplit {
  std::size_t paired_seeds = 0, a_more = 0, b_more = 0;
  double p = 1.0;
  bool biased = false;
};

MapSplit map_split(const std::vector<CrosscheckPoint>& points, const EquivalenceOptions& o) {
  MapSplit m;
  for (const CrosscheckPoint& p : points)
    if (p.paired) {
      m.paired_seeds += p.a.runs;
      m.a_more += p.a_more;
      m.b_more += p.b_more;
    }
  m.p = sign_test_p(m.a_more, m.b_more);
  m.biased = m.p < o.count_alpha;
  return m;
}

// What a regime's verdicts were judged with, over all its points.
struct RegimeContext {
  Pooled pooled;
  MapSplit split;
  std::size_t unshared = 0; // runs left out for lack of a partner seed
};

RegimeVerdict judge(const CrosscheckPoint& p, const EquivalenceOptions& o, const Pooled& pooled,
                    const MapSplit& map) {
  RegimeVerdict v;
  v.present = true;
  v.counts_agree_every_seed = p.count_mismatch == 0;
  v.count_p = sign_test_p(p.a_more, p.b_more);
  // Unpaired sides have no seed to test: their majorities are compared instead. Once
  // the map shows one side finding more second transitions, a differing seed anywhere
  // is that excess, not chance.
  v.counts_agree_sign_test =
      p.paired && !map.biased ? v.count_p >= o.count_alpha : v.counts_agree_every_seed;
  v.counts_agree =
      o.count_rule == CountRule::SignTest ? v.counts_agree_sign_test : v.counts_agree_every_seed;
  const double own = p.j1.present && std::isfinite(p.j1.error) ? p.j1.error : 0.0;
  const double shared = p.j1.pairs > 0 && std::isfinite(pooled.sd)
                            ? pooled.sd / std::sqrt(static_cast<double>(p.j1.pairs))
                            : own;
  const double err = o.pooled_errors ? shared : own;
  v.j1_error = err;
  v.j1_agree = p.j1.present && within(p.j1.value, err, o);
  v.j1_agree_own_error = p.j1.present && within(p.j1.value, own, o);
  std::vector<std::string> why;
  if (!v.counts_agree) {
    // A second transition on one side only: say how far above phi_J1 it was found,
    // since one just above the minimum gap is a definition at its edge, not physics.
    const bool dem_two = p.a.two > p.b.two;
    const CrosscheckCell& with = dem_two ? p.a : p.b;
    const std::string split =
        p.paired ? fmt::format(" (seeds differing: {} DEM's, {} FIRE's; sign test p = {:.2g}{})",
                               p.a_more, p.b_more, v.count_p,
                               map.biased ? fmt::format("; over the map {} : {}, one side finds "
                                                        "more",
                                                        map.a_more, map.b_more)
                                          : std::string())
                 : std::string();
    std::string edge;
    if (with.j2.count > 0 && with.j1.count > 0) {
      const double gap = with.j2.mean - with.j1.mean;
      edge = fmt::format(", J2 - J1 = {:.4f}{}", gap,
                         gap < 0.01 ? " (near the 0.005 minimum gap: a borderline second "
                                      "transition)"
                                    : "");
    }
    // n_S1 near n_S* decides the count by a few small disks either way.
    std::string ns;
    if (p.a.ns1.count > 0 && p.b.ns1.count > 0) {
      const bool near = std::fabs(p.a.ns1.mean - o.ns_threshold) <= o.ns_margin ||
                        std::fabs(p.b.ns1.mean - o.ns_threshold) <= o.ns_margin;
      ns = fmt::format("; n_S1 DEM {:.2f}, FIRE {:.2f} against n_S* = {:g}{}", p.a.ns1.mean,
                       p.b.ns1.mean, o.ns_threshold,
                       near ? " (within " + fmt::format("{:g}", o.ns_margin) +
                                  " of it: a borderline second transition)"
                            : "");
    }
    why.push_back(fmt::format("transition counts differ: DEM {}, FIRE {}{}; the second "
                              "transition is {}'s only{}{}",
                              count_text(p.a), count_text(p.b), split, dem_two ? "DEM" : "FIRE",
                              edge, ns));
  }
  if (!p.j1.present)
    why.push_back("phi_J1 missing on one side (a failed or never-jammed run)");
  else if (!v.j1_agree)
    why.push_back(fmt::format("DEM phi_J1 {} FIRE's by {:.4f}{}",
                              p.j1.value > 0 ? "above" : "below", std::fabs(p.j1.value),
                              err > 0.0 ? fmt::format(" ({:.1f} {}standard errors)",
                                                      std::fabs(p.j1.value) / err,
                                                      o.pooled_errors ? "pooled " : "")
                                        : std::string(" (one seed: no error estimate)")));
  if (why.empty()) {
    v.verdict = "agree";
  } else {
    v.verdict = why.front();
    for (std::size_t k = 1; k < why.size(); ++k)
      v.verdict += "; " + why[k];
  }
  return v;
}

RegimeSummary summarise(const std::vector<EquivalencePoint>& points, bool paper,
                        const EquivalenceOptions& o, const RegimeContext& context) {
  RegimeSummary s;
  s.pooled_sd = context.pooled.sd;
  s.pooled_dof = context.pooled.dof;
  s.unshared = context.unshared;
  s.paired_seeds = context.split.paired_seeds;
  s.dem_more = context.split.a_more;
  s.fire_more = context.split.b_more;
  s.count_p = context.split.p;
  std::size_t with_j1 = 0;
  for (const EquivalencePoint& p : points) {
    const auto& cp = paper ? p.paper : p.overdamped;
    const RegimeVerdict& v = paper ? p.paper_verdict : p.overdamped_verdict;
    if (!cp)
      continue;
    ++s.points;
    s.counts_agree += v.counts_agree;
    s.counts_agree_every_seed += v.counts_agree_every_seed;
    s.counts_agree_sign_test += v.counts_agree_sign_test;
    s.j1_agree += v.j1_agree;
    s.both_agree += v.counts_agree && v.j1_agree;
    s.j1_agree_own_error += v.j1_agree_own_error;
    if (cp->j1.present) {
      ++with_j1;
      s.mean_j1 += cp->j1.value;
      s.significant_j1 += std::isfinite(v.j1_error) && v.j1_error > 0.0 &&
                          std::fabs(cp->j1.value) > o.sigmas * v.j1_error;
    }
  }
  if (with_j1)
    s.mean_j1 /= static_cast<double>(with_j1);
  const auto need = o.required_fraction * static_cast<double>(s.points);
  s.passes = s.points > 0 && static_cast<double>(s.counts_agree) >= need &&
             static_cast<double>(s.j1_agree) >= need &&
             (o.count_rule != CountRule::SignTest || s.count_p >= o.count_alpha);
  return s;
}

} // namespace

Equivalence equivalence(const CrosscheckSide& fire, const CrosscheckSide& overdamped,
                        const CrosscheckSide* paper, const EquivalenceOptions& options) {
  Equivalence e;
  e.options = options;
  e.has_paper = paper != nullptr;
  std::map<Key, EquivalencePoint> by_key;
  // Each DEM regime against FIRE, its points merged into one row per grid point.
  auto add = [&](const CrosscheckSide& dem, std::optional<CrosscheckPoint> EquivalencePoint::*slot,
                 RegimeVerdict EquivalencePoint::*verdict) {
    const Crosscheck c = crosscheck(dem, fire);
    const RegimeContext context{pooled_scatter(c.points), map_split(c.points, options), c.unshared};
    for (const CrosscheckPoint& p : c.points) {
      EquivalencePoint& q = by_key[key_of(p)];
      q.delta = p.delta;
      q.xs_requested = p.xs_requested;
      q.n = p.n;
      q.*slot = p;
      q.*verdict = judge(p, options, context.pooled, context.split);
    }
    return context;
  };
  const RegimeContext od =
      add(overdamped, &EquivalencePoint::overdamped, &EquivalencePoint::overdamped_verdict);
  const RegimeContext pp =
      paper ? add(*paper, &EquivalencePoint::paper, &EquivalencePoint::paper_verdict)
            : RegimeContext{};
  for (auto& [k, p] : by_key)
    e.points.push_back(std::move(p));
  e.overdamped = summarise(e.points, false, options, od);
  e.paper = summarise(e.points, true, options, pp);
  return e;
}

} // namespace bijam
