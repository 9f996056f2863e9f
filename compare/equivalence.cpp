#include "compare/equivalence.hpp"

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

RegimeVerdict judge(const CrosscheckPoint& p, const EquivalenceOptions& o, const Pooled& pooled) {
  RegimeVerdict v;
  v.present = true;
  v.counts_agree = p.count_mismatch == 0;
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
    why.push_back(fmt::format("transition counts differ: DEM {}, FIRE {}; the second transition "
                              "is {}'s only{}{}",
                              count_text(p.a), count_text(p.b), dem_two ? "DEM" : "FIRE", edge,
                              ns));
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
                        const EquivalenceOptions& o) {
  RegimeSummary s;
  std::size_t with_j1 = 0;
  for (const EquivalencePoint& p : points) {
    const auto& cp = paper ? p.paper : p.overdamped;
    const RegimeVerdict& v = paper ? p.paper_verdict : p.overdamped_verdict;
    if (!cp)
      continue;
    ++s.points;
    s.counts_agree += v.counts_agree;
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
             static_cast<double>(s.j1_agree) >= need;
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
    const std::vector<CrosscheckPoint> points = crosscheck(dem, fire).points;
    const Pooled pooled = pooled_scatter(points);
    for (const CrosscheckPoint& p : points) {
      EquivalencePoint& q = by_key[key_of(p)];
      q.delta = p.delta;
      q.xs_requested = p.xs_requested;
      q.n = p.n;
      q.*slot = p;
      q.*verdict = judge(p, options, pooled);
    }
    return pooled;
  };
  const Pooled od =
      add(overdamped, &EquivalencePoint::overdamped, &EquivalencePoint::overdamped_verdict);
  const Pooled pp =
      paper ? add(*paper, &EquivalencePoint::paper, &EquivalencePoint::paper_verdict) : Pooled{};
  for (auto& [k, p] : by_key)
    e.points.push_back(std::move(p));
  e.overdamped = summarise(e.points, false, options);
  e.overdamped.pooled_sd = od.sd;
  e.overdamped.pooled_dof = od.dof;
  e.paper = summarise(e.points, true, options);
  e.paper.pooled_sd = pp.sd;
  e.paper.pooled_dof = pp.dof;
  return e;
}

} // namespace bijam
