#include "diagram/diagram_analysis.hpp"

#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>

namespace bijam::diagram {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Surface surface_of(const DiagramGrid& g, const std::function<double(const PointAverage&)>& f,
                   std::vector<std::size_t>* filled) {
  FilledGrid fg = fill_missing(node_values(g, f));
  if (filled)
    *filled = fg.filled;
  return Surface(fg.grid, Interpolation::Bicubic);
}

GridValues clamped(GridValues v, double lo, double hi) {
  for (double& z : v.z)
    z = std::clamp(z, lo, hi);
  return v;
}

} // namespace

double mean_or_nan(const PointAverage::Stat& s) {
  return s.count ? s.mean : nan;
}

double residual_dn_s(const PointAverage& p) {
  if (p.runs == 0)
    return nan;
  return p.dn_s.count
             ? p.dn_s.mean * static_cast<double>(p.dn_s.count) / static_cast<double>(p.runs)
             : 0.0;
}

double std_or_nan(const PointAverage::Stat& s) {
  return s.count ? s.std : nan;
}

double ns_over_nl(double xs, double delta, int dimension) {
  // delta^d multiplied in one factor at a time, so that a 2D value has its old last bits.
  const double share =
      dimension == 3 ? (1.0 - xs) * delta * delta * delta : (1.0 - xs) * delta * delta;
  return xs < 1.0 ? xs / share : nan;
}

DiagramAnalysis analyse(const DiagramInput& in, const DiagramOptions& opt) {
  DiagramAnalysis a;
  a.grid = arrange_grid(in.points, in.axis, in.dimension);
  const DiagramGrid& g = a.grid;
  const std::size_t res = std::max<std::size_t>(opt.resolution, 21);

  bool any_phi = false;
  for (const PointAverage& p : g.points)
    any_phi = any_phi || p.phi_j1.count > 0;
  if (!any_phi)
    throw InputError(
        fmt::format("{} has no finished run with a phi_J: nothing to draw", in.source));

  const Surface phi = surface_of(
      g, [](const PointAverage& p) { return mean_or_nan(p.phi_j1); }, &a.filled_phi);
  a.interpolation = phi.interpolation();
  a.fallback = phi.fallback_reason();
  a.phi = sample(phi, res, res);

  // The fractions are defined wherever a run finished; a run with one transition has no
  // residual n_S2 - n_S1, which is zero rather than missing.
  const Surface nl1 = surface_of(
      g, [](const PointAverage& p) { return mean_or_nan(p.n_l1); }, &a.filled_fractions);
  const Surface ns1 = surface_of(
      g, [](const PointAverage& p) { return mean_or_nan(p.n_s1); }, nullptr);
  const Surface dns = surface_of(g, residual_dn_s, nullptr);
  // A cubic overshoots near steep steps; fractions outside [0, 1] are that, not physics.
  a.n_l1 = clamped(sample(nl1, res, res), 0.0, 1.0);
  a.n_s1 = clamped(sample(ns1, res, res), 0.0, 1.0);
  a.dn_s = clamped(sample(dns, res, res), 0.0, 1.0);

  for (std::size_t j = 0; j < res; ++j)
    a.slice_c.push_back(phi.y_min() + (phi.y_max() - phi.y_min()) * static_cast<double>(j) /
                                          static_cast<double>(res - 1));
  for (double d : g.delta) {
    std::vector<double> s;
    for (double c : a.slice_c)
      s.push_back(phi(d, c));
    a.slices.push_back(std::move(s));
    a.minima_per_delta.push_back(minima_along_y(phi, d, 401));
  }

  a.emerging = find_emerging_point(g);
  a.in_region = region_mask(g, a.emerging.region, a.phi);
  a.minima = local_minima(a.phi, a.in_region);
  a.maximum = global_maximum(a.phi);

  a.mono = monodisperse_phi(g);
  if (opt.phi_mono) {
    if (!(*opt.phi_mono > 0.0 && *opt.phi_mono < 1.0))
      throw InputError(fmt::format("--phi-mono {} is outside (0, 1)", *opt.phi_mono));
    a.phi_mono = *opt.phi_mono;
    a.phi_mono_given = true;
  } else {
    a.phi_mono = a.mono.phi;
  }
  a.furnas_xs = furnas_crossing(a.phi_mono);

  a.delta_lo = g.delta.front();
  a.delta_hi = g.delta.back();
  a.xs_lo = std::numeric_limits<double>::infinity();
  a.xs_hi = -a.xs_lo;
  for (double d : g.delta)
    for (double c : {g.composition.front(), g.composition.back()}) {
      a.xs_lo = std::min(a.xs_lo, g.xs(d, c));
      a.xs_hi = std::max(a.xs_hi, g.xs(d, c));
    }
  a.phi_lo = std::numeric_limits<double>::infinity();
  a.phi_hi = -a.phi_lo;
  for (double z : a.phi.z) {
    a.phi_lo = std::min(a.phi_lo, z);
    a.phi_hi = std::max(a.phi_hi, z);
  }
  a.surf_lo = a.phi_lo;
  a.surf_hi = a.phi_hi > a.phi_lo ? a.phi_hi : a.phi_lo + 1e-3;
  for (const PointAverage& p : g.points)
    for (const auto* s : {&p.phi_j1, &p.phi_j2})
      if (s->count) {
        a.phi_lo = std::min(a.phi_lo, s->mean - s->std);
        a.phi_hi = std::max(a.phi_hi, s->mean + s->std);
      }
  if (!(a.phi_hi > a.phi_lo))
    a.phi_hi = a.phi_lo + 1e-3;
  return a;
}

} // namespace bijam::diagram
