// The diagram's numerics on surfaces and diagrams whose answers are known: the order of
// the interpolation, the filling of missing grid points, the emerging-point and extremum
// finders, Furnas' limits and the f_n conversion.
#include "diagram/diagram_features.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "stats/diagram_surface.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

using namespace bijam;

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();

double smooth(double x, double y) {
  return std::sin(2.0 * x + 0.3) * std::cos(1.5 * y) + x * y * y;
}

GridValues grid_of(std::size_t n, const std::function<double(double, double)>& f) {
  GridValues g;
  for (std::size_t k = 0; k < n; ++k) {
    g.x.push_back(static_cast<double>(k) / static_cast<double>(n - 1));
    g.y.push_back(static_cast<double>(k) / static_cast<double>(n - 1));
  }
  g.z.resize(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      g.at(i, j) = f(g.x[i], g.y[j]);
  return g;
}

// The largest error on a fine set of points inside [lo, hi]^2.
double max_error(const Surface& s, const std::function<double(double, double)>& f, double lo,
                 double hi) {
  double worst = 0.0;
  for (int a = 0; a <= 100; ++a)
    for (int b = 0; b <= 100; ++b) {
      const double x = lo + (hi - lo) * a / 100.0, y = lo + (hi - lo) * b / 100.0;
      worst = std::max(worst, std::abs(s(x, y) - f(x, y)));
    }
  return worst;
}

PointAverage point(double delta, double xs, std::size_t runs, std::size_t two, double phi1,
                   double phi2 = missing) {
  PointAverage p;
  p.backend = "fire";
  p.contact = "harmonic";
  p.n = 1000;
  p.delta = delta;
  p.xs_requested = xs;
  p.xs = xs;
  p.fn = fn_from_xs(xs, delta);
  p.runs = runs;
  p.two = two;
  if (std::isfinite(phi1))
    p.phi_j1 = {phi1, 0.001, runs};
  if (std::isfinite(phi2))
    p.phi_j2 = {phi2, 0.001, two};
  return p;
}

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (int k = 0; from + k * step <= to + 1e-9; ++k)
    v.push_back(from + k * step);
  return v;
}

// A diagram laid out like the paper's: two transitions for delta <= 0.25 and X_S <= 0.2
// (three realisations, all or two of them finding both), one elsewhere.
DiagramGrid paper_like(const std::function<void(std::vector<PointAverage>&)>& edit = {}) {
  std::vector<PointAverage> pts;
  for (double d : range(0.1, 0.4, 0.05))
    for (double x : range(0.05, 0.4, 0.05)) {
      const bool two = d <= 0.25 + 1e-9 && x <= 0.2 + 1e-9;
      pts.push_back(point(d, x, 3, two ? (x < 0.1 ? 3 : 2) : 0, 0.84, two ? 0.86 : missing));
    }
  if (edit)
    edit(pts);
  return arrange_grid(pts, CompositionAxis::Xs);
}

PointAverage& find_point(std::vector<PointAverage>& pts, double d, double x) {
  for (auto& p : pts)
    if (std::abs(p.delta - d) < 1e-9 && std::abs(p.xs_requested - x) < 1e-9)
      return p;
  throw std::logic_error("no such point");
}

} // namespace

TEST_CASE("bicubic interpolation converges at fourth order, bilinear at second",
          "[diagram][interpolation]") {
  // GSL takes the node derivatives from natural splines, which assume zero curvature at
  // the grid's edges. On a surface with that property the whole rectangle converges as
  // h^4; on a generic one the edges converge as h^2 and the interior as h^4 once the
  // spacing is fine enough for the edge error (decaying over a few cells) to die out.
  auto natural = [](double x, double y) {
    return 0.84 + 0.02 * std::sin(M_PI * x) * std::sin(M_PI * y) + 0.01 * x - 0.005 * y +
           0.003 * x * y;
  };
  std::vector<double> cubic_natural, cubic_inner, cubic_all, linear;
  for (std::size_t n : {11u, 21u, 41u, 81u}) { // 10, 20, 40, 80 intervals
    const Surface nat(grid_of(n, natural), Interpolation::Bicubic);
    const GridValues g = grid_of(n, smooth);
    const Surface cubic(g, Interpolation::Bicubic);
    const Surface lin(g, Interpolation::Bilinear);
    REQUIRE(cubic.interpolation() == Interpolation::Bicubic);
    REQUIRE(cubic.fallback_reason().empty());
    cubic_natural.push_back(max_error(nat, natural, 0.0, 1.0));
    cubic_inner.push_back(max_error(cubic, smooth, 0.3, 0.7));
    cubic_all.push_back(max_error(cubic, smooth, 0.0, 1.0));
    linear.push_back(max_error(lin, smooth, 0.0, 1.0));
  }
  for (std::size_t k = 0; k + 1 < cubic_natural.size(); ++k) {
    INFO("level " << k << ": cubic natural " << cubic_natural[k] << " -> " << cubic_natural[k + 1]
                  << ", cubic inner " << cubic_inner[k] << " -> " << cubic_inner[k + 1]
                  << ", cubic everywhere " << cubic_all[k] << " -> " << cubic_all[k + 1]
                  << ", linear " << linear[k] << " -> " << linear[k + 1]);
    CHECK(cubic_natural[k] / cubic_natural[k + 1] == Approx(16.0).epsilon(0.25));
    CHECK(cubic_all[k] / cubic_all[k + 1] > 3.5);
    CHECK(cubic_all[k] < 0.5 * linear[k]);
    CHECK(linear[k] / linear[k + 1] == Approx(4.0).epsilon(0.15));
  }
  // The interior, once the edges' influence has decayed (40 -> 80 intervals).
  CHECK(cubic_inner[2] / cubic_inner[3] == Approx(16.0).epsilon(0.25));
  CHECK(cubic_natural.back() < 1e-7);
}

TEST_CASE("the interpolant passes through the nodes; too small a grid falls back to bilinear",
          "[diagram][interpolation]") {
  const GridValues g = grid_of(6, smooth);
  const Surface s(g);
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.y.size(); ++j)
      CHECK(s(g.x[i], g.y[j]) == Approx(g.at(i, j)).margin(1e-12));
  // Outside the rectangle it is held at the edge instead of aborting in GSL.
  CHECK(s(-1.0, 0.5) == Approx(s(0.0, 0.5)));
  CHECK(s(0.5, 7.0) == Approx(s(0.5, 1.0)));

  const Surface small(grid_of(3, smooth));
  CHECK(small.interpolation() == Interpolation::Bilinear);
  CHECK_THAT(small.fallback_reason(), Catch::Contains("at least 4"));
  CHECK(small(0.25, 0.25) ==
        Approx(0.25 * (smooth(0, 0) + smooth(0.5, 0) + smooth(0, 0.5) + smooth(0.5, 0.5))));

  GridValues bad = g;
  bad.x[2] = bad.x[1];
  CHECK_THROWS_AS(Surface(bad), InputError);
  GridValues hole = g;
  hole.at(2, 3) = missing;
  CHECK_THROWS_AS(Surface(hole), InputError);
  CHECK_THROWS_AS(Surface(grid_of(1, smooth)), InputError);
}

TEST_CASE("missing grid points are filled harmonically", "[diagram][interpolation]") {
  // A linear function is discrete-harmonic: interior holes come back exactly.
  GridValues g = grid_of(7, [](double x, double y) { return 0.84 + 0.1 * x - 0.05 * y; });
  const GridValues exact = g;
  g.at(2, 3) = missing;
  g.at(3, 3) = missing;
  g.at(4, 1) = missing;
  const FilledGrid f = fill_missing(g);
  CHECK(f.filled.size() == 3);
  for (std::size_t k = 0; k < exact.z.size(); ++k)
    CHECK(f.grid.z[k] == Approx(exact.z[k]).margin(1e-12));

  // A hole at a corner stays within the values around it (no new extremum).
  GridValues c = grid_of(5, smooth);
  c.at(0, 0) = missing;
  const FilledGrid fc = fill_missing(c);
  const double lo = std::min(c.at(1, 0), c.at(0, 1)), hi = std::max(c.at(1, 0), c.at(0, 1));
  CHECK(fc.grid.at(0, 0) >= lo - 1e-12);
  CHECK(fc.grid.at(0, 0) <= hi + 1e-12);

  GridValues none = g;
  for (double& z : none.z)
    z = missing;
  CHECK_THROWS_AS(fill_missing(none), InputError);
}

TEST_CASE("the emerging point of a paper-like diagram", "[diagram][emerging]") {
  SECTION("region below (0.2, 0.25), with an isolated outlier and a minority point") {
    const DiagramGrid g = paper_like([](std::vector<PointAverage>& pts) {
      find_point(pts, 0.4, 0.4).two = 2;  // two of three runs, far from the region
      find_point(pts, 0.3, 0.05).two = 1; // one of three: not a majority
    });
    const EmergingPoint e = find_emerging_point(g);
    REQUIRE(e.found);
    CHECK(e.xs == Approx(0.2));
    CHECK(e.xs_error == Approx(0.025));
    CHECK(e.delta == Approx(0.25));
    CHECK(e.delta_error == Approx(0.025));
    CHECK_FALSE(e.xs_at_edge);
    CHECK_FALSE(e.delta_at_edge);
    CHECK(e.region.size() == 4 * 4);
    REQUIRE(e.outliers.size() == 1);
    CHECK(g.delta[e.outliers[0] / g.composition.size()] == Approx(0.4));
    // f_n at the region's largest f_n, half the f_n spacing there.
    CHECK(e.fn == Approx(fn_from_xs(0.2, 0.1)));
    CHECK(e.fn_error == Approx(0.5 * (fn_from_xs(0.25, 0.1) - fn_from_xs(0.2, 0.1))));
    for (std::size_t i = 0; i < g.delta.size(); ++i) {
      if (g.delta[i] <= 0.25 + 1e-9)
        CHECK(e.boundary_xs[i] == Approx(0.2));
      else
        CHECK(std::isnan(e.boundary_xs[i]));
    }
  }
  SECTION("a region up to the grid's last composition only bounds X_S* from below") {
    const DiagramGrid g = paper_like([](std::vector<PointAverage>& pts) {
      for (double x : range(0.05, 0.4, 0.05))
        find_point(pts, 0.1, x).two = 3;
    });
    const EmergingPoint e = find_emerging_point(g);
    REQUIRE(e.found);
    CHECK(e.xs == Approx(0.4));
    CHECK(e.xs_at_edge);
    CHECK(e.delta == Approx(0.25));
  }
  SECTION("no point with two transitions in most runs: none") {
    const DiagramGrid g = paper_like([](std::vector<PointAverage>& pts) {
      for (auto& p : pts)
        p.two = std::min<std::size_t>(p.two, 1);
    });
    const EmergingPoint e = find_emerging_point(g);
    CHECK_FALSE(e.found);
    CHECK(e.region.empty());
  }
  SECTION("a gap in the grid (a point whose runs all failed) is not two transitions") {
    const DiagramGrid g = paper_like([](std::vector<PointAverage>& pts) {
      PointAverage& p = find_point(pts, 0.25, 0.2);
      p.runs = 0;
      p.two = 0;
      p.failed = 3;
    });
    const EmergingPoint e = find_emerging_point(g);
    CHECK(e.region.size() == 15);
    CHECK(e.xs == Approx(0.2));
    CHECK(e.delta == Approx(0.25));
  }
}

TEST_CASE("the minima and the maximum of an interpolated diagram", "[diagram][extrema]") {
  // Two wells at the paper's minima, (delta, X_S) = (0.8, 0.4) and (0.35, 0.15) (the
  // second moved off the grid's edge), and a peak at (0.2, 0.7) on a tilted plane.
  auto phi = [](double d, double x) {
    return 0.84 + 0.004 * d -
           0.010 * std::exp(-((d - 0.8) * (d - 0.8) + (x - 0.4) * (x - 0.4)) / 0.02) -
           0.012 * std::exp(-((d - 0.35) * (d - 0.35) + (x - 0.15) * (x - 0.15)) / 0.02) +
           0.03 * std::exp(-((d - 0.2) * (d - 0.2) + (x - 0.7) * (x - 0.7)) / 0.01);
  };
  std::vector<PointAverage> pts;
  for (double d : range(0.1, 0.9, 0.05))
    for (double x : range(0.05, 0.95, 0.05))
      pts.push_back(point(d, x, 3, 0, phi(d, x)));
  const DiagramGrid g = arrange_grid(pts, CompositionAxis::Xs);
  FilledGrid f = fill_missing(node_values(g, [](const PointAverage& p) { return p.phi_j1.mean; }));
  const Surface s(f.grid);
  REQUIRE(s.interpolation() == Interpolation::Bicubic);
  const GridValues lattice = sample(s, 321, 361);

  // The exact minima of phi, for comparison (the tilt moves them a little).
  auto exact_min = [&](double d0, double x0) {
    double bd = d0, bx = x0;
    for (double d = d0 - 0.05; d <= d0 + 0.05; d += 2.5e-4)
      for (double x = x0 - 0.05; x <= x0 + 0.05; x += 2.5e-4)
        if (phi(d, x) < phi(bd, bx))
          bd = d, bx = x;
    return std::pair{bd, bx};
  };
  const auto [d1, x1] = exact_min(0.35, 0.15);
  const auto [d2, x2] = exact_min(0.8, 0.4);

  const std::vector<Extremum> minima = local_minima(lattice, {});
  std::size_t interior = 0;
  for (const Extremum& m : minima)
    interior += m.place == ExtremumPlace::Interior;
  REQUIRE(interior == 2);
  // Sorted by value: the deeper well first.
  CHECK(minima[0].place == ExtremumPlace::Interior);
  CHECK(minima[0].x == Approx(d1).margin(0.006));
  CHECK(minima[0].y == Approx(x1).margin(0.006));
  CHECK(minima[0].value == Approx(phi(d1, x1)).margin(2e-5));
  CHECK(minima[1].x == Approx(d2).margin(0.006));
  CHECK(minima[1].y == Approx(x2).margin(0.006));
  CHECK(minima[1].value == Approx(phi(d2, x2)).margin(2e-5));

  const Extremum top = global_maximum(lattice);
  CHECK(top.place == ExtremumPlace::Interior);
  CHECK(top.x == Approx(0.2).margin(0.006));
  CHECK(top.y == Approx(0.7).margin(0.006));

  // Excluding a region around the deeper well: no minimum is reported inside it, the
  // other well remains, and the surface's descent into the region shows as a
  // constrained minimum on the region's edge.
  std::vector<std::size_t> region;
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (std::size_t j = 0; j < g.composition.size(); ++j)
      if (g.delta[i] <= 0.45 + 1e-9 && g.composition[j] <= 0.25 + 1e-9)
        region.push_back(i * g.composition.size() + j);
  const std::vector<char> mask = region_mask(g, region, lattice);
  const std::vector<Extremum> outside = local_minima(lattice, mask);
  bool found_second = false, region_edge = false;
  for (const Extremum& m : outside) {
    CHECK_FALSE(mask[m.i * lattice.y.size() + m.j]);
    CHECK_FALSE((m.x < 0.45 && m.y < 0.25));
    if (m.place == ExtremumPlace::Interior && std::abs(m.x - d2) < 0.006 &&
        std::abs(m.y - x2) < 0.006)
      found_second = true;
    region_edge = region_edge || m.place == ExtremumPlace::RegionEdge;
  }
  CHECK(found_second);
  CHECK(region_edge);
  // The nearest-node rule puts the region's edge half a grid spacing beyond its nodes.
  CHECK(mask[0]);
  const std::size_t a = static_cast<std::size_t>(std::lround((0.4725 - 0.1) / 0.8 * 320));
  const std::size_t b = static_cast<std::size_t>(std::lround((0.15 - 0.05) / 0.9 * 360));
  CHECK(mask[a * lattice.y.size() + b]);
  CHECK_FALSE(mask[(a + 2) * lattice.y.size() + b]);

  // Along the size ratio of the second well, one interior minimum near X_S = 0.4.
  const std::vector<Extremum> along = minima_along_y(s, 0.8, 901);
  std::size_t inner = 0;
  for (const Extremum& m : along)
    if (m.place == ExtremumPlace::Interior) {
      ++inner;
      CHECK(m.y == Approx(0.4).margin(0.005));
    }
  CHECK(inner == 1);
}

TEST_CASE("Furnas' 2D limits and their crossing", "[diagram][furnas]") {
  CHECK(furnas_crossing(0.81) == Approx(0.19 / 1.19));
  CHECK(furnas_crossing(0.81) == Approx(0.1597).margin(5e-5));
  for (double phi : {0.78, 0.81, 0.84, 0.9069}) {
    const double x = furnas_crossing(phi);
    CHECK(x == Approx((1 - phi) / (2 - phi)));
    CHECK(furnas_large_limit(x, phi) == Approx(furnas_small_limit(x, phi)));
    // Both start from the monodisperse value; the mixed limit returns to it at X_S = 1.
    CHECK(furnas_large_limit(0.0, phi) == Approx(phi));
    CHECK(furnas_small_limit(0.0, phi) == Approx(1.0));
    CHECK(furnas_small_limit(1.0, phi) == Approx(phi));
    CHECK(furnas_large_limit(0.5, phi) == Approx(2 * phi));
  }
  // For phi_mono = 0.81 the model peaks at phi_mono (2 - phi_mono) at the crossing.
  CHECK(furnas_large_limit(furnas_crossing(0.81), 0.81) == Approx(0.81 * 1.19));
}

TEST_CASE("phi_mono from the data", "[diagram][furnas]") {
  SECTION("from the one-species points where the grid has X_S = 1") {
    std::vector<PointAverage> pts;
    for (double d : {0.3, 0.6, 0.9})
      for (double x : {0.5, 1.0})
        pts.push_back(point(d, x, 3, 0, x == 1.0 ? 0.80 + 0.01 * d : 0.85));
    const MonodisperseReference m = monodisperse_phi(arrange_grid(pts, CompositionAxis::Xs));
    CHECK(m.points == 3);
    CHECK(m.phi == Approx(0.80 + 0.01 * 0.6));
    CHECK_THAT(m.source, Catch::Contains("one species"));
  }
  SECTION("otherwise from the size ratio closest to 1") {
    std::vector<PointAverage> pts;
    for (double d : {0.3, 0.6, 0.9})
      for (double x : {0.2, 0.5})
        pts.push_back(point(d, x, 3, 0, d == 0.9 ? 0.82 + 0.02 * x : 0.86));
    const MonodisperseReference m = monodisperse_phi(arrange_grid(pts, CompositionAxis::Xs));
    CHECK(m.points == 2);
    CHECK(m.phi == Approx(0.82 + 0.02 * 0.35));
    CHECK_THAT(m.source, Catch::Contains("0.9"));
  }
}

TEST_CASE("the composition axis in f_n, and grids on f_n", "[diagram][composition]") {
  // 50:50 by number at delta = 1/1.4 (O'Hern et al.) is X_S = 0.3378.
  const double delta = 1.0 / 1.4;
  std::vector<PointAverage> pts;
  for (double d : {0.5, delta})
    for (double x : {0.1, 0.3378})
      pts.push_back(point(d, x, 1, 0, 0.84));
  const DiagramGrid g = arrange_grid(pts, CompositionAxis::Xs);
  CHECK(g.fn(delta, xs_from_fn(0.5, delta)) == Approx(0.5));
  CHECK(g.fn(delta, 0.3378) == Approx(0.5).margin(1e-4));
  CHECK(g.xs(delta, 0.3378) == Approx(0.3378));
  CHECK(g.fn(0.5, 0.1) == Approx(0.1 / (0.1 + 0.9 * 0.25)));

  // A grid laid out in f_n: the node coordinates are f_n, X_S follows per size ratio.
  std::vector<PointAverage> byfn;
  for (double d : {0.5, delta})
    for (double f : {0.3, 0.5}) {
      PointAverage p = point(d, xs_from_fn(f, d), 1, 0, 0.84);
      p.xs_requested = f;
      byfn.push_back(p);
    }
  const DiagramGrid h = arrange_grid(byfn, CompositionAxis::Fn);
  CHECK(h.composition == std::vector<double>{0.3, 0.5});
  CHECK(h.xs(delta, 0.5) == Approx(0.3378).margin(1e-4));
  CHECK(h.fn(delta, 0.5) == Approx(0.5));
  CHECK(h.xs(0.5, 0.3) == Approx(0.3 * 0.25 / (0.7 + 0.3 * 0.25)));
}

TEST_CASE("the composition axis of a grid, read off its points", "[diagram][composition]") {
  std::vector<PointAverage> byxs, byfn;
  for (double d : {0.3, 0.6})
    for (double c : {0.2, 0.5}) {
      PointAverage p = point(d, c, 2, 0, 0.84);
      p.xs = c + 0.003; // the realised composition of integer counts
      byxs.push_back(p);
      PointAverage q = point(d, xs_from_fn(c, d), 2, 0, 0.84);
      q.xs_requested = c;
      q.fn = c - 0.004;
      byfn.push_back(q);
    }
  CHECK(infer_axis(byxs) == CompositionAxis::Xs);
  CHECK(infer_axis(byfn) == CompositionAxis::Fn);
}

TEST_CASE("grids a diagram cannot be drawn from are refused", "[diagram]") {
  std::vector<PointAverage> one_delta{point(0.5, 0.1, 1, 0, 0.84), point(0.5, 0.2, 1, 0, 0.84)};
  CHECK_THROWS_AS(arrange_grid(one_delta, CompositionAxis::Xs), InputError);
  std::vector<PointAverage> mixed{point(0.5, 0.1, 1, 0, 0.84), point(0.6, 0.2, 1, 0, 0.84)};
  mixed[1].n = 5000;
  CHECK_THROWS_AS(arrange_grid(mixed, CompositionAxis::Xs), InputError);
  std::vector<PointAverage> twice{point(0.5, 0.1, 1, 0, 0.84), point(0.5, 0.1, 1, 0, 0.85),
                                  point(0.6, 0.2, 1, 0, 0.84)};
  CHECK_THROWS_AS(arrange_grid(twice, CompositionAxis::Xs), InputError);
  CHECK_THROWS_AS(arrange_grid({}, CompositionAxis::Xs), InputError);
}

TEST_CASE("the failed runs of a grid point join its finished ones", "[diagram]") {
  // Failed runs carry no contact law, so the averages hold them as a group of their own.
  PointAverage failed = point(0.5, 0.1, 0, 0, missing);
  failed.contact.clear();
  failed.failed = 2;
  std::vector<PointAverage> pts{failed, point(0.5, 0.1, 1, 0, 0.84), point(0.5, 0.2, 3, 0, 0.85),
                                point(0.6, 0.1, 3, 0, 0.85), point(0.6, 0.2, 3, 0, 0.85)};
  const DiagramGrid g = arrange_grid(pts, CompositionAxis::Xs);
  CHECK(g.points.size() == 4);
  REQUIRE(g.at(0, 0));
  CHECK(g.at(0, 0)->runs == 1);
  CHECK(g.at(0, 0)->failed == 2);
  CHECK(g.at(0, 0)->phi_j1.mean == Approx(0.84));
}
