#include "diagram/paper_claims.hpp"

#include "diagram/diagram_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <numeric>

namespace bijam {

using diagram::DiagramAnalysis;
using diagram::mean_or_nan;
using diagram::ns_over_nl;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Grid values come from TOML ranges, so equal values differ in the last bits.
constexpr double same = 1e-9;

// One measured grid point in plain coordinates.
struct Node {
  std::size_t i = 0, j = 0; // grid indices (delta, composition)
  double delta = 0.0, xs = 0.0;
  const PointAverage* p = nullptr;
};

// The measured points of one grid row, in composition order.
std::vector<Node> row_nodes(const DiagramGrid& g, std::size_t i) {
  std::vector<Node> out;
  for (std::size_t j = 0; j < g.composition.size(); ++j) {
    const PointAverage* p = g.at(i, j);
    if (p && p->runs > 0)
      out.push_back({i, j, g.delta[i], g.xs(g.delta[i], g.composition[j]), p});
  }
  return out;
}

// Every measured point, row by row.
std::vector<Node> measured_nodes(const DiagramGrid& g) {
  std::vector<Node> out;
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (const Node& n : row_nodes(g, i))
      out.push_back(n);
  return out;
}

std::string fraction_text(std::size_t k, std::size_t n) {
  return fmt::format("{} of {}", k, n);
}

bool enough(std::size_t k, std::size_t n, const ClaimRules& r) {
  return n > 0 && static_cast<double>(k) >= r.region_fraction * static_cast<double>(n) - same;
}

ClaimVerdict verdict_of(bool holds) {
  return holds ? ClaimVerdict::Holds : ClaimVerdict::DoesNotHold;
}

// The error of one point's mean phi_J from the pooled seed scatter; 0 when unknown, which
// the measured text then says.
double point_error(double scatter, std::size_t runs) {
  return std::isfinite(scatter) && runs > 0 ? scatter / std::sqrt(static_cast<double>(runs)) : 0.0;
}

std::string scatter_note(double scatter) {
  return std::isfinite(scatter)
             ? fmt::format("seed scatter of one run {:.4f}, pooled over the points with repeats",
                           scatter)
             : std::string("no seed error: no point has two finished runs");
}

// The grid row nearest to a size ratio, if one lies within 0.011 of it.
long row_near(const DiagramGrid& g, double delta) {
  long best = -1;
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    if (std::abs(g.delta[i] - delta) <= 0.011 &&
        (best < 0 ||
         std::abs(g.delta[i] - delta) < std::abs(g.delta[static_cast<std::size_t>(best)] - delta)))
      best = static_cast<long>(i);
  return best;
}

double phi1(const Node& n) {
  return mean_or_nan(n.p->phi_j1);
}

// The higher transition of a point: phi_J2 where most runs found two, else phi_J1.
double phi_top(const Node& n) {
  return majority_two(*n.p) && n.p->phi_j2.count ? n.p->phi_j2.mean : phi1(n);
}

// Spearman's rank correlation of two equally long samples (ties get their mean rank).
double rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (std::size_t k = 0; k < order.size();) {
      std::size_t m = k;
      while (m + 1 < order.size() && v[order[m + 1]] == v[order[k]])
        ++m;
      for (std::size_t q = k; q <= m; ++q)
        r[order[q]] = 0.5 * static_cast<double>(k + m);
      k = m + 1;
    }
    return r;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / n;
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (rx[k] - mx) * (ry[k] - my);
    sxx += (rx[k] - mx) * (rx[k] - mx);
    syy += (ry[k] - my) * (ry[k] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : nan;
}

// --- the claims ------------------------------------------------------------------------

ClaimCheck two_transition_region(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"two-transitions",
               "Two transitions for delta <= 0.22 at X_S < X_S* (0.21), one above it.",
               fmt::format("Most realisations find two transitions at >= {:.0f} % of the points "
                           "with delta <= {} and X_S < {}, and one at >= {:.0f} % of those with "
                           "delta <= {} and X_S > {}.",
                           100 * r.region_fraction, r.two_delta_max, r.xs_star,
                           100 * r.region_fraction, r.two_delta_max, r.xs_star),
               "", ClaimVerdict::NotTestable};
  std::size_t in = 0, in_two = 0, above = 0, above_one = 0;
  for (const Node& n : measured_nodes(a.grid)) {
    if (n.delta > r.two_delta_max + same)
      continue;
    if (n.xs < r.xs_star - same) {
      ++in;
      in_two += majority_two(*n.p);
    } else if (n.xs > r.xs_star + same) {
      ++above;
      above_one += !majority_two(*n.p);
    }
  }
  c.measured = fmt::format("two at {} points below X_S*, one at {} points above it",
                           fraction_text(in_two, in), fraction_text(above_one, above));
  if (in > 0 && above > 0)
    c.verdict = verdict_of(enough(in_two, in, r) && enough(above_one, above, r));
  else
    c.measured += " (the grid lacks one side)";
  return c;
}

ClaimCheck emerging_point(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"emerging-point", "The emerging point (X_S*, delta*) ~ (0.21, 0.25).",
               fmt::format("Each coordinate of the measured emerging point (the largest X_S and "
                           "delta of the connected two-transition region, ± half the grid "
                           "spacing) within its error plus the paper's own ({} in X_S, {} in "
                           "delta, half its grid spacing) of ({}, {}).",
                           r.xs_star_error, r.delta_star_error, r.xs_star, r.delta_star),
               "", ClaimVerdict::NotTestable};
  const EmergingPoint& e = a.emerging;
  const DiagramGrid& g = a.grid;
  const bool covers = g.delta.front() <= r.delta_star + same && a.xs_lo <= r.xs_star + same;
  if (!e.found) {
    c.measured = "no two-transition region";
    c.verdict = covers ? ClaimVerdict::DoesNotHold : ClaimVerdict::NotTestable;
    if (!covers)
      c.measured += "; the grid does not reach the paper's point";
    return c;
  }
  c.measured =
      fmt::format("({:.3f} ± {:.3f}, {:.3f} ± {:.3f}){}", e.xs, e.xs_error, e.delta, e.delta_error,
                  e.xs_at_edge || e.delta_at_edge ? ", a lower bound: the region "
                                                    "reaches the grid's edge"
                                                  : "");
  const bool xs_ok = std::abs(e.xs - r.xs_star) <= e.xs_error + r.xs_star_error + same;
  const bool delta_ok =
      std::abs(e.delta - r.delta_star) <= e.delta_error + r.delta_star_error + same;
  const bool beyond =
      (e.xs_at_edge && e.xs - e.xs_error > r.xs_star + r.xs_star_error) ||
      (e.delta_at_edge && e.delta - e.delta_error > r.delta_star + r.delta_star_error);
  if (beyond)
    c.verdict = ClaimVerdict::DoesNotHold;
  else if (e.xs_at_edge || e.delta_at_edge)
    c.verdict = ClaimVerdict::NotTestable;
  else
    c.verdict = verdict_of(xs_ok && delta_ok);
  return c;
}

ClaimCheck flat_at_large_delta(const DiagramAnalysis& a, const ClaimRules& r, double scatter) {
  ClaimCheck c{"flat-large-delta",
               "delta >= 0.65: phi_J flat over X_S 0.1-0.8, rising at the extremes.",
               fmt::format("At each size ratio >= {}: phi_J1 spans at most {} over X_S in [{}, "
                           "{}], and at the grid's smallest and largest composition outside that "
                           "band it lies more than 2 standard errors above the band's mean; "
                           "holds at >= {:.0f} % of the size ratios.",
                           r.flat_delta_min, r.flat_band, r.flat_xs_lo, r.flat_xs_hi,
                           100 * r.region_fraction),
               "", ClaimVerdict::NotTestable};
  const DiagramGrid& g = a.grid;
  std::size_t rows = 0, flat = 0, rising = 0, both = 0;
  double widest = 0.0, widest_delta = nan;
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    if (g.delta[i] < r.flat_delta_min - same)
      continue;
    const std::vector<Node> row = row_nodes(g, i);
    std::vector<const Node*> band, low, high;
    for (const Node& n : row) {
      if (!std::isfinite(phi1(n)))
        continue;
      if (n.xs < r.flat_xs_lo - same)
        low.push_back(&n);
      else if (n.xs > r.flat_xs_hi + same)
        high.push_back(&n);
      else
        band.push_back(&n);
    }
    if (band.size() < 3 || low.empty() || high.empty())
      continue;
    ++rows;
    double lo = 1, hi = 0, mean = 0;
    for (const Node* n : band) {
      lo = std::min(lo, phi1(*n));
      hi = std::max(hi, phi1(*n));
      mean += phi1(*n) / static_cast<double>(band.size());
    }
    if (hi - lo > widest) {
      widest = hi - lo;
      widest_delta = g.delta[i];
    }
    const bool is_flat = hi - lo <= r.flat_band + same;
    const Node& first = *low.front();
    const Node& last = *high.back();
    const bool rises = phi1(first) - mean > 2 * point_error(scatter, first.p->runs) &&
                       phi1(last) - mean > 2 * point_error(scatter, last.p->runs);
    flat += is_flat;
    rising += rises;
    both += is_flat && rises;
  }
  if (rows == 0) {
    c.measured = "no size ratio >= 0.65 with compositions inside and on both sides of the band";
    return c;
  }
  c.measured =
      fmt::format("flat at {} size ratios (widest span {:.4f}, at delta = {:.3g}), rising "
                  "at both extremes at {}; both at {} ({})",
                  fraction_text(flat, rows), widest, widest_delta, fraction_text(rising, rows),
                  fraction_text(both, rows), scatter_note(scatter));
  c.verdict = verdict_of(enough(both, rows, r));
  return c;
}

ClaimCheck maximum_at_small_delta(const DiagramAnalysis& a, const ClaimRules& r, double scatter) {
  ClaimCheck c{"maximum-small-delta",
               "delta < 0.65: a maximum of phi_J in X_S, more prominent at lower delta.",
               fmt::format("At each size ratio < {} with three or more compositions, the highest "
                           "phi_J1 lies inside the range and more than 2 standard errors above "
                           "both ends, at >= {:.0f} % of them; its prominence (height above the "
                           "higher end) falls with delta: rank correlation <= {}.",
                           r.maximum_delta_max, 100 * r.region_fraction, r.prominence_rank_max),
               "", ClaimVerdict::NotTestable};
  const DiagramGrid& g = a.grid;
  std::size_t rows = 0, peaked = 0;
  std::vector<double> deltas, prominence;
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    if (g.delta[i] >= r.maximum_delta_max - same)
      continue;
    std::vector<Node> row;
    for (const Node& n : row_nodes(g, i))
      if (std::isfinite(phi1(n)))
        row.push_back(n);
    if (row.size() < 3)
      continue;
    ++rows;
    const auto top = std::max_element(
        row.begin(), row.end(), [](const Node& x, const Node& y) { return phi1(x) < phi1(y); });
    const double ends = std::max(phi1(row.front()), phi1(row.back()));
    const double height = phi1(*top) - ends;
    const bool inside = top != row.begin() && top != row.end() - 1;
    const double err = point_error(scatter, top->p->runs) +
                       point_error(scatter, std::min(row.front().p->runs, row.back().p->runs));
    peaked += inside && height > 2 * err;
    deltas.push_back(g.delta[i]);
    prominence.push_back(std::max(height, 0.0));
  }
  if (rows < 2) {
    c.measured = "fewer than two size ratios < 0.65 with three compositions";
    return c;
  }
  const double rho = rank_correlation(deltas, prominence);
  std::string list;
  for (std::size_t k = 0; k < deltas.size(); ++k)
    list += fmt::format("{}{:.3g}: {:.4f}", k ? ", " : "", deltas[k], prominence[k]);
  c.measured = fmt::format("an inner maximum at {} size ratios; prominence by delta {}; rank "
                           "correlation {:.2f} ({})",
                           fraction_text(peaked, rows), list, rho, scatter_note(scatter));
  c.verdict = verdict_of(enough(peaked, rows, r) && std::isfinite(rho) &&
                         rho <= r.prominence_rank_max + same);
  return c;
}

ClaimCheck plateau_of_j2(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"plateau-j2", "delta = 0.22: a plateau of phi_J2 over a range of X_S.",
               fmt::format("At delta = {}: at least {} consecutive compositions where most "
                           "realisations find a second transition, their mean phi_J2 spanning at "
                           "most {}.",
                           r.plateau_delta, r.plateau_points, r.plateau_band),
               "", ClaimVerdict::NotTestable};
  const long i = row_near(a.grid, r.plateau_delta);
  if (i < 0) {
    c.measured = "the grid has no size ratio 0.22";
    return c;
  }
  std::size_t best = 0, with_j2 = 0;
  double best_lo = nan, best_hi = nan;
  const std::vector<Node> row = row_nodes(a.grid, static_cast<std::size_t>(i));
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (!(majority_two(*row[k].p) && row[k].p->phi_j2.count))
      continue;
    ++with_j2;
    double lo = row[k].p->phi_j2.mean, hi = lo;
    std::size_t m = k;
    while (m + 1 < row.size() && majority_two(*row[m + 1].p) && row[m + 1].p->phi_j2.count &&
           row[m + 1].j == row[m].j + 1) {
      const double v = row[m + 1].p->phi_j2.mean;
      if (std::max(hi, v) - std::min(lo, v) > r.plateau_band + same)
        break;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      ++m;
    }
    if (m - k + 1 > best) {
      best = m - k + 1;
      best_lo = row[k].xs;
      best_hi = row[m].xs;
    }
  }
  if (with_j2 == 0) {
    c.measured = "no second transition at delta = 0.22";
    c.verdict = ClaimVerdict::DoesNotHold;
    return c;
  }
  c.measured = fmt::format("{} composition(s) with a second transition; the longest run within "
                           "{} holds {} (X_S {:.3g}-{:.3g})",
                           with_j2, r.plateau_band, best, best_lo, best_hi);
  c.verdict = verdict_of(best >= r.plateau_points);
  return c;
}

ClaimCheck enhanced_j2(const DiagramAnalysis& a, const ClaimRules& r, double scatter2) {
  ClaimCheck c{"enhanced-j2",
               "delta = 0.15: phi_J2 enhanced (small disks fit the triangular voids).",
               fmt::format("Mean phi_J2 at delta = {} above phi_J at delta = {} (its phi_J2 where "
                           "it has one, else phi_J1) by more than 2 standard errors, over the "
                           "compositions where delta = {} has a second transition.",
                           r.enhanced_delta, r.plateau_delta, r.enhanced_delta),
               "", ClaimVerdict::NotTestable};
  const long lo = row_near(a.grid, r.enhanced_delta), hi = row_near(a.grid, r.plateau_delta);
  if (lo < 0 || hi < 0) {
    c.measured = "the grid lacks delta = 0.15 or 0.22";
    return c;
  }
  double sum = 0, var = 0;
  std::size_t n = 0;
  for (const Node& x : row_nodes(a.grid, static_cast<std::size_t>(lo))) {
    if (!(majority_two(*x.p) && x.p->phi_j2.count))
      continue;
    const PointAverage* y = a.grid.at(static_cast<std::size_t>(hi), x.j);
    if (!y || y->runs == 0)
      continue;
    const Node yn{static_cast<std::size_t>(hi), x.j, a.grid.delta[static_cast<std::size_t>(hi)],
                  0.0, y};
    if (!std::isfinite(phi_top(yn)))
      continue;
    sum += x.p->phi_j2.mean - phi_top(yn);
    const double e = point_error(scatter2, x.p->phi_j2.count), f = point_error(scatter2, y->runs);
    var += e * e + f * f;
    ++n;
  }
  if (n == 0) {
    c.measured = "no second transition at delta = 0.15 with a measured point at 0.22";
    c.verdict = ClaimVerdict::DoesNotHold;
    return c;
  }
  const double mean = sum / static_cast<double>(n);
  const double err = std::sqrt(var) / static_cast<double>(n);
  c.measured = fmt::format("phi_J2(0.15) - phi_J(0.22) = {:+.4f} ± {:.4f} over {} composition(s)",
                           mean, err, n);
  c.verdict = verdict_of(mean > 2 * err && mean > 0);
  return c;
}

// A fraction statement over the points of a region of the diagram.
ClaimCheck fraction_claim(const DiagramAnalysis& a, const ClaimRules& r, std::string id,
                          std::string statement, std::string test,
                          const std::function<bool(const Node&)>& in_region,
                          const std::function<bool(const Node&)>& holds_at,
                          const std::function<std::string(const std::vector<Node>&)>& describe) {
  ClaimCheck c{std::move(id), std::move(statement), std::move(test), "", ClaimVerdict::NotTestable};
  std::vector<Node> region;
  for (const Node& n : measured_nodes(a.grid))
    if (in_region(n))
      region.push_back(n);
  if (region.empty()) {
    c.measured = "the grid has no point in this region";
    return c;
  }
  std::size_t k = 0;
  for (const Node& n : region)
    k += holds_at(n);
  c.measured =
      fmt::format("true at {} points; {}", fraction_text(k, region.size()), describe(region));
  c.verdict = verdict_of(enough(k, region.size(), r));
  return c;
}

std::string range_of(const std::vector<Node>& nodes, const std::function<double(const Node&)>& f,
                     const char* name, int digits = 2) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Node& n : nodes)
    if (std::isfinite(f(n))) {
      lo = std::min(lo, f(n));
      hi = std::max(hi, f(n));
    }
  return std::isfinite(lo) ? fmt::format("{} {:.{}f}-{:.{}f}", name, lo, digits, hi, digits)
                           : fmt::format("{} not measured", name);
}

double nl1(const Node& n) {
  return mean_or_nan(n.p->n_l1);
}
double ns1(const Node& n) {
  return mean_or_nan(n.p->n_s1);
}

std::vector<ClaimCheck> fraction_claims(const DiagramAnalysis& a, const ClaimRules& r) {
  std::vector<ClaimCheck> out;
  const std::string share = fmt::format("at >= {:.0f} % of the points", 100 * r.region_fraction);
  const auto fractions = [](const std::vector<Node>& v) {
    return range_of(v, nl1, "n_L1") + ", " + range_of(v, ns1, "n_S1");
  };
  out.push_back(fraction_claim(
      a, r, "fractions-large-delta", "delta >= 0.6: n_L1 >= 90 % and n_S1 >= 70 %.",
      fmt::format("Mean n_L1 >= {} and n_S1 >= {} {} with delta >= 0.6.", r.nl1_high, r.ns1_high,
                  share),
      [](const Node& n) { return n.delta >= 0.6 - same; },
      [&](const Node& n) { return nl1(n) >= r.nl1_high - same && ns1(n) >= r.ns1_high - same; },
      fractions));
  {
    ClaimCheck c = fraction_claim(
        a, r, "fractions-middle-delta", "0.4 < delta < 0.6: n_L1 constant, n_S1 below 60 %.",
        fmt::format("Mean n_S1 < {} {} with 0.4 < delta < 0.6, and n_L1 spanning at most {} "
                    "over them.",
                    r.ns1_below, share, r.nl_constant_band),
        [](const Node& n) { return n.delta > 0.4 + same && n.delta < 0.6 - same; },
        [&](const Node& n) { return ns1(n) < r.ns1_below; }, fractions);
    if (c.verdict == ClaimVerdict::Holds) {
      double lo = 1, hi = 0;
      for (const Node& n : measured_nodes(a.grid))
        if (n.delta > 0.4 + same && n.delta < 0.6 - same && std::isfinite(nl1(n))) {
          lo = std::min(lo, nl1(n));
          hi = std::max(hi, nl1(n));
        }
      c.verdict = verdict_of(hi - lo <= r.nl_constant_band + same);
    }
    out.push_back(c);
  }
  out.push_back(fraction_claim(
      a, r, "fractions-corner", "delta <= 0.4 and X_S <~ 0.25: n_S1 low, n_L1 high.",
      fmt::format("Mean n_S1 < {} and n_L1 >= {} {} with delta <= {} and X_S <= {}.", r.ns1_low,
                  r.nl1_high, share, r.corner_delta_max, r.corner_xs_max),
      [&](const Node& n) {
        return n.delta <= r.corner_delta_max + same && n.xs <= r.corner_xs_max + same;
      },
      [&](const Node& n) { return ns1(n) < r.ns1_low && nl1(n) >= r.nl1_high - same; }, fractions));
  return out;
}

ClaimCheck residual_in_region(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"residual-ns", "n_S2 - n_S1 > 10 % in the two-transition region.",
               fmt::format("Mean n_S2 - n_S1 over the runs with two transitions above {} at >= "
                           "{:.0f} % of the region's points. Under the default --min-rise 0.1 a "
                           "run counts two transitions only if n_S rose by 0.1, so this checks "
                           "the region's runs, not an independent property.",
                           r.residual_min, 100 * r.region_fraction),
               "", ClaimVerdict::NotTestable};
  const EmergingPoint& e = a.emerging;
  if (!e.found) {
    c.measured = "no two-transition region";
    return c;
  }
  const std::size_t nc = a.grid.composition.size();
  std::size_t k = 0, n = 0;
  double lo = 1, hi = 0;
  for (std::size_t node : e.region) {
    const PointAverage* p = a.grid.at(node / nc, node % nc);
    if (!p || p->dn_s.count == 0)
      continue;
    ++n;
    k += p->dn_s.mean > r.residual_min;
    lo = std::min(lo, p->dn_s.mean);
    hi = std::max(hi, p->dn_s.mean);
  }
  if (n == 0) {
    c.measured = "no residual measured in the region";
    return c;
  }
  c.measured = fmt::format("above {} at {} region points (n_S2 - n_S1 {:.2f}-{:.2f})",
                           r.residual_min, fraction_text(k, n), lo, hi);
  c.verdict = verdict_of(enough(k, n, r));
  return c;
}

ClaimCheck overlaps(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"overlaps", "Mean overlap at J2 below 1 % of d_L, near zero (~1e-4) at J1.",
               fmt::format("Mean <alpha> (in d_L) at J2 below {} at >= {:.0f} % of the points with "
                           "a second transition, and at J1 below {} at >= {:.0f} % of all points.",
                           r.alpha2_max, 100 * r.region_fraction, r.alpha1_max,
                           100 * r.region_fraction),
               "", ClaimVerdict::NotTestable};
  std::size_t n1 = 0, k1 = 0, n2 = 0, k2 = 0;
  double max1 = 0, max2 = 0;
  for (const Node& n : measured_nodes(a.grid)) {
    if (n.p->alpha1.count) {
      ++n1;
      k1 += n.p->alpha1.mean < r.alpha1_max;
      max1 = std::max(max1, n.p->alpha1.mean);
    }
    if (majority_two(*n.p) && n.p->alpha2.count) {
      ++n2;
      k2 += n.p->alpha2.mean < r.alpha2_max;
      max2 = std::max(max2, n.p->alpha2.mean);
    }
  }
  if (n1 == 0) {
    c.measured = "no overlap measured";
    return c;
  }
  c.measured = fmt::format("J1: below {} at {} points (largest {:.2e}); J2: ", r.alpha1_max,
                           fraction_text(k1, n1), max1);
  c.measured += n2 ? fmt::format("below {} at {} points (largest {:.2e})", r.alpha2_max,
                                 fraction_text(k2, n2), max2)
                   : std::string("no second transition");
  if (n2 == 0)
    return c;
  c.verdict = verdict_of(enough(k1, n1, r) && enough(k2, n2, r));
  return c;
}

bool grid_covers(const DiagramAnalysis& a, double delta, double xs) {
  return delta >= a.delta_lo - same && delta <= a.delta_hi + same && xs >= a.xs_lo - same &&
         xs <= a.xs_hi + same;
}

std::string minimum_text(const DiagramAnalysis& a, const Extremum& m) {
  const double xs = a.grid.xs(m.x, m.y);
  return fmt::format("phi_J1 {:.4f} at (delta {:.3f}, X_S {:.3f}), N_S/N_L {:.2f}, {}", m.value,
                     m.x, xs, ns_over_nl(xs, m.x), extremum_place_name(m.place));
}

std::vector<ClaimCheck> minima_claims(const DiagramAnalysis& a, const ClaimRules& r) {
  const auto near = [&](const Extremum& m, double delta, double xs) {
    return std::abs(m.x - delta) <= r.min_near + same &&
           std::abs(a.grid.xs(m.x, m.y) - xs) <= r.min_near + same;
  };
  const std::string how =
      fmt::format("Local minima of the interpolated phi_J1 outside the two-transition region (the "
                  "report's minima table); near = within {} in delta and in X_S.",
                  r.min_near);
  ClaimCheck global{
      "global-minimum", "A global minimum of phi_J near (delta, X_S) = (0.8, 0.4), at N_S/N_L ~ 1.",
      "The lowest local minimum lies near (0.8, 0.4). " + how, "", ClaimVerdict::NotTestable};
  ClaimCheck local{
      "local-minimum", "A local minimum near (delta, X_S) = (0.35, 0.05), at N_S/N_L ~ 0.5.",
      "Some other local minimum lies near (0.35, 0.05). " + how, "", ClaimVerdict::NotTestable};
  ClaimCheck similar{
      "minima-similar", "The two minima have a similar phi_J.",
      fmt::format("The two minima above differ by at most {} in phi_J1.", r.similar_phi), "",
      ClaimVerdict::NotTestable};
  const Extremum* g_min = nullptr;
  const Extremum* l_min = nullptr;
  if (!grid_covers(a, r.global_min_delta, r.global_min_xs)) {
    global.measured = "the grid does not reach (0.8, 0.4)";
  } else if (a.minima.empty()) {
    global.measured = "no local minimum";
    global.verdict = ClaimVerdict::DoesNotHold;
  } else {
    global.measured = "lowest: " + minimum_text(a, a.minima.front());
    global.verdict = verdict_of(near(a.minima.front(), r.global_min_delta, r.global_min_xs));
    if (global.verdict == ClaimVerdict::Holds)
      g_min = &a.minima.front();
  }
  if (!grid_covers(a, r.local_min_delta, r.local_min_xs)) {
    local.measured = "the grid does not reach (0.35, 0.05)";
  } else {
    for (const Extremum& m : a.minima)
      if (&m != g_min && near(m, r.local_min_delta, r.local_min_xs)) {
        l_min = &m;
        break;
      }
    local.measured =
        l_min ? minimum_text(a, *l_min) : fmt::format("none of the {} minima", a.minima.size());
    local.verdict = verdict_of(l_min != nullptr);
  }
  if (g_min && l_min) {
    similar.measured = fmt::format("{:.4f} against {:.4f}: {:+.4f}", g_min->value, l_min->value,
                                   l_min->value - g_min->value);
    similar.verdict = verdict_of(std::abs(l_min->value - g_min->value) <= r.similar_phi + same);
  } else {
    similar.measured = "needs both minima";
  }
  return {global, local, similar};
}

ClaimCheck furnas(const DiagramAnalysis& a, const ClaimRules& r, double scatter) {
  ClaimCheck c{"furnas", "The Furnas model overestimates phi_J in 2D and misses the transitions.",
               fmt::format("At the smallest size ratio (<= {}), Furnas' min(phi_mono/(1 - X_S), "
                           "phi_mono/(phi_mono + (1 - phi_mono) X_S)) lies more than 2 standard "
                           "errors above the highest measured transition (phi_J2 where most "
                           "realisations find one, else phi_J1) at >= {:.0f} % of its points.",
                           r.furnas_delta_max, 100 * r.region_fraction),
               "", ClaimVerdict::NotTestable};
  const DiagramGrid& g = a.grid;
  if (g.delta.front() > r.furnas_delta_max + same) {
    c.measured = fmt::format("the smallest size ratio is {:.3g}", g.delta.front());
    return c;
  }
  // Furnas needs phi_J of one species: from points with X_S = 0 or 1, a size ratio of at least
  // monodisperse_delta_min, or --phi-mono; a corner grid's largest size ratio is none of these.
  bool one_species = a.phi_mono_given || g.delta.back() >= r.monodisperse_delta_min - same;
  for (const Node& n : measured_nodes(g))
    one_species = one_species || n.xs <= same || n.xs >= 1.0 - same;
  if (!one_species) {
    c.measured = fmt::format("no monodisperse reference on this grid (the largest size ratio is "
                             "{:.3g}): give --phi-mono",
                             g.delta.back());
    return c;
  }
  std::size_t n = 0, k = 0;
  double gap_lo = 1, gap_hi = -1;
  for (const Node& x : row_nodes(g, 0)) {
    const double top = phi_top(x);
    if (!std::isfinite(top))
      continue;
    const double model =
        std::min(furnas_large_limit(x.xs, a.phi_mono), furnas_small_limit(x.xs, a.phi_mono));
    ++n;
    k += model - top > 2 * point_error(scatter, x.p->runs);
    gap_lo = std::min(gap_lo, model - top);
    gap_hi = std::max(gap_hi, model - top);
  }
  if (n == 0) {
    c.measured = "no phi_J at the smallest size ratio";
    return c;
  }
  c.measured = fmt::format("delta = {:.3g}, phi_mono = {:.4f}: above at {} points (Furnas - phi_J "
                           "{:+.4f} to {:+.4f}; {})",
                           g.delta.front(), a.phi_mono, fraction_text(k, n), gap_lo, gap_hi,
                           scatter_note(scatter));
  c.verdict = verdict_of(enough(k, n, r));
  return c;
}

ClaimCheck fifty_fifty(const DiagramAnalysis& a, const ClaimRules& r) {
  ClaimCheck c{"fifty-fifty-onset",
               "For the 50:50 number ratio (N_S/N_L = 1) the second transition sets in at X_S "
               "<= 0.05.",
               fmt::format("Along N_S/N_L = 1, X_S = delta^2 / (1 + delta^2), each grid point of "
                           "the line's nearest node: the largest X_S at which that node is in the "
                           "two-transition region is at most {} plus half the grid's X_S "
                           "spacing, and the line meets the region.",
                           r.fifty_fifty_onset),
               "", ClaimVerdict::NotTestable};
  const DiagramGrid& g = a.grid;
  const EmergingPoint& e = a.emerging;
  std::vector<char> in(g.size(), 0);
  for (std::size_t node : e.region)
    in[node] = 1;
  const auto nearest = [](const std::vector<double>& axis, double v) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < axis.size(); ++k)
      if (std::abs(axis[k] - v) < std::abs(axis[best] - v))
        best = k;
    return best;
  };
  double onset = nan, spacing = nan;
  bool on_grid = false;
  for (int s = 0; s <= 400; ++s) {
    const double delta = a.delta_lo + (a.delta_hi - a.delta_lo) * s / 400.0;
    const double xs = delta * delta / (1 + delta * delta);
    if (xs < a.xs_lo - same || xs > a.xs_hi + same)
      continue;
    on_grid = true;
    const double c_value = g.axis == CompositionAxis::Xs ? xs : 0.5;
    const std::size_t i = nearest(g.delta, delta), j = nearest(g.composition, c_value);
    if (in[i * g.composition.size() + j] && !(xs <= onset)) {
      onset = xs;
      spacing = j + 1 < g.composition.size()
                    ? g.xs(g.delta[i], g.composition[j + 1]) - g.xs(g.delta[i], g.composition[j])
                    : g.xs(g.delta[i], g.composition[j]) - g.xs(g.delta[i], g.composition[j - 1]);
    }
  }
  if (!on_grid) {
    c.measured = "the line N_S/N_L = 1 does not cross the grid";
    return c;
  }
  if (!std::isfinite(onset)) {
    c.measured = "the line does not meet the two-transition region on this grid";
    c.verdict = ClaimVerdict::DoesNotHold;
    return c;
  }
  c.measured = fmt::format("in the region up to X_S = {:.3f} (± {:.3f})", onset, spacing / 2);
  c.verdict = verdict_of(onset <= r.fifty_fifty_onset + spacing / 2 + same);
  return c;
}

std::string escape_cell(std::string s) {
  for (std::size_t k = 0; (k = s.find('|', k)) != std::string::npos; k += 2)
    s.replace(k, 1, "\\|");
  return s;
}

} // namespace

const char* claim_verdict_name(ClaimVerdict v) {
  switch (v) {
  case ClaimVerdict::Holds:
    return "holds";
  case ClaimVerdict::DoesNotHold:
    return "does not hold";
  case ClaimVerdict::NotTestable:
    break;
  }
  return "not testable";
}

double pooled_seed_scatter(const DiagramGrid& g, bool second) {
  double ss = 0.0, dof = 0.0;
  for (const PointAverage& p : g.points) {
    const PointAverage::Stat& s = second ? p.phi_j2 : p.phi_j1;
    if (s.count >= 2) {
      ss += static_cast<double>(s.count - 1) * s.std * s.std;
      dof += static_cast<double>(s.count - 1);
    }
  }
  return dof > 0 ? std::sqrt(ss / dof) : nan;
}

std::vector<ClaimCheck> check_paper_claims(const DiagramAnalysis& a, const ClaimRules& rules) {
  const double s1 = pooled_seed_scatter(a.grid);
  double s2 = pooled_seed_scatter(a.grid, true);
  if (!std::isfinite(s2))
    s2 = s1;
  std::vector<ClaimCheck> out;
  out.push_back(two_transition_region(a, rules));
  out.push_back(emerging_point(a, rules));
  out.push_back(flat_at_large_delta(a, rules, s1));
  out.push_back(maximum_at_small_delta(a, rules, s1));
  out.push_back(plateau_of_j2(a, rules));
  out.push_back(enhanced_j2(a, rules, s2));
  for (ClaimCheck& c : fraction_claims(a, rules))
    out.push_back(std::move(c));
  out.push_back(residual_in_region(a, rules));
  out.push_back(overlaps(a, rules));
  for (ClaimCheck& c : minima_claims(a, rules))
    out.push_back(std::move(c));
  out.push_back(furnas(a, rules, s1));
  out.push_back(fifty_fifty(a, rules));
  return out;
}

std::string paper_claims_markdown(const std::vector<ClaimCheck>& claims) {
  std::size_t counts[3] = {0, 0, 0};
  for (const ClaimCheck& c : claims)
    ++counts[static_cast<int>(c.verdict)];
  std::string s = "### The paper's claims\n\n";
  s += fmt::format("Each quantitative statement of Petit & Sperl, the test it is held to (the "
                   "thresholds are choices, fixed in `diagram/paper_claims.hpp` and "
                   "docs/paper-comparison.md, not fitted to a verdict), what this diagram "
                   "measured and the verdict: {} hold, {} do not, {} not testable on this "
                   "grid.\n\n",
                   counts[0], counts[1], counts[2]);
  s += "| claim | the paper | test | measured | verdict |\n| --- | --- | --- | --- | --- |\n";
  for (const ClaimCheck& c : claims)
    s += fmt::format("| `{}` | {} | {} | {} | **{}** |\n", c.id, escape_cell(c.statement),
                     escape_cell(c.test), escape_cell(c.measured), claim_verdict_name(c.verdict));
  return s + "\n";
}

std::string claim_changes_markdown(const std::vector<ClaimChange>& changes,
                                   const std::vector<std::string>& definitions) {
  std::string s = "### The claims under the other definitions\n\n";
  s += "The same stored runs re-analysed under each definition of the sensitivity table (";
  for (std::size_t k = 0; k < definitions.size(); ++k)
    s += (k ? "; " : "") + definitions[k];
  s += "); the verdicts that differ from the runs' own definition:\n\n";
  if (changes.empty())
    return s + "None: every verdict is the same under every definition.\n\n";
  s += "| claim | definition | verdict there | measured there | the runs' verdict |\n"
       "| --- | --- | --- | --- | --- |\n";
  for (const ClaimChange& c : changes)
    s += fmt::format("| `{}` | {} | **{}** | {} | {} |\n", c.check.id, c.definition,
                     claim_verdict_name(c.check.verdict), escape_cell(c.check.measured),
                     claim_verdict_name(c.default_verdict));
  return s + "\n";
}

} // namespace bijam
