#include "compare/crosscheck.hpp"

#include "packing/dimension.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Grid values come from the same grid text (or from a composition rounded the same way),
// so they agree to round-off when they mean the same point.
bool same(double x, double y) {
  return std::fabs(x - y) <= 1e-9 * std::max({1.0, std::fabs(x), std::fabs(y)});
}

struct Group {
  double delta, xs_requested, xs = nan, fn = nan;
  std::size_t n;
  std::vector<const CrosscheckRun*> runs;
};

std::vector<Group> points_of(const CrosscheckSide& side) {
  std::vector<Group> groups;
  for (const CrosscheckRun& r : side.runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.n == r.n && same(g.delta, r.delta) && same(g.xs_requested, r.xs_requested);
    });
    if (it == groups.end()) {
      groups.push_back({r.delta, r.xs_requested, nan, nan, r.n, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
    if (r.finished) {
      it->xs = r.xs;
      it->fn = r.fn;
    }
  }
  return groups;
}

CrosscheckCell cell_of(const Group& g) {
  CrosscheckCell c;
  for (const CrosscheckRun* r : g.runs) {
    if (!r->finished) {
      ++c.failed;
      continue;
    }
    ++c.runs;
    c.two += r->transitions == 2;
    c.transitions.emplace_back(r->seed, static_cast<double>(r->transitions));
    if (r->transitions >= 1 && std::isfinite(r->phi_j1))
      c.phi_j1.emplace_back(r->seed, r->phi_j1);
    if (r->transitions == 2 && std::isfinite(r->phi_j2))
      c.phi_j2.emplace_back(r->seed, r->phi_j2);
    if (r->transitions >= 1 && std::isfinite(r->n_s1))
      c.n_s1.emplace_back(r->seed, r->n_s1);
  }
  c.j1 = stat_of(c.phi_j1);
  c.j2 = stat_of(c.phi_j2);
  c.ns1 = stat_of(c.n_s1);
  return c;
}

// Both sides hold exactly the same seeds, each once.
bool same_seeds(const SeedValues& a, const SeedValues& b) {
  if (a.size() != b.size())
    return false;
  std::map<std::uint64_t, int> seen;
  for (const auto& [s, x] : a)
    ++seen[s];
  for (const auto& [s, x] : b)
    if (--seen[s] != 0)
      return false;
  return seen.size() == a.size();
}

Difference difference_of(const SeedValues& a, const SeedValues& b) {
  Difference d;
  if (a.empty() || b.empty())
    return d;
  d.present = true;
  if (same_seeds(a, b)) {
    // The same seeds are the same initial disks: the per-seed differences carry no
    // seed-to-seed spread.
    const std::map<std::uint64_t, double> other(b.begin(), b.end());
    SeedValues diff;
    for (const auto& [s, x] : a)
      diff.emplace_back(s, x - other.at(s));
    const SeedStat st = stat_of(diff);
    d.value = st.mean;
    d.error = st.count >= 2 ? st.sem : nan;
    d.pairs = st.count;
    return d;
  }
  const SeedStat sa = stat_of(a), sb = stat_of(b);
  // A side with one run lends its spread from the other side.
  const double spread_a = sa.count > 1 ? sa.std : sb.count > 1 ? sb.std : nan;
  const double spread_b = sb.count > 1 ? sb.std : spread_a;
  d.value = sa.mean - sb.mean;
  d.error = std::sqrt(spread_a * spread_a / static_cast<double>(sa.count) +
                      spread_b * spread_b / static_cast<double>(sb.count));
  return d;
}

// Same seeds are the same disks, so a pairwise difference is far more precise than
// one of means: sides that share at least two seeds are compared on those alone.
// Returns the runs left out.
std::size_t keep_shared_seeds(Group& a, Group& b) {
  auto seeds = [](const Group& g) {
    std::set<std::uint64_t> out;
    for (const CrosscheckRun* r : g.runs)
      out.insert(r->seed);
    return out;
  };
  const std::set<std::uint64_t> sa = seeds(a), sb = seeds(b);
  std::vector<std::uint64_t> shared;
  std::set_intersection(sa.begin(), sa.end(), sb.begin(), sb.end(), std::back_inserter(shared));
  if (shared.size() < 2 || (shared.size() == sa.size() && shared.size() == sb.size()))
    return 0;
  std::size_t dropped = 0;
  for (Group* g : {&a, &b})
    dropped += std::erase_if(g->runs, [&](const CrosscheckRun* r) {
      return !std::binary_search(shared.begin(), shared.end(), r->seed);
    });
  return dropped;
}

double magnitude(const Difference& d) {
  return d.present ? std::fabs(d.value) : -1.0;
}

} // namespace

void check_same_dimension(const CrosscheckSide& a, const CrosscheckSide& b) {
  if (a.dimension == b.dimension)
    return;
  auto what = [](const CrosscheckSide& s) {
    return fmt::format("{}D runs ({})", s.dimension, particle_noun(s.dimension));
  };
  throw InputError(fmt::format("{} holds {} but {} holds {}: only files of one dimension can be "
                               "compared",
                               a.source, what(a), b.source, what(b)));
}

CrosscheckSide pooled_side(const std::vector<CrosscheckSide>& parts) {
  if (parts.empty())
    throw InputError("no result file given");
  CrosscheckSide out = parts.front();
  std::map<std::tuple<double, double, std::size_t, std::uint64_t>, std::string> seen;
  for (const CrosscheckSide& part : parts) {
    check_same_dimension(parts.front(), part);
    if (&part != &parts.front()) {
      out.source += " + " + part.source;
      out.runs.insert(out.runs.end(), part.runs.begin(), part.runs.end());
      if (part.kind != out.kind)
        out.kind = "sweep";
    }
    for (const CrosscheckRun& r : part.runs) {
      const auto [it, fresh] =
          seen.emplace(std::make_tuple(r.delta, r.xs_requested, r.n, r.seed), part.source);
      if (!fresh)
        throw InputError(fmt::format("'{}' and '{}' both hold delta = {:g}, X_S = {:g}, N = {}, "
                                     "seed {}: files pooled into one side must hold different "
                                     "seeds",
                                     it->second, part.source, r.delta, r.xs_requested, r.n,
                                     r.seed));
    }
  }
  return out;
}

Crosscheck crosscheck(const CrosscheckSide& a, const CrosscheckSide& b) {
  check_same_dimension(a, b);
  const std::vector<Group> ga = points_of(a), gb = points_of(b);
  Crosscheck c;
  std::vector<char> matched_b(gb.size(), 0);
  for (const Group& p : ga) {
    std::size_t k = 0;
    while (k < gb.size() && !(gb[k].n == p.n && same(gb[k].delta, p.delta) &&
                              same(gb[k].xs_requested, p.xs_requested)))
      ++k;
    if (k == gb.size()) {
      ++c.only_a;
      continue;
    }
    matched_b[k] = 1;
    Group pa = p, pb = gb[k];
    CrosscheckPoint pt;
    pt.unshared = keep_shared_seeds(pa, pb);
    pt.delta = p.delta;
    pt.xs_requested = p.xs_requested;
    pt.xs = std::isfinite(p.xs) ? p.xs : gb[k].xs;
    pt.fn = std::isfinite(p.fn) ? p.fn : gb[k].fn;
    pt.n = p.n;
    pt.a = cell_of(pa);
    pt.b = cell_of(pb);
    pt.j1 = difference_of(pt.a.phi_j1, pt.b.phi_j1);
    pt.j2 = difference_of(pt.a.phi_j2, pt.b.phi_j2);
    pt.paired = same_seeds(pt.a.transitions, pt.b.transitions);
    if (pt.paired) {
      const std::map<std::uint64_t, double> other(pt.b.transitions.begin(), pt.b.transitions.end());
      for (const auto& [s, x] : pt.a.transitions) {
        pt.a_more += x > other.at(s);
        pt.b_more += x < other.at(s);
      }
      pt.count_mismatch = pt.a_more + pt.b_more;
    } else if (pt.a.runs > 0 && pt.b.runs > 0) {
      pt.count_mismatch = (2 * pt.a.two > pt.a.runs) != (2 * pt.b.two > pt.b.runs);
    }
    c.points.push_back(std::move(pt));
  }
  for (char m : matched_b)
    c.only_b += !m;
  if (c.points.empty()) {
    auto range = [](const std::vector<Group>& g) {
      if (g.empty())
        return std::string("no runs");
      double dlo = g[0].delta, dhi = dlo, xlo = g[0].xs_requested, xhi = xlo;
      for (const Group& p : g) {
        dlo = std::min(dlo, p.delta);
        dhi = std::max(dhi, p.delta);
        xlo = std::min(xlo, p.xs_requested);
        xhi = std::max(xhi, p.xs_requested);
      }
      return fmt::format("{} point(s), N = {}, delta {:g}-{:g}, X_S {:g}-{:g}", g.size(), g[0].n,
                         dlo, dhi, xlo, xhi);
    };
    throw InputError(fmt::format("{} and {} have no grid point (delta, X_S, N) in common ({}: {}; "
                                 "{}: {})",
                                 a.source, b.source, a.source, range(ga), b.source, range(gb)));
  }

  std::stable_sort(c.points.begin(), c.points.end(),
                   [](const CrosscheckPoint& x, const CrosscheckPoint& y) {
                     if (x.count_mismatch != y.count_mismatch)
                       return x.count_mismatch > y.count_mismatch;
                     if (magnitude(x.j1) != magnitude(y.j1))
                       return magnitude(x.j1) > magnitude(y.j1);
                     return magnitude(x.j2) > magnitude(y.j2);
                   });
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    const CrosscheckPoint& p = c.points[k];
    c.mismatches += p.count_mismatch > 0;
    c.unshared += p.unshared;
    if (p.j1.present) {
      ++c.compared_j1;
      c.mean_j1 += p.j1.value;
      c.mean_abs_j1 += std::fabs(p.j1.value);
      c.significant_j1 += std::fabs(p.j1.value) > 2.0 * p.j1.error; // false for a NaN error
      if (std::fabs(p.j1.value) > c.max_abs_j1 || c.worst_j1 < 0) {
        c.max_abs_j1 = std::fabs(p.j1.value);
        c.worst_j1 = static_cast<long>(k);
      }
    }
    if (p.j2.present) {
      ++c.compared_j2;
      c.mean_j2 += p.j2.value;
      c.significant_j2 += std::fabs(p.j2.value) > 2.0 * p.j2.error;
      c.max_abs_j2 = std::max(c.max_abs_j2, std::fabs(p.j2.value));
    }
  }
  if (c.compared_j1) {
    c.mean_j1 /= static_cast<double>(c.compared_j1);
    c.mean_abs_j1 /= static_cast<double>(c.compared_j1);
  }
  if (c.compared_j2)
    c.mean_j2 /= static_cast<double>(c.compared_j2);
  return c;
}

} // namespace bijam
