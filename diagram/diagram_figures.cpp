#include "diagram/diagram_figures.hpp"

#include "figures/dat_file.hpp"
#include "figures/figure_style.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <string_view>
#include <utility>

namespace bijam::diagram {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// N_S / N_L of the iso-lines drawn on the map (the paper's Fig. 1c draws a few such).
constexpr double iso_ratios[] = {0.5, 1.0, 2.0, 5.0, 10.0, 20.0};

// A script or caption in the words of the grid's dimension. They are written for disks, and
// their braces are gnuplot's (n_{L1}, '10^{%L}'), so they take no placeholders: for spheres
// the particle and the dimension are replaced, which is all that differs (the Furnas model is
// the same in 3D, diagram_features.hpp).
std::string in_dimension(std::string text, int dimension) {
  if (dimension != 3)
    return text;
  for (const auto& [from, to] :
       {std::pair<std::string_view, std::string_view>{"disk", "sphere"}, {"2D", "3D"}})
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  return text;
}

// --- data files -----------------------------------------------------------------------

std::string points_dat(const DiagramInput& in, const DiagramAnalysis& a) {
  const DiagramGrid& g = a.grid;
  std::string s = fmt::format(
      "# bijam diagram: grid averages over the realisations of {}\n"
      "# One block per size ratio (gnuplot index k is the k-th delta, increasing); mean and\n"
      "# sample standard deviation over the finished runs; the second transition over the\n"
      "# runs that found one. NaN: absent.\n"
      "# columns: 1 delta  2 X_S  3 f_n  4 X_S_realised  5 f_n_realised  6 N_S/N_L  7 runs\n"
      "#   8 failed  9 two_transitions  10 majority_two  11 in_region  12 phi_J1  13 phi_J1_std\n"
      "#   14 phi_J2  15 phi_J2_std  16 n_L1  17 n_S1  18 n_S2  19 dn_S  20 alpha1\n"
      "#   21 alpha1_std  22 alpha2  23 alpha2_std\n",
      in.source);
  std::vector<char> region(g.size(), 0);
  for (std::size_t k : a.emerging.region)
    region[k] = 1;
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    if (i > 0)
      s += "\n\n";
    for (std::size_t j = 0; j < g.composition.size(); ++j) {
      const PointAverage* p = g.at(i, j);
      if (!p)
        continue;
      const double d = g.delta[i], c = g.composition[j];
      const double xs = g.xs(d, c);
      s += fmt::format(
          "{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n", dat(d), dat(xs),
          dat(g.fn(d, c)), dat(p->runs ? p->xs : nan), dat(p->runs ? p->fn : nan),
          dat(ns_over_nl(xs, d, g.dimension)), p->runs, p->failed, p->two, majority_two(*p) ? 1 : 0,
          static_cast<int>(region[i * g.composition.size() + j]), dat(mean_or_nan(p->phi_j1)),
          dat(std_or_nan(p->phi_j1)), dat(mean_or_nan(p->phi_j2)), dat(std_or_nan(p->phi_j2)),
          dat(mean_or_nan(p->n_l1)), dat(mean_or_nan(p->n_s1)), dat(mean_or_nan(p->n_s2)),
          dat(mean_or_nan(p->dn_s)), dat(mean_or_nan(p->alpha1)), dat(std_or_nan(p->alpha1)),
          dat(mean_or_nan(p->alpha2)), dat(std_or_nan(p->alpha2)));
    }
  }
  return s;
}

std::string surface_dat(const DiagramAnalysis& a) {
  const DiagramGrid& g = a.grid;
  std::string s = fmt::format(
      "# bijam diagram: the {} interpolant of the grid averages on a {} x {} lattice\n"
      "# (gnuplot grid format: one scan along the composition per size ratio). The fractions\n"
      "# are clamped to [0, 1]; dn_S is 0 where a run found one transition.\n"
      "# columns: 1 delta  2 X_S  3 f_n  4 phi_J1  5 n_L1  6 n_S1  7 dn_S  8 in_region\n",
      interpolation_name(a.interpolation), a.phi.x.size(), a.phi.y.size());
  const std::size_t ny = a.phi.y.size();
  for (std::size_t i = 0; i < a.phi.x.size(); ++i) {
    if (i > 0)
      s += '\n';
    for (std::size_t j = 0; j < ny; ++j) {
      const double d = a.phi.x[i], c = a.phi.y[j];
      s += fmt::format("{} {} {} {} {} {} {} {}\n", dat(d), dat(g.xs(d, c)), dat(g.fn(d, c)),
                       dat(a.phi.at(i, j)), dat(a.n_l1.at(i, j)), dat(a.n_s1.at(i, j)),
                       dat(a.dn_s.at(i, j)), static_cast<int>(a.in_region[i * ny + j]));
    }
  }
  return s;
}

// The cell edges of sorted grid values: midway between neighbours, the outer ones
// at the first and last value (the maps' range).
std::vector<double> cell_edges(const std::vector<double>& v) {
  std::vector<double> e{v.front()};
  for (std::size_t k = 1; k < v.size(); ++k)
    e.push_back(0.5 * (v[k - 1] + v[k]));
  e.push_back(v.back());
  return e;
}

// One flat cell per grid point, in gnuplot's grid format for pm3d: every cell edge
// appears twice, so each drawn quad has four corners of one point's value and the
// quads between two copies of an edge have no area. For indicator-like quantities,
// where an interpolant would invent values between the measured points.
std::string cells_dat(const DiagramAnalysis& a) {
  const DiagramGrid& g = a.grid;
  const std::vector<double> de = cell_edges(g.delta), ce = cell_edges(g.composition);
  std::string s = "# bijam diagram: the measured grid points as flat cells (no interpolation);\n"
                  "# each cell edge is written twice, so pm3d draws every cell in its point's "
                  "value\n# columns: 1 delta  2 X_S  3 f_n  4 dn_S (n_S2 - n_S1 over all runs, 0 "
                  "for one transition)  5 two_transitions / runs\n";
  for (std::size_t r = 0; r < 2 * g.delta.size(); ++r) {
    if (r > 0)
      s += '\n';
    const std::size_t i = r / 2;
    const double d = de[i + r % 2];
    for (std::size_t col = 0; col < 2 * g.composition.size(); ++col) {
      const std::size_t j = col / 2;
      const double c = ce[j + col % 2];
      const PointAverage* p = g.at(i, j);
      const double dn = p ? residual_dn_s(*p) : nan;
      const double two = p && p->runs ? static_cast<double>(p->two) / p->runs : nan;
      s += fmt::format("{} {} {} {} {}\n", dat(d), dat(g.xs(d, c)), dat(g.fn(d, c)), dat(dn),
                       dat(two));
    }
  }
  return s;
}

std::string slices_dat(const DiagramAnalysis& a) {
  const DiagramGrid& g = a.grid;
  std::string s = "# bijam diagram: the interpolated phi_J1 along the composition at each "
                  "measured size ratio\n# (gnuplot index k is the k-th delta, as in "
                  "points.dat)\n# columns: 1 delta  2 X_S  3 f_n  4 phi_J1\n";
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    if (i > 0)
      s += "\n\n";
    for (std::size_t j = 0; j < a.slice_c.size(); ++j)
      s += fmt::format("{} {} {} {}\n", dat(g.delta[i]), dat(g.xs(g.delta[i], a.slice_c[j])),
                       dat(g.fn(g.delta[i], a.slice_c[j])), dat(a.slices[i][j]));
  }
  return s;
}

// Whether a small label at (x, delta) would cover a marker of an extremum of phi_J1.
bool covers_extremum(const DiagramAnalysis& a, double x, double delta) {
  const DiagramGrid& g = a.grid;
  const auto near = [&](const Extremum& m) {
    return std::fabs(g.xs(m.x, m.y) - x) < 0.06 * (a.xs_hi - a.xs_lo) &&
           std::fabs(m.x - delta) < 0.06 * (a.delta_hi - a.delta_lo);
  };
  return near(a.maximum) || std::any_of(a.minima.begin(), a.minima.end(), near);
}

std::string iso_dat(const DiagramAnalysis& a, std::string& labels,
                    std::vector<std::pair<double, double>>& label_at) {
  const bool spheres = a.grid.dimension == 3;
  std::string s = fmt::format("# bijam diagram: lines of constant N_S/N_L, X_S = r delta^{0} / "
                              "(1 + r delta^{0})\n# (one block per ratio r)\n# columns: 1 r  2 "
                              "delta  3 X_S\n",
                              a.grid.dimension);
  labels = "# bijam diagram: where each N_S/N_L line leaves the plotted rectangle\n"
           "# columns: 1 X_S  2 delta  3 label\n";
  bool first = true;
  for (double r : iso_ratios) {
    // A small particle's share of the volume is delta^d of a large one's.
    const auto xs_of = [r, spheres](double d) {
      return spheres ? r * d * d * d / (1.0 + r * d * d * d) : r * d * d / (1.0 + r * d * d);
    };
    // The line rises with delta: drawn only if it crosses the plotted rectangle.
    if (xs_of(a.delta_hi) < a.xs_lo || xs_of(a.delta_lo) > a.xs_hi)
      continue;
    if (!first)
      s += "\n\n";
    first = false;
    for (int k = 0; k <= 200; ++k) {
      const double d = a.delta_lo + (a.delta_hi - a.delta_lo) * k / 200.0;
      s += fmt::format("{} {} {}\n", dat(r), dat(d), dat(xs_of(d)));
    }
    // The label sits just inside the rectangle where the line leaves it, at the top or,
    // for a line that leaves through the right-hand side, there.
    const double inset_d = 0.03 * (a.delta_hi - a.delta_lo);
    const double inset_x = 0.03 * (a.xs_hi - a.xs_lo);
    double d = a.delta_hi - inset_d;
    if (xs_of(a.delta_hi) > a.xs_hi)
      d = spheres ? std::cbrt(a.xs_hi / (r * (1.0 - a.xs_hi)))
                  : std::sqrt(a.xs_hi / (r * (1.0 - a.xs_hi)));
    double x = std::min(xs_of(d), a.xs_hi - inset_x);
    // Moved down its line, off a minimum's or the maximum's marker.
    for (int step = 0; step < 10 && covers_extremum(a, x, d) && d - inset_d > a.delta_lo; ++step) {
      d -= 2.0 * inset_d;
      x = std::min(xs_of(d), a.xs_hi - inset_x);
    }
    labels += fmt::format("{} {} \"{:g}\"\n", dat(x), dat(d), r);
    label_at.emplace_back(x, d);
  }
  return s;
}

std::string furnas_dat(const DiagramAnalysis& a) {
  // The same limits in either dimension (diagram_features.hpp); phi_mono is the dimension's.
  std::string s = fmt::format(
      "# bijam diagram: Furnas' {} limits for delta -> 0 with phi_mono = {:.6f}\n"
      "# large: phi_mono/(1 - X_S) (shown while below 1); small: phi_mono/(phi_mono + (1 -\n"
      "# phi_mono) X_S); model: the large limit below their crossing X_S* = {:.6f}, the "
      "small one above\n# columns: 1 X_S  2 large  3 small  4 model\n",
      a.grid.dimension == 3 ? "3D (spheres)" : "2D", a.phi_mono, a.furnas_xs);
  for (int k = 0; k <= 400; ++k) {
    const double x = k / 400.0;
    const double large = x < 1.0 ? furnas_large_limit(x, a.phi_mono) : nan;
    const double small = furnas_small_limit(x, a.phi_mono);
    s += fmt::format("{} {} {} {}\n", dat(x), dat(large <= 1.0 ? large : nan), dat(small),
                     dat(x < a.furnas_xs ? large : small));
  }
  return s;
}

std::string features_dat(const DiagramAnalysis& a) {
  const DiagramGrid& g = a.grid;
  std::string s = "# bijam diagram: local minima of phi_J1 outside the two-transition region, "
                  "and its maximum\n# columns: 1 kind  2 delta  3 X_S  4 f_n  5 phi_J1\n";
  for (const Extremum& m : a.minima)
    s += fmt::format("minimum {} {} {} {}\n", dat(m.x), dat(g.xs(m.x, m.y)), dat(g.fn(m.x, m.y)),
                     dat(m.value));
  const Extremum& m = a.maximum;
  s += fmt::format("maximum {} {} {} {}\n", dat(m.x), dat(g.xs(m.x, m.y)), dat(g.fn(m.x, m.y)),
                   dat(m.value));
  return s;
}

// The dashed lines from the axes to the emerging point, as data rather than arrows: an
// arrow in front of a colour map would also cover the measured markers on X_S* and
// delta*, which the maps draw after these lines. Without a region the path lies outside
// the plotted rectangle and draws nothing.
std::string emerging_dat(const DiagramAnalysis& a, const EmergingPoint& e) {
  const double x_edge = a.xs_lo - 0.03 * (a.xs_hi - a.xs_lo);
  const double y_edge = a.delta_lo - 0.03 * (a.delta_hi - a.delta_lo);
  const double x = e.found ? e.xs : a.xs_lo - 10.0, y = e.found ? e.delta : a.delta_lo - 10.0;
  return fmt::format("# bijam diagram: the path from the delta axis to the emerging point and "
                     "down to the X_S axis\n# columns: 1 X_S  2 delta\n{} {}\n{} {}\n{} {}\n",
                     dat(e.found ? x_edge : x), dat(y), dat(x), dat(y), dat(x),
                     dat(e.found ? y_edge : y));
}

std::string delta_words(const std::vector<double>& deltas) {
  std::string s;
  for (double d : deltas)
    s += fmt::format("{}{:g}", s.empty() ? "" : " ", d);
  return s;
}

// A gnuplot array of the given values.
std::string gnuplot_array(const char* name, const std::vector<double>& v) {
  std::string s = fmt::format("array {}[{}] = [", name, std::max<std::size_t>(v.size(), 1));
  for (std::size_t k = 0; k < v.size(); ++k)
    s += (k ? ", " : "") + dat(v[k]);
  return s + (v.empty() ? "NaN]\n" : "]\n");
}

std::string values_gp(const DiagramAnalysis& a,
                      const std::vector<std::pair<double, double>>& iso_label_at) {
  const EmergingPoint& e = a.emerging;
  double y_hi = a.phi_hi;
  // The Furnas model peaks at its crossing; the figure should show the peak.
  y_hi = std::max(y_hi, furnas_large_limit(a.furnas_xs, a.phi_mono));
  // Where fig1c's contour labels must not go, (X_S, delta): the measured points, the
  // extrema, the emerging point and the N_S/N_L labels.
  const DiagramGrid& g = a.grid;
  std::vector<double> kx, ky;
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (std::size_t j = 0; j < g.composition.size(); ++j)
      if (g.at(i, j)) {
        kx.push_back(g.xs(g.delta[i], g.composition[j]));
        ky.push_back(g.delta[i]);
      }
  for (const Extremum& m : a.minima) {
    kx.push_back(g.xs(m.x, m.y));
    ky.push_back(m.x);
  }
  kx.push_back(g.xs(a.maximum.x, a.maximum.y));
  ky.push_back(a.maximum.x);
  if (e.found) {
    kx.push_back(e.xs);
    ky.push_back(e.delta);
  }
  for (const auto& [x, d] : iso_label_at) {
    kx.push_back(x);
    ky.push_back(d);
  }
  return fmt::format("# The numbers the figure scripts use, written by bijam diagram.\n"
                     "found = {}            # 1 when there is a second-transition region\n"
                     "xs_star = {}\nxs_star_err = {}\ndelta_star = {}\ndelta_star_err = {}\n"
                     "xs_lo = {}\nxs_hi = {}\ndelta_lo = {}\ndelta_hi = {}\n"
                     "phi_lo = {}\nphi_hi = {}\nsurf_lo = {}\nsurf_hi = {}\nfurnas_hi = {}\n"
                     "phi_mono = {}\nfurnas_xs = {}\nn_delta = {}\n"
                     "deltas = \"{}\"   # the size ratios, word(deltas, k + 1) is block k\n"
                     "# Margins beyond the measured rectangle, so that a marker on its edge is\n"
                     "# drawn whole.\nxs_pad = {}\ndelta_pad = {}\n"
                     "# (X_S, delta) of what fig1c's contour labels keep clear of: the measured\n"
                     "# points, the extrema, the emerging point, the N_S/N_L labels.\n{}{}",
                     e.found ? 1 : 0, dat(e.found ? e.xs : 0.0), dat(e.found ? e.xs_error : 0.0),
                     dat(e.found ? e.delta : 0.0), dat(e.found ? e.delta_error : 0.0), dat(a.xs_lo),
                     dat(a.xs_hi), dat(a.delta_lo), dat(a.delta_hi), dat(a.phi_lo), dat(a.phi_hi),
                     dat(a.surf_lo), dat(a.surf_hi), dat(y_hi), dat(a.phi_mono), dat(a.furnas_xs),
                     a.grid.delta.size(), delta_words(a.grid.delta),
                     dat(0.03 * (a.xs_hi - a.xs_lo)), dat(0.03 * (a.delta_hi - a.delta_lo)),
                     gnuplot_array("keep_x", kx), gnuplot_array("keep_y", ky));
}

// --- gnuplot scripts ------------------------------------------------------------------

std::string common_gp(FigureFormat format) {
  return "# Shared by the figure scripts: the terminal, the palette and the colours. A script\n"
         "# sets width and height (pixels), then loads this file and values.gp.\n" +
         terminal_lines(format, "width", "height") +
         fmt::format("ext = '{}'   # the pictures' extension, for the terminal above\n",
                     figure_extension(format)) +
         "set datafile missing \"NaN\"\n" + sequential_palette() +
         R"(set grid front lc rgb '#80808080'
# One distinguishable colour per size ratio (block k of points.dat and slices.dat),
# instead of a continuous palette on which neighbouring hues look alike.
colours = ")" +
         distinct_colours() +
         R"("
colour(k) = word(colours, k % words(colours) + 1)
delta_title(k) = sprintf('δ = %s', word(deltas, k + 1))
)";
}

// A map of one column of surface.dat over (X_S, delta), a margin beyond the measured
// rectangle so that its edge points are drawn whole. Used by the phi_J map and the
// three fraction panels.
const char* map_setup = R"(set view map
set xlabel 'X_S'
set ylabel 'δ'
set xrange [xs_lo - xs_pad:xs_hi + xs_pad]
set yrange [delta_lo - delta_pad:delta_hi + delta_pad]
unset grid
)";

// The emerging point on a colour map: a ring where the dashed lines from the axes meet
// (at a grid corner the lines have no length, the ring still shows), open so that the
// marker of the grid point under it shows through, at height mark_z, which the script
// sets inside its z range. The lines themselves are `emerging_path`, drawn before the
// measured markers.
const char* emerging_lines = R"(if (found) {
  set label 9 '' at xs_star, delta_star, mark_z point pt 6 ps 2.6 lw 5 lc 'white' front
  set label 10 '' at xs_star, delta_star, mark_z point pt 6 ps 2.6 lw 2 lc 'black' front
}
emerging_title = found ? sprintf('emerging point (X_S^*, δ^*) = (%.3f, %.3f)', xs_star, delta_star) : ''
)";

// Black over white, so that they show on every colour of the scale.
const char* emerging_path =
    R"(      'emerging.dat' using 1:2:(mark_z) with lines lw 4.5 lc 'white' notitle, \
      'emerging.dat' using 1:2:(mark_z) with lines dt 2 lw 2.5 lc 'black' notitle, \
)";

std::string fig1c_gp() {
  return std::string("# Fig. 1c: phi_J1 over (X_S, delta) with contours, the measured points,\n"
                     "# lines of constant N_S/N_L and the emerging point.\n"
                     "width = 1100; height = 850\nload 'common.gp'\nload 'values.gp'\n"
                     "set output 'fig1c_map' . ext\n") +
         map_setup + "mark_z = surf_lo\n" + emerging_lines + R"(set zrange [surf_lo:surf_hi]
set cbrange [surf_lo:surf_hi]
set cblabel 'φ_{J1} (interpolated)'
set title 'Jamming diagram: φ_{J1} over (X_S, δ)'
# Contour lines into a datablock, then drawn over the colour map.
set contour base
set cntrparam levels auto 12
unset surface
set table $contours
splot 'surface.dat' using 2:1:4 with lines notitle
unset table
unset contour
set surface
# A contour label is kept only where it covers nothing else: away from keep_x/keep_y
# (values.gp), from the labels already kept (further along its own contour) and from
# the map's edge. Lengths are in fractions of the axes.
rx(x) = (x - xs_lo) / (xs_hi - xs_lo)
ry(y) = (y - delta_lo) / (delta_hi - delta_lo)
crowded(x, y) = sum [k=1:|keep_x|] ((abs(rx(x) - rx(keep_x[k])) < 0.045 && abs(ry(y) - ry(keep_y[k])) < 0.04) ? 1 : 0)
array label_x[400]; array label_y[400]; array label_z[400]
n_labels = 0
near_label(x, y, z) = (n_labels == 0) ? 0 : sum [k=1:n_labels] ((abs(rx(x) - rx(label_x[k])) < (label_z[k] == z ? 0.3 : 0.08) && abs(ry(y) - ry(label_y[k])) < (label_z[k] == z ? 0.3 : 0.05)) ? 1 : 0)
inside(x, y) = rx(x) > 0.04 && rx(x) < 0.96 && ry(y) > 0.03 && ry(y) < 0.97
keep_label(x, y, z) = (n_labels < 400 && inside(x, y) && crowded(x, y) == 0 && near_label(x, y, z) == 0) ? (n_labels = n_labels + 1, label_x[n_labels] = x, label_y[n_labels] = y, label_z[n_labels] = z, 1) : 0
set bmargin 8
set style textbox opaque noborder margins 1, 0.5
# Two columns of three: the emerging point's entry is long, and a row that does not fit
# the width is dropped.
set key at screen 0.45, 0.085 center center vertical maxrows 3 box opaque samplen 2.5
# Markers drawn white under a black outline, so that they show on every colour of the
# scale.
splot 'surface.dat' using 2:1:4 with pm3d notitle, \
      $contours using 1:2:(surf_lo) with lines lc 'black' lw 0.7 notitle, \
      $contours using (keep_label($1, $2, $3) ? $1 : NaN):2:(surf_lo):(sprintf('%.3f', $3)) every 5 with labels boxed font ',8' notitle, \
      'iso.dat' using ($3 >= xs_lo && $3 <= xs_hi ? $3 : NaN):2:(surf_lo) with lines dt 4 lw 1.8 lc 'red' title 'N_S/N_L = const', \
      'iso_labels.dat' using 1:2:(surf_lo):3 with labels boxed tc 'red' font ',9' notitle, \
)" + std::string(emerging_path) +
         R"(      'points.dat' using 2:1:(surf_lo) with points pt 7 ps 1.2 lc 'white' notitle, \
      'points.dat' using 2:1:(surf_lo) with points pt 6 ps 1.2 lw 1.5 lc 'black' title 'first transition', \
      'points.dat' using 2:1:($10 > 0 ? surf_lo : NaN) with points pt 9 ps 1.6 lc 'red' title 'second (most runs)', \
      'points.dat' using 2:1:($10 > 0 ? surf_lo : NaN) with points pt 8 ps 1.6 lw 1 lc 'black' notitle, \
      'features.dat' using ((strcol(1) eq 'minimum') ? $3 : NaN):2:(surf_lo) with points pt 2 ps 3 lw 6 lc 'black' notitle, \
      'features.dat' using ((strcol(1) eq 'minimum') ? $3 : NaN):2:(surf_lo) with points pt 2 ps 3 lw 3 lc rgb '#ff00ff' title 'minima', \
      'features.dat' using ((strcol(1) eq 'maximum') ? $3 : NaN):2:(surf_lo) with points pt 12 ps 3 lw 6 lc 'black' notitle, \
      'features.dat' using ((strcol(1) eq 'maximum') ? $3 : NaN):2:(surf_lo) with points pt 12 ps 3 lw 3 lc rgb '#ff00ff' title 'maximum', \
      keyentry with linespoints dt 2 lw 2.5 pt 6 ps 2 lc 'black' title emerging_title
)";
}

std::string fig1a_gp() {
  return R"(# Fig. 1a: the phi_J1 surface over (X_S, delta) with the measured points of both transitions.
width = 1100; height = 850
load 'common.gp'
load 'values.gp'
set output 'fig1a_surface' . ext
set title 'Jamming diagram: interpolated φ_{J1} and measured points'
set xlabel 'X_S'
set ylabel 'δ'
set zlabel 'φ_J' rotate by 90
set xrange [xs_lo:xs_hi]
set yrange [delta_lo:delta_hi]
set zrange [phi_lo:phi_hi]
set cbrange [surf_lo:surf_hi]
set cblabel 'φ_{J1}'
# The colour box clear of the surface's near corner.
set colorbox vertical user origin screen 0.9, screen 0.3 size screen 0.025, screen 0.4
set view 58, 215
# No depthorder: it would hide the measured points lying on the surface; gnuplot's
# automatic scan order draws a single-valued surface back to front by itself.
set pm3d border lc rgb '#00000000' lw 0.1
set xyplane relative 0
set key top left box opaque
splot 'surface.dat' using 2:1:4 every 4:4 with pm3d notitle, \
      'points.dat' using 2:1:12 with points pt 7 ps 1.1 lc 'black' title 'first transition', \
      'points.dat' using 2:1:14 with points pt 9 ps 1.4 lc 'red' title 'second transition'
)";
}

std::string fig1b_gp() {
  return R"(# Fig. 1b: phi_J against X_S for each size ratio: the interpolated first-transition
# line, the measured first and second transitions with standard deviations over realisations.
width = 1100; height = 850
load 'common.gp'
load 'values.gp'
set output 'fig1b_phi_vs_xs' . ext
set title 'φ_J against X_S per size ratio'
set xlabel 'X_S'
set ylabel 'φ_J'
set xrange [xs_lo - xs_pad:xs_hi + xs_pad]
set yrange [phi_lo - 0.005:phi_hi + 0.005]
if (found) {
  set arrow 1 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 2 lc 'black'
}
set key below horizontal maxcols 6 box
plot for [k=0:n_delta-1] 'slices.dat' index k using 2:4 with lines lw 1.5 lc rgb colour(k) title delta_title(k), \
     for [k=0:n_delta-1] 'points.dat' index k using 2:12:13 with yerrorbars pt 7 ps 1.0 lc rgb colour(k) notitle, \
     for [k=0:n_delta-1] 'points.dat' index k using 2:14 with lines dt 2 lw 1.5 lc rgb colour(k) notitle, \
     for [k=0:n_delta-1] 'points.dat' index k using 2:14:15 with yerrorbars pt 9 ps 1.4 lc rgb colour(k) notitle, \
     keyentry with points pt 7 ps 1.0 lc 'black' title 'first transition', \
     keyentry with points pt 9 ps 1.4 lc 'black' title 'second transition', \
     keyentry with lines dt 2 lw 2 lc 'black' title (found ? sprintf('emerging X_S^* = %.3f', xs_star) : '')
)";
}

std::string fig2_gp(const std::string& backbone) {
  return "# Fig. 2: fractions of the disks in the " + backbone + " over (X_S, delta):\n" +
         std::string("# n_L1 and n_S1 at the first transition, n_S2 - n_S1 at the second.\n"
                     "width = 1800; height = 600\nload 'common.gp'\nload 'values.gp'\n"
                     "set output 'fig2_fractions' . ext\n") +
         map_setup + "mark_z = 0\n" + emerging_lines + R"(set size ratio 1
set multiplot layout 1, 3
set cbrange [0:1]
# The measured points white under a black outline, seen on every colour of the scale.
set title '(a) n_{L1}: large disks in the backbone at the first transition'
splot 'surface.dat' using 2:1:5 with pm3d notitle, \
)" + std::string(emerging_path) +
         R"(      'points.dat' using 2:1:(0) with points pt 7 ps 0.8 lc 'white' notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle
set title '(b) n_{S1}: small disks in the backbone at the first transition'
splot 'surface.dat' using 2:1:6 with pm3d notitle, \
)" + std::string(emerging_path) +
         R"(      'points.dat' using 2:1:(0) with points pt 7 ps 0.8 lc 'white' notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle
set title '(c) n_{S2} - n_{S1} per grid point (0 where one transition)'
set cbrange [0:*]
# Flat cells, not an interpolant: between a point with a second transition and one
# without, a smooth surface would invent residuals nobody measured.
splot 'cells.dat' using 2:1:4 with pm3d notitle, \
)" + std::string(emerging_path) +
         R"(      'points.dat' using 2:1:(0) with points pt 7 ps 0.8 lc 'white' notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle, \
      'points.dat' using 2:1:($10 > 0 ? 0 : NaN) with points pt 9 ps 1.2 lc 'red' notitle, \
      'points.dat' using 2:1:($10 > 0 ? 0 : NaN) with points pt 8 ps 1.2 lc 'black' notitle
unset multiplot
)";
}

std::string figs3_gp() {
  return R"(# Fig. S3: the mean overlap <alpha> (in large-disk diameters) at the first and second
# transitions against X_S, standard deviations over realisations.
width = 1100; height = 800
load 'common.gp'
load 'values.gp'
set output 'figS3_overlap' . ext
set title 'Mean overlap at the transitions'
set xlabel 'X_S'
set ylabel '<α> / d_L'
set logscale y
set format y '10^{%L}'
set xrange [xs_lo - xs_pad:xs_hi + xs_pad]
if (found) {
  set arrow 1 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 2 lc 'black'
}
# A margin above and below, so that no marker sits on the frame.
set offsets 0, 0, graph 0.05, graph 0.05
# On the log scale a lower bar is held at a tenth of the mean.
lower(m, s) = (m - s > 0.1 * m) ? m - s : 0.1 * m
set key below horizontal maxcols 6 box
plot for [k=0:n_delta-1] 'points.dat' index k using 2:($20 > 0 ? $20 : NaN):(lower($20, $21)):($20 + $21) with yerrorbars pt 7 ps 1.0 lc rgb colour(k) title delta_title(k), \
     for [k=0:n_delta-1] 'points.dat' index k using 2:($22 > 0 ? $22 : NaN):(lower($22, $23)):($22 + $23) with yerrorbars pt 9 ps 1.4 lc rgb colour(k) notitle, \
     keyentry with points pt 7 ps 1.0 lc 'black' title 'first transition', \
     keyentry with points pt 9 ps 1.4 lc 'black' title 'second transition', \
     keyentry with lines dt 2 lw 2 lc 'black' title (found ? sprintf('emerging X_S^* = %.3f', xs_star) : '')
)";
}

std::string figs4_gp() {
  return R"(# Fig. S4: the measured phi_J against X_S for every size ratio, with Furnas' 2D limits.
width = 1100; height = 800
load 'common.gp'
load 'values.gp'
set output 'figS4_furnas' . ext
set title sprintf('Furnas 2D limits (φ_{mono} = %.4f) against the data', phi_mono)
set xlabel 'X_S'
set ylabel 'φ_J'
set xrange [-0.02:1.02]
set yrange [phi_lo - 0.01:furnas_hi + 0.01]
# The two crossings are named in the key, not beside their lines, where the points are.
set arrow 1 from furnas_xs, graph 0 to furnas_xs, graph 1 nohead dt 3 lw 1.5 lc 'black'
if (found) {
  set arrow 2 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 1.5 lc 'red'
}
set key below horizontal maxcols 4 box
plot 'furnas.dat' using 1:4 with lines lw 2.5 lc 'black' title 'Furnas model', \
     'furnas.dat' using 1:2 with lines dt 3 lw 1.2 lc 'gray40' title 'φ_{mono}/(1 - X_S)', \
     'furnas.dat' using 1:3 with lines dt 4 lw 1.2 lc 'gray40' title 'φ_{mono}/(φ_{mono} + (1 - φ_{mono}) X_S)', \
     for [k=0:n_delta-1] 'points.dat' index k using 2:12:13 with yerrorbars pt 7 ps 1.0 lc rgb colour(k) title delta_title(k), \
     for [k=0:n_delta-1] 'points.dat' index k using 2:14:15 with yerrorbars pt 9 ps 1.4 lc rgb colour(k) notitle, \
     keyentry with points pt 7 ps 1.0 lc 'black' title 'first transition', \
     keyentry with points pt 9 ps 1.4 lc 'black' title 'second transition', \
     keyentry with lines dt 3 lw 1.5 lc 'black' title sprintf('Furnas crossing X_S^* = %.4f', furnas_xs), \
     keyentry with lines dt 2 lw 1.5 lc 'red' title (found ? sprintf('emerging X_S^* = %.3f', xs_star) : '')
)";
}

} // namespace

std::vector<DiagramFigure> figures(const std::string& backbone, FigureFormat format,
                                   int dimension) {
  std::vector<DiagramFigure> out = {
      {"fig1a_surface.gp", picture_name("fig1a_surface", format), "Fig. 1a: the phi_J surface",
       "The interpolated phi_J1 over (X_S, delta) with the measured grid averages: black "
       "circles the first transition, red triangles the second (runs that found one)."},
      {"fig1c_map.gp", picture_name("fig1c_map", format), "Fig. 1c: contour map",
       "Colour map and contours of the interpolated phi_J1; circles: measured first "
       "transitions; red triangles: grid points where most realisations found a second "
       "transition; red dash-dotted: lines of constant N_S/N_L (labelled with the ratio); "
       "black dashed, to a circled point: the emerging point; magenta crosses and diamond: the "
       "local minima outside the two-transition region and the maximum."},
      {"fig1b_phi_vs_xs.gp", picture_name("fig1b_phi_vs_xs", format), "Fig. 1b: phi_J against X_S",
       "For each size ratio (one colour each, named in the key), the interpolated "
       "first-transition line (solid), the "
       "measured first (circles) and second (triangles, dashed) transitions with standard "
       "deviations over realisations; dashed vertical: X_S* of the emerging point."},
      {"fig2_fractions.gp", picture_name("fig2_fractions", format), "Fig. 2: backbone fractions",
       "Interpolated fractions of large (a) and small (b) disks in the " + backbone +
           " at the first transition, and (c) the residual n_S2 - n_S1 at the second as one "
           "flat cell per grid point, not interpolated (averaged over the realisations, 0 for "
           "a run with one transition; red triangles: a majority found two); dashed, to a circled "
           "point: the emerging point."},
      {"figS3_overlap.gp", picture_name("figS3_overlap", format), "Fig. S3: mean overlap",
       "<alpha> at the first (circles) and second (triangles) transitions against X_S, "
       "one colour per delta, standard deviations over realisations (a lower bar is held at "
       "a tenth of the mean on the log scale); dashed: X_S*."},
      {"figS4_furnas.gp", picture_name("figS4_furnas", format), "Fig. S4: Furnas limits",
       "Measured phi_J of both transitions for every size ratio (one colour each) against "
       "Furnas' 2D model "
       "(black: the large-disk limit below the crossing, the mixed limit above; grey: each "
       "limit continued); dotted: the Furnas crossing, red dashed: the emerging X_S*."},
  };
  for (DiagramFigure& f : out) {
    f.title = in_dimension(f.title, dimension);
    f.caption = in_dimension(f.caption, dimension);
  }
  return out;
}

std::map<std::string, std::string> figure_files(const DiagramInput& input, const DiagramAnalysis& a,
                                                FigureFormat format) {
  std::string iso_labels;
  std::vector<std::pair<double, double>> iso_label_at;
  const std::string iso = iso_dat(a, iso_labels, iso_label_at);
  std::map<std::string, std::string> files = {
      {"points.dat", points_dat(input, a)},
      {"surface.dat", surface_dat(a)},
      {"slices.dat", slices_dat(a)},
      {"cells.dat", cells_dat(a)},
      {"iso.dat", iso},
      {"furnas.dat", furnas_dat(a)},
      {"features.dat", features_dat(a)},
      {"emerging.dat", emerging_dat(a, a.emerging)},
      {"values.gp", values_gp(a, iso_label_at)},
      {"common.gp", common_gp(format)},
      {"fig1a_surface.gp", fig1a_gp()},
      {"fig1c_map.gp", fig1c_gp()},
      {"fig1b_phi_vs_xs.gp", fig1b_gp()},
      {"fig2_fractions.gp", in_dimension(fig2_gp(input.backbone), a.grid.dimension)},
      {"figS3_overlap.gp", in_dimension(figs3_gp(), a.grid.dimension)},
      {"figS4_furnas.gp", in_dimension(figs4_gp(), a.grid.dimension)},
  };
  files["iso_labels.dat"] = iso_labels;
  return files;
}

} // namespace bijam::diagram
