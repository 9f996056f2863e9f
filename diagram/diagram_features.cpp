#include "diagram/diagram_features.hpp"

#include "packing/composition.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Grid values come from TOML ranges (from/to/step), so equal values can differ in
// the last bits.
constexpr double same_value = 1e-9;

std::vector<double> distinct_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > same_value)
      out.push_back(x);
  return out;
}

std::size_t index_of(const std::vector<double>& axis, double x) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), x - same_value);
  return static_cast<std::size_t>(it - axis.begin());
}

std::size_t nearest(const std::vector<double>& axis, double x) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), x);
  if (it == axis.begin())
    return 0;
  if (it == axis.end())
    return axis.size() - 1;
  const std::size_t k = static_cast<std::size_t>(it - axis.begin());
  return x - axis[k - 1] <= axis[k] - x ? k - 1 : k;
}

} // namespace

const PointAverage* DiagramGrid::at(std::size_t i, std::size_t j) const {
  const long k = node[i * composition.size() + j];
  return k < 0 ? nullptr : &points[static_cast<std::size_t>(k)];
}

double DiagramGrid::xs(double delta_value, double c) const {
  return axis == CompositionAxis::Xs ? c : xs_from_fn(c, delta_value, dimension);
}

double DiagramGrid::fn(double delta_value, double c) const {
  return axis == CompositionAxis::Fn ? c : fn_from_xs(c, delta_value, dimension);
}

DiagramGrid arrange_grid(std::vector<PointAverage> points, CompositionAxis axis, int dimension) {
  if (points.empty())
    throw InputError("the sweep has no grid points");
  DiagramGrid g;
  g.axis = axis;
  g.dimension = dimension;
  const PointAverage* ref = nullptr;
  std::vector<double> deltas, compositions;
  for (const PointAverage& p : points) {
    if (!std::isfinite(p.delta) || !std::isfinite(p.xs_requested))
      throw InputError("a grid point has no size ratio or composition");
    deltas.push_back(p.delta);
    compositions.push_back(p.xs_requested);
    // A point whose runs all failed carries no contact law.
    if (p.runs == 0)
      continue;
    if (!ref) {
      ref = &p;
    } else if (p.backend != ref->backend || p.contact != ref->contact || p.n != ref->n) {
      throw InputError(
          fmt::format("the sweep mixes {} {} N = {} with {} {} N = {}; a diagram is drawn for one "
                      "backend, contact law and N",
                      ref->backend, ref->contact, ref->n, p.backend, p.contact, p.n));
    }
  }
  g.delta = distinct_sorted(deltas);
  g.composition = distinct_sorted(compositions);
  if (g.delta.size() < 2 || g.composition.size() < 2)
    throw InputError(fmt::format("a diagram needs at least 2 size ratios and 2 compositions; "
                                 "the sweep has {} and {}",
                                 g.delta.size(), g.composition.size()));
  g.node.assign(g.size(), -1);
  g.points = std::move(points);
  for (std::size_t k = 0; k < g.points.size(); ++k) {
    const std::size_t i = index_of(g.delta, g.points[k].delta);
    const std::size_t j = index_of(g.composition, g.points[k].xs_requested);
    long& slot = g.node[i * g.composition.size() + j];
    if (slot < 0) {
      slot = static_cast<long>(k);
      continue;
    }
    // A failed run carries no contact law, so its realisations average into a group of
    // their own beside the finished ones of the same grid point: one point, merged.
    PointAverage& held = g.points[static_cast<std::size_t>(slot)];
    PointAverage& next = g.points[k];
    if (held.runs > 0 && next.runs > 0)
      throw InputError(fmt::format("the sweep holds the grid point delta = {}, composition = "
                                   "{} twice",
                                   next.delta, next.xs_requested));
    if (held.runs == 0) {
      next.failed += held.failed;
      slot = static_cast<long>(k);
    } else {
      held.failed += next.failed;
    }
  }
  // Keep only the points a node refers to, so that every point is counted once.
  std::vector<PointAverage> kept;
  for (long& slot : g.node)
    if (slot >= 0) {
      kept.push_back(std::move(g.points[static_cast<std::size_t>(slot)]));
      slot = static_cast<long>(kept.size() - 1);
    }
  g.points = std::move(kept);
  return g;
}

CompositionAxis infer_axis(const std::vector<PointAverage>& points) {
  double off_xs = 0.0, off_fn = 0.0;
  for (const PointAverage& p : points)
    if (p.runs > 0 && std::isfinite(p.xs) && std::isfinite(p.fn)) {
      off_xs += std::abs(p.xs_requested - p.xs);
      off_fn += std::abs(p.xs_requested - p.fn);
    }
  return off_fn < off_xs ? CompositionAxis::Fn : CompositionAxis::Xs;
}

GridValues node_values(const DiagramGrid& g, const std::function<double(const PointAverage&)>& f) {
  GridValues v;
  v.x = g.delta;
  v.y = g.composition;
  v.z.assign(g.size(), nan);
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (std::size_t j = 0; j < g.composition.size(); ++j)
      if (const PointAverage* p = g.at(i, j))
        v.at(i, j) = f(*p);
  return v;
}

bool majority_two(const PointAverage& p) {
  return p.runs > 0 && 2 * p.two > p.runs;
}

EmergingPoint find_emerging_point(const DiagramGrid& g) {
  const std::size_t nd = g.delta.size(), nc = g.composition.size();
  std::vector<char> two(g.size(), 0);
  for (std::size_t i = 0; i < nd; ++i)
    for (std::size_t j = 0; j < nc; ++j)
      if (const PointAverage* p = g.at(i, j))
        two[i * nc + j] = majority_two(*p);

  // Connected components by flood fill; keep the largest, ties to the one reaching
  // closest to the small-delta, small-composition corner where the paper finds it.
  std::vector<int> label(g.size(), -1);
  std::vector<std::vector<std::size_t>> components;
  for (std::size_t start = 0; start < g.size(); ++start) {
    if (!two[start] || label[start] >= 0)
      continue;
    const int id = static_cast<int>(components.size());
    components.emplace_back();
    std::vector<std::size_t> stack{start};
    label[start] = id;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      components.back().push_back(k);
      const std::size_t i = k / nc, j = k % nc;
      auto visit = [&](std::size_t n) {
        if (two[n] && label[n] < 0) {
          label[n] = id;
          stack.push_back(n);
        }
      };
      if (i > 0)
        visit(k - nc);
      if (i + 1 < nd)
        visit(k + nc);
      if (j > 0)
        visit(k - 1);
      if (j + 1 < nc)
        visit(k + 1);
    }
  }
  EmergingPoint e;
  e.boundary_xs.assign(nd, nan);
  if (components.empty())
    return e;
  auto corner = [&](const std::vector<std::size_t>& c) {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (std::size_t k : c)
      best = std::min(best, k / nc + k % nc);
    return best;
  };
  std::size_t chosen = 0;
  for (std::size_t c = 1; c < components.size(); ++c) {
    const auto& a = components[c];
    const auto& b = components[chosen];
    if (a.size() > b.size() || (a.size() == b.size() && corner(a) < corner(b)))
      chosen = c;
  }
  e.found = true;
  e.region = components[chosen];
  std::sort(e.region.begin(), e.region.end());
  for (std::size_t k = 0; k < g.size(); ++k)
    if (two[k] && label[k] != static_cast<int>(chosen))
      e.outliers.push_back(k);

  std::size_t top_i = 0;
  for (std::size_t k : e.region)
    top_i = std::max(top_i, k / nc);
  e.delta = g.delta[top_i];
  e.delta_at_edge = top_i + 1 == nd;
  e.delta_error = 0.5 * (e.delta_at_edge ? g.delta[top_i] - g.delta[top_i - 1]
                                         : g.delta[top_i + 1] - g.delta[top_i]);

  // In X_S and f_n separately: on an f_n grid the largest X_S of the region need not sit
  // at its largest f_n, and the spacing differs from row to row.
  auto edge_in = [&](auto convert, double& value, double& error, bool* at_edge) {
    value = -1.0;
    for (std::size_t k : e.region) {
      const std::size_t i = k / nc, j = k % nc;
      const double v = convert(g.delta[i], g.composition[j]);
      if (v <= value)
        continue;
      value = v;
      const bool edge = j + 1 == nc;
      const double other = convert(g.delta[i], g.composition[edge ? j - 1 : j + 1]);
      error = 0.5 * std::abs(other - v);
      if (at_edge)
        *at_edge = edge;
    }
  };
  edge_in([&](double d, double c) { return g.xs(d, c); }, e.xs, e.xs_error, &e.xs_at_edge);
  edge_in([&](double d, double c) { return g.fn(d, c); }, e.fn, e.fn_error, nullptr);
  for (std::size_t k : e.region) {
    const std::size_t i = k / nc, j = k % nc;
    const double v = g.xs(g.delta[i], g.composition[j]);
    if (!(e.boundary_xs[i] >= v))
      e.boundary_xs[i] = v;
  }
  return e;
}

std::vector<char> region_mask(const DiagramGrid& g, const std::vector<std::size_t>& region,
                              const GridValues& lattice) {
  const std::size_t nc = g.composition.size();
  std::vector<char> in_region(g.size(), 0);
  for (std::size_t k : region)
    in_region[k] = 1;
  std::vector<char> mask(lattice.x.size() * lattice.y.size(), 0);
  for (std::size_t a = 0; a < lattice.x.size(); ++a) {
    const std::size_t i = nearest(g.delta, lattice.x[a]);
    for (std::size_t b = 0; b < lattice.y.size(); ++b)
      mask[a * lattice.y.size() + b] = in_region[i * nc + nearest(g.composition, lattice.y[b])];
  }
  return mask;
}

const char* extremum_place_name(ExtremumPlace p) {
  switch (p) {
  case ExtremumPlace::Interior:
    return "interior";
  case ExtremumPlace::GridEdge:
    return "grid edge";
  case ExtremumPlace::RegionEdge:
    return "edge of the two-transition region";
  }
  return "";
}

std::vector<Extremum> local_minima(const GridValues& lattice, const std::vector<char>& excluded,
                                   std::size_t merge) {
  const std::size_t nx = lattice.x.size(), ny = lattice.y.size();
  auto out_of_play = [&](std::size_t k) { return !excluded.empty() && excluded[k]; };
  std::vector<Extremum> found;
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < ny; ++j) {
      const std::size_t k = i * ny + j;
      const double z = lattice.z[k];
      if (out_of_play(k) || !std::isfinite(z))
        continue;
      bool minimum = true, grid_edge = false, region_edge = false;
      for (int di = -1; di <= 1 && minimum; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          if (di == 0 && dj == 0)
            continue;
          const long a = static_cast<long>(i) + di, b = static_cast<long>(j) + dj;
          if (a < 0 || b < 0 || a >= static_cast<long>(nx) || b >= static_cast<long>(ny)) {
            grid_edge = true;
            continue;
          }
          const std::size_t n = static_cast<std::size_t>(a) * ny + static_cast<std::size_t>(b);
          if (out_of_play(n)) {
            region_edge = true;
            continue;
          }
          if (lattice.z[n] < z) {
            minimum = false;
            break;
          }
        }
      }
      if (!minimum)
        continue;
      Extremum m;
      m.i = i;
      m.j = j;
      m.x = lattice.x[i];
      m.y = lattice.y[j];
      m.value = z;
      m.place = grid_edge     ? ExtremumPlace::GridEdge
                : region_edge ? ExtremumPlace::RegionEdge
                              : ExtremumPlace::Interior;
      found.push_back(m);
    }
  }
  std::sort(found.begin(), found.end(),
            [](const Extremum& a, const Extremum& b) { return a.value < b.value; });
  std::vector<Extremum> kept;
  for (const Extremum& m : found) {
    const bool near_kept = std::any_of(kept.begin(), kept.end(), [&](const Extremum& o) {
      const auto d = [](std::size_t u, std::size_t v) { return u > v ? u - v : v - u; };
      return d(m.i, o.i) <= merge && d(m.j, o.j) <= merge;
    });
    if (!near_kept)
      kept.push_back(m);
  }
  return kept;
}

Extremum global_maximum(const GridValues& lattice, const std::vector<char>& excluded) {
  const std::size_t ny = lattice.y.size();
  Extremum best;
  bool any = false;
  for (std::size_t k = 0; k < lattice.z.size(); ++k) {
    if ((!excluded.empty() && excluded[k]) || !std::isfinite(lattice.z[k]))
      continue;
    if (!any || lattice.z[k] > best.value) {
      any = true;
      best.i = k / ny;
      best.j = k % ny;
      best.value = lattice.z[k];
    }
  }
  if (!any)
    throw InputError("a surface without finite values has no maximum");
  best.x = lattice.x[best.i];
  best.y = lattice.y[best.j];
  const bool edge = best.i == 0 || best.j == 0 || best.i + 1 == lattice.x.size() ||
                    best.j + 1 == lattice.y.size();
  best.place = edge ? ExtremumPlace::GridEdge : ExtremumPlace::Interior;
  return best;
}

std::vector<Extremum> minima_along_y(const Surface& s, double x, std::size_t samples) {
  samples = std::max<std::size_t>(samples, 3);
  std::vector<double> y(samples), z(samples);
  for (std::size_t j = 0; j < samples; ++j) {
    y[j] = s.y_min() +
           (s.y_max() - s.y_min()) * static_cast<double>(j) / static_cast<double>(samples - 1);
    z[j] = s(x, y[j]);
  }
  std::vector<Extremum> out;
  for (std::size_t j = 0; j < samples; ++j) {
    const bool left = j == 0 || z[j - 1] >= z[j];
    const bool right = j + 1 == samples || z[j + 1] > z[j];
    if (!(left && right))
      continue;
    Extremum m;
    m.j = j;
    m.x = x;
    m.y = y[j];
    m.value = z[j];
    m.place = j == 0 || j + 1 == samples ? ExtremumPlace::GridEdge : ExtremumPlace::Interior;
    out.push_back(m);
  }
  return out;
}

double furnas_large_limit(double xs, double phi_mono) {
  return phi_mono / (1.0 - xs);
}

double furnas_small_limit(double xs, double phi_mono) {
  return phi_mono / (phi_mono + (1.0 - phi_mono) * xs);
}

double furnas_crossing(double phi_mono) {
  return (1.0 - phi_mono) / (2.0 - phi_mono);
}

MonodisperseReference monodisperse_phi(const DiagramGrid& g) {
  auto collect = [&](const std::function<bool(std::size_t, std::size_t)>& pick) {
    std::vector<double> v;
    for (std::size_t i = 0; i < g.delta.size(); ++i)
      for (std::size_t j = 0; j < g.composition.size(); ++j)
        if (const PointAverage* p = g.at(i, j))
          if (pick(i, j) && p->phi_j1.count > 0)
            v.push_back(p->phi_j1.mean);
    return v;
  };
  MonodisperseReference r;
  // X_S and f_n agree at 0 and 1, whatever the axis.
  std::vector<double> v = collect([&](std::size_t, std::size_t j) {
    const double c = g.composition[j];
    return std::abs(c) < same_value || std::abs(c - 1.0) < same_value;
  });
  if (!v.empty()) {
    r.source = "the points with one species only (X_S = 0 or 1)";
  } else {
    const std::size_t i = nearest(g.delta, 1.0);
    v = collect([&](std::size_t a, std::size_t) { return a == i; });
    r.source =
        fmt::format("every point at the size ratio closest to 1 (delta = {:.4g})", g.delta[i]);
  }
  if (v.empty())
    throw InputError("no grid point has a phi_J to take the monodisperse phi_J from; give "
                     "--phi-mono");
  r.points = v.size();
  for (double x : v)
    r.phi += x;
  r.phi /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v)
      ss += (x - r.phi) * (x - r.phi);
    r.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return r;
}

} // namespace bijam
