#include "compare/diagram_report.hpp"

#include "compare/report_folder.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace bijam {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The first line of every report, so that a later run knows the folder is one it may replace.
constexpr const char* report_marker = "<!-- bijam diagram report -->";
// N_S / N_L of the iso-lines drawn on the map (the paper's Fig. 1c draws a few such).
constexpr double iso_ratios[] = {0.5, 1.0, 2.0, 5.0, 10.0, 20.0};

// A number in a data file; gnuplot reads "NaN" as missing (set datafile missing).
std::string dat(double x) {
  return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("NaN");
}

// A number for people: a dash where absent, never "nan".
std::string cell(double x, int digits = 4) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, digits) : std::string("–");
}

std::string plus_minus(double x, double err, int digits = 4) {
  return std::isfinite(x) ? fmt::format("{:.{}f} ± {:.{}f}", x, digits, err, digits)
                          : std::string("–");
}

double mean_or_nan(const PointAverage::Stat& s) {
  return s.count ? s.mean : nan;
}

double std_or_nan(const PointAverage::Stat& s) {
  return s.count ? s.std : nan;
}

double ns_over_nl(double xs, double delta) {
  return xs < 1.0 ? xs / ((1.0 - xs) * delta * delta) : nan;
}

// --- the analysis -------------------------------------------------------------------

struct Analysis {
  DiagramGrid grid;
  Interpolation interpolation = Interpolation::Bicubic;
  std::string fallback;
  std::vector<std::size_t> filled_phi; // nodes with no phi_J1, filled for the surface
  std::vector<std::size_t> filled_fractions;
  GridValues phi, n_l1, n_s1, dn_s;        // on the fine lattice, in grid coordinates
  std::vector<std::vector<double>> slices; // per delta: phi_J1 along the composition axis
  std::vector<double> slice_c;
  EmergingPoint emerging;
  std::vector<char> in_region; // per lattice point
  std::vector<Extremum> minima;
  std::vector<std::vector<Extremum>> minima_per_delta;
  Extremum maximum;
  MonodisperseReference mono;
  double phi_mono = 0.0;
  bool phi_mono_given = false;
  double furnas_xs = 0.0;
  // The plotted rectangle in (X_S, delta) and phi_J's range over data and surface.
  double xs_lo = 0, xs_hi = 1, delta_lo = 0, delta_hi = 1, phi_lo = 0, phi_hi = 1;
  double surf_lo = 0, surf_hi = 1; // the interpolated phi_J1 alone: the maps' colour range
};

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

Analysis analyse(const DiagramInput& in, const DiagramOptions& opt) {
  Analysis a;
  a.grid = arrange_grid(in.points, in.axis);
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
  const Surface dns = surface_of(
      g,
      [](const PointAverage& p) {
        if (p.runs == 0)
          return nan;
        return p.dn_s.count
                   ? p.dn_s.mean * static_cast<double>(p.dn_s.count) / static_cast<double>(p.runs)
                   : 0.0;
      },
      nullptr);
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

// --- data files -----------------------------------------------------------------------

std::string points_dat(const DiagramInput& in, const Analysis& a) {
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
          dat(ns_over_nl(xs, d)), p->runs, p->failed, p->two, majority_two(*p) ? 1 : 0,
          static_cast<int>(region[i * g.composition.size() + j]), dat(mean_or_nan(p->phi_j1)),
          dat(std_or_nan(p->phi_j1)), dat(mean_or_nan(p->phi_j2)), dat(std_or_nan(p->phi_j2)),
          dat(mean_or_nan(p->n_l1)), dat(mean_or_nan(p->n_s1)), dat(mean_or_nan(p->n_s2)),
          dat(mean_or_nan(p->dn_s)), dat(mean_or_nan(p->alpha1)), dat(std_or_nan(p->alpha1)),
          dat(mean_or_nan(p->alpha2)), dat(std_or_nan(p->alpha2)));
    }
  }
  return s;
}

std::string surface_dat(const Analysis& a) {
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

std::string slices_dat(const Analysis& a) {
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

std::string iso_dat(const Analysis& a, std::string& labels) {
  std::string s = "# bijam diagram: lines of constant N_S/N_L, X_S = r delta^2 / (1 + r "
                  "delta^2)\n# (one block per ratio r)\n# columns: 1 r  2 delta  3 X_S\n";
  labels = "# bijam diagram: where each N_S/N_L line leaves the plotted rectangle\n"
           "# columns: 1 X_S  2 delta  3 label\n";
  bool first = true;
  for (double r : iso_ratios) {
    const auto xs_of = [r](double d) { return r * d * d / (1.0 + r * d * d); };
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
      d = std::sqrt(a.xs_hi / (r * (1.0 - a.xs_hi)));
    const double x = std::min(xs_of(d), a.xs_hi - inset_x);
    labels += fmt::format("{} {} \"{:g}\"\n", dat(x), dat(d), r);
  }
  return s;
}

std::string furnas_dat(const Analysis& a) {
  std::string s = fmt::format(
      "# bijam diagram: Furnas' 2D limits for delta -> 0 with phi_mono = {:.6f}\n"
      "# large: phi_mono/(1 - X_S) (shown while below 1); small: phi_mono/(phi_mono + (1 -\n"
      "# phi_mono) X_S); model: the large limit below their crossing X_S* = {:.6f}, the "
      "small one above\n# columns: 1 X_S  2 large  3 small  4 model\n",
      a.phi_mono, a.furnas_xs);
  for (int k = 0; k <= 400; ++k) {
    const double x = k / 400.0;
    const double large = x < 1.0 ? furnas_large_limit(x, a.phi_mono) : nan;
    const double small = furnas_small_limit(x, a.phi_mono);
    s += fmt::format("{} {} {} {}\n", dat(x), dat(large <= 1.0 ? large : nan), dat(small),
                     dat(x < a.furnas_xs ? large : small));
  }
  return s;
}

std::string features_dat(const Analysis& a) {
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

std::string values_gp(const Analysis& a) {
  const EmergingPoint& e = a.emerging;
  double y_hi = a.phi_hi;
  // The Furnas model peaks at its crossing; the figure should show the peak.
  y_hi = std::max(y_hi, furnas_large_limit(a.furnas_xs, a.phi_mono));
  return fmt::format("# The numbers the figure scripts use, written by bijam diagram.\n"
                     "found = {}            # 1 when there is a second-transition region\n"
                     "xs_star = {}\nxs_star_err = {}\ndelta_star = {}\ndelta_star_err = {}\n"
                     "xs_lo = {}\nxs_hi = {}\ndelta_lo = {}\ndelta_hi = {}\n"
                     "phi_lo = {}\nphi_hi = {}\nsurf_lo = {}\nsurf_hi = {}\nfurnas_hi = {}\n"
                     "phi_mono = {}\nfurnas_xs = {}\nn_delta = {}\n",
                     e.found ? 1 : 0, dat(e.found ? e.xs : 0.0), dat(e.found ? e.xs_error : 0.0),
                     dat(e.found ? e.delta : 0.0), dat(e.found ? e.delta_error : 0.0), dat(a.xs_lo),
                     dat(a.xs_hi), dat(a.delta_lo), dat(a.delta_hi), dat(a.phi_lo), dat(a.phi_hi),
                     dat(a.surf_lo), dat(a.surf_hi), dat(y_hi), dat(a.phi_mono), dat(a.furnas_xs),
                     a.grid.delta.size());
}

// --- gnuplot scripts ------------------------------------------------------------------

const char* common_gp =
    R"(# Shared by the figure scripts: the terminal and the palette. A script sets width
# and height, then loads this file and values.gp.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo enhanced size width, height font "Sans,12"
} else {
  set terminal png enhanced size width, height
}
set datafile missing "NaN"
set palette defined (0 '#30123b', 1 '#4686fb', 2 '#1be5b5', 3 '#a4fc3c', 4 '#fbb938', \
                     5 '#e4460a', 6 '#7a0403')
set grid front lc rgb '#80808080'
)";

// A map of one column of surface.dat over (X_S, delta), with the emerging point dashed.
// Used by the phi_J map and the three fraction panels.
const char* map_setup = R"(set view map
set xlabel 'X_S'
set ylabel '{/Symbol d}'
set xrange [xs_lo:xs_hi]
set yrange [delta_lo:delta_hi]
unset grid
)";

std::string fig1c_gp() {
  return std::string("# Fig. 1c: phi_J1 over (X_S, delta) with contours, the measured points,\n"
                     "# lines of constant N_S/N_L and the emerging point.\n"
                     "width = 1100; height = 850\nload 'common.gp'\nload 'values.gp'\n"
                     "set output 'fig1c_map.png'\n") +
         map_setup + R"(set zrange [surf_lo:surf_hi]
set cbrange [surf_lo:surf_hi]
set cblabel '{/Symbol f}_{J1} (interpolated)'
set title 'Jamming diagram: {/Symbol f}_{J1} over (X_S, {/Symbol d})'
# Contour lines into a datablock, then drawn over the colour map.
set contour base
set cntrparam levels auto 12
unset surface
set table $contours
splot 'surface.dat' using 2:1:4 with lines notitle
unset table
unset contour
set surface
if (found) {
  set arrow 1 from xs_lo, delta_star to xs_star, delta_star nohead dt 2 lw 2.5 lc 'black' front
  set arrow 2 from xs_star, delta_lo to xs_star, delta_star nohead dt 2 lw 2.5 lc 'black' front
  set label 1 sprintf('emerging point (%.3f, %.3f)', xs_star, delta_star) at xs_star, delta_star right offset -1, -1 front
}
set bmargin 7
set style textbox opaque noborder
set key at screen 0.45, 0.06 center center horizontal maxrows 2 box opaque samplen 2.5
splot 'surface.dat' using 2:1:4 with pm3d notitle, \
      $contours using 1:2:(surf_lo) with lines lc 'black' lw 0.7 notitle, \
      $contours using 1:2:(surf_lo):(sprintf('%.3f', $3)) every 60::30 with labels font ',8' notitle, \
      'iso.dat' using 3:2:(surf_lo) with lines dt 4 lw 1.8 lc 'red' title 'N_S/N_L = const', \
      'iso_labels.dat' using 1:2:(surf_lo):3 with labels boxed tc 'red' font ',9' notitle, \
      'points.dat' using 2:1:(surf_lo) with points pt 6 ps 1.4 lw 1.5 lc 'black' title 'first transition', \
      'points.dat' using 2:1:($10 > 0 ? surf_lo : NaN) with points pt 9 ps 1.6 lc 'red' title 'second (most runs)', \
      'features.dat' using ((strcol(1) eq 'minimum') ? $3 : NaN):2:(surf_lo) with points pt 2 ps 3 lw 3 lc rgb '#ff00ff' title 'minima', \
      'features.dat' using ((strcol(1) eq 'maximum') ? $3 : NaN):2:(surf_lo) with points pt 12 ps 3 lw 3 lc rgb '#ff00ff' title 'maximum'
)";
}

std::string fig1a_gp() {
  return R"(# Fig. 1a: the phi_J1 surface over (X_S, delta) with the measured points of both transitions.
width = 1100; height = 850
load 'common.gp'
load 'values.gp'
set output 'fig1a_surface.png'
set title 'Jamming diagram: interpolated {/Symbol f}_{J1} and measured points'
set xlabel 'X_S'
set ylabel '{/Symbol d}'
set zlabel '{/Symbol f}_J' rotate by 90
set xrange [xs_lo:xs_hi]
set yrange [delta_lo:delta_hi]
set zrange [phi_lo:phi_hi]
set cbrange [surf_lo:surf_hi]
set cblabel '{/Symbol f}_{J1}'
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
width = 1100; height = 800
load 'common.gp'
load 'values.gp'
set output 'fig1b_phi_vs_xs.png'
set title '{/Symbol f}_J against X_S per size ratio (colour: {/Symbol d})'
set xlabel 'X_S'
set ylabel '{/Symbol f}_J'
set xrange [xs_lo:xs_hi]
set yrange [phi_lo - 0.005:phi_hi + 0.005]
set cbrange [delta_lo:delta_hi]
set cblabel '{/Symbol d}'
if (found) {
  set arrow 1 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 2 lc 'black'
  set label 1 sprintf('X_S^* = %.3f', xs_star) at xs_star, graph 0.96 right offset -0.5, 0
}
set key below horizontal box
plot 'slices.dat' using 2:4:1 with lines lw 1.5 lc palette notitle, \
     'points.dat' using 2:12:13:1 with yerrorbars pt 7 ps 1.0 lc palette title 'first transition', \
     'points.dat' using 2:14:1 with lines dt 2 lw 1.5 lc palette notitle, \
     'points.dat' using 2:14:15:1 with yerrorbars pt 9 ps 1.4 lc palette title 'second transition'
)";
}

std::string fig2_gp() {
  return std::string(
             "# Fig. 2: fractions of the disks in the backbone (Z >= 4) over (X_S, delta):\n"
             "# n_L1 and n_S1 at the first transition, n_S2 - n_S1 at the second.\n"
             "width = 1800; height = 600\nload 'common.gp'\nload 'values.gp'\n"
             "set output 'fig2_fractions.png'\n") +
         map_setup + R"(set size ratio 1
if (found) {
  set arrow 1 from xs_lo, delta_star to xs_star, delta_star nohead dt 2 lw 2.5 lc 'white' front
  set arrow 2 from xs_star, delta_lo to xs_star, delta_star nohead dt 2 lw 2.5 lc 'white' front
}
set multiplot layout 1, 3
set cbrange [0:1]
set title '(a) n_{L1}: large disks in the backbone at the first transition'
splot 'surface.dat' using 2:1:5 with pm3d notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle
set title '(b) n_{S1}: small disks in the backbone at the first transition'
splot 'surface.dat' using 2:1:6 with pm3d notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle
set title '(c) n_{S2} - n_{S1} (0 where one transition)'
set cbrange [0:*]
splot 'surface.dat' using 2:1:7 with pm3d notitle, \
      'points.dat' using 2:1:(0) with points pt 6 ps 0.8 lc 'black' notitle
unset multiplot
)";
}

std::string figs3_gp() {
  return R"(# Fig. S3: the mean overlap <alpha> (in large-disk diameters) at the first and second
# transitions against X_S, standard deviations over realisations.
width = 1100; height = 800
load 'common.gp'
load 'values.gp'
set output 'figS3_overlap.png'
set title 'Mean overlap at the transitions (colour: {/Symbol d})'
set xlabel 'X_S'
set ylabel '<{/Symbol a}> / d_L'
set logscale y
set format y '10^{%L}'
set xrange [xs_lo:xs_hi]
set cbrange [delta_lo:delta_hi]
set cblabel '{/Symbol d}'
if (found) {
  set arrow 1 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 2 lc 'black'
}
# On the log scale a lower bar is held at a tenth of the mean.
lower(m, s) = (m - s > 0.1 * m) ? m - s : 0.1 * m
set key below horizontal box
plot 'points.dat' using 2:($20 > 0 ? $20 : NaN):(lower($20, $21)):($20 + $21):1 with yerrorbars pt 7 ps 1.0 lc palette title 'first transition', \
     'points.dat' using 2:($22 > 0 ? $22 : NaN):(lower($22, $23)):($22 + $23):1 with yerrorbars pt 9 ps 1.4 lc palette title 'second transition'
)";
}

std::string figs4_gp() {
  return R"(# Fig. S4: the measured phi_J against X_S for every size ratio, with Furnas' 2D limits.
width = 1100; height = 800
load 'common.gp'
load 'values.gp'
set output 'figS4_furnas.png'
set title sprintf('Furnas 2D limits ({/Symbol f}_{mono} = %.4f) against the data (colour: {/Symbol d})', phi_mono)
set xlabel 'X_S'
set ylabel '{/Symbol f}_J'
set xrange [0:1]
set yrange [phi_lo - 0.01:furnas_hi + 0.01]
set cbrange [delta_lo:delta_hi]
set cblabel '{/Symbol d}'
set arrow 1 from furnas_xs, graph 0 to furnas_xs, graph 1 nohead dt 3 lw 1.5 lc 'black'
set label 1 sprintf('Furnas X_S^* = %.4f', furnas_xs) at furnas_xs, graph 0.05 offset 0.5, 0
if (found) {
  set arrow 2 from xs_star, graph 0 to xs_star, graph 1 nohead dt 2 lw 1.5 lc 'red'
  set label 2 sprintf('emerging X_S^* = %.3f', xs_star) at xs_star, graph 0.10 offset 0.5, 0 tc 'red'
}
set key below horizontal maxrows 2 box
plot 'furnas.dat' using 1:4 with lines lw 2.5 lc 'black' title 'Furnas model', \
     'furnas.dat' using 1:2 with lines dt 3 lw 1.2 lc 'gray40' title '{/Symbol f}_{mono}/(1 - X_S)', \
     'furnas.dat' using 1:3 with lines dt 4 lw 1.2 lc 'gray40' title '{/Symbol f}_{mono}/({/Symbol f}_{mono} + (1 - {/Symbol f}_{mono}) X_S)', \
     'points.dat' using 2:12:13:1 with yerrorbars pt 7 ps 1.0 lc palette title 'first transition', \
     'points.dat' using 2:14:15:1 with yerrorbars pt 9 ps 1.4 lc palette title 'second transition'
)";
}

struct Figure {
  std::string script, png, title, caption;
};

std::vector<Figure> figures() {
  return {
      {"fig1a_surface.gp", "fig1a_surface.png", "Fig. 1a: the phi_J surface",
       "The interpolated phi_J1 over (X_S, delta) with the measured grid averages: black "
       "circles the first transition, red triangles the second (runs that found one)."},
      {"fig1c_map.gp", "fig1c_map.png", "Fig. 1c: contour map",
       "Colour map and contours of the interpolated phi_J1; black circles: measured first "
       "transitions; red triangles: grid points where most realisations found a second "
       "transition; red dash-dotted: lines of constant N_S/N_L (labelled with the ratio); "
       "black dashed: the emerging point; magenta crosses and diamond: the local minima "
       "outside the two-transition region and the maximum."},
      {"fig1b_phi_vs_xs.gp", "fig1b_phi_vs_xs.png", "Fig. 1b: phi_J against X_S",
       "For each size ratio (colour), the interpolated first-transition line (solid), the "
       "measured first (circles) and second (triangles, dashed) transitions with standard "
       "deviations over realisations; dashed vertical: X_S* of the emerging point."},
      {"fig2_fractions.gp", "fig2_fractions.png", "Fig. 2: backbone fractions",
       "Interpolated fractions of large (a) and small (b) disks with Z >= 4 at the first "
       "transition, and (c) the residual n_S2 - n_S1 at the second (0 where a run found one "
       "transition); white dashed: the emerging point."},
      {"figS3_overlap.gp", "figS3_overlap.png", "Fig. S3: mean overlap",
       "<alpha> at the first (circles) and second (triangles) transitions against X_S, "
       "coloured by delta, standard deviations over realisations (a lower bar is held at "
       "a tenth of the mean on the log scale); dashed: X_S*."},
      {"figS4_furnas.gp", "figS4_furnas.png", "Fig. S4: Furnas limits",
       "Measured phi_J of both transitions for every size ratio against Furnas' 2D model "
       "(black: the large-disk limit below the crossing, the mixed limit above; grey: each "
       "limit continued); dotted: the Furnas crossing, red dashed: the emerging X_S*."},
  };
}

// --- running gnuplot --------------------------------------------------------------------

struct ProgramRun {
  int status = -1; // exit status, -1 when it did not exit normally
  bool started = true;
  std::string output; // stdout and stderr together
};

// Runs argv in dir with stdout and stderr in a log file, without a shell, so a path
// with spaces or quotes in it needs no quoting.
ProgramRun run_program(const std::vector<std::string>& argv, const fs::path& dir) {
  const fs::path log = dir / ".gnuplot.log";
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int ready[2];
  if (::pipe(ready) != 0)
    throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
  ::fcntl(ready[1], F_SETFD, FD_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
  if (pid == 0) {
    ::close(ready[0]);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0 && ::chdir(dir.c_str()) == 0) {
      const int null = ::open("/dev/null", O_RDONLY);
      if (null >= 0)
        ::dup2(null, 0);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::execvp(args[0], args.data());
    }
    // Tell the parent the program never started (the pipe closes on a successful exec).
    const char failed = 1;
    [[maybe_unused]] const auto n = ::write(ready[1], &failed, 1);
    ::_exit(127);
  }
  ::close(ready[1]);
  char byte = 0;
  const bool exec_failed = ::read(ready[0], &byte, 1) == 1;
  ::close(ready[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProgramRun r;
  r.started = !exec_failed;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  std::error_code ec;
  fs::remove(log, ec);
  return r;
}

std::string first_lines(const std::string& text, std::size_t n) {
  std::stringstream in(text);
  std::string line, out;
  while (n > 0 && std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos)
      continue;
    out += (out.empty() ? "" : " | ") + line;
    --n;
  }
  return out;
}

std::string check_gnuplot(const std::string& gnuplot, const fs::path& dir) {
  const ProgramRun r = run_program({gnuplot, "--version"}, dir);
  if (!r.started)
    throw InputError(fmt::format("gnuplot ('{}') is not installed or cannot be run; the "
                                 "figures need it (Debian: apt-get install gnuplot-nox), or "
                                 "give its path with --gnuplot",
                                 gnuplot));
  if (r.status != 0)
    throw InputError(fmt::format("'{} --version' failed (exit status {}): {}", gnuplot, r.status,
                                 first_lines(r.output, 2)));
  return first_lines(r.output, 1);
}

void render(const std::string& gnuplot, const fs::path& dir, const Figure& f) {
  const ProgramRun r = run_program({gnuplot, f.script}, dir);
  if (!r.started || r.status != 0)
    throw InputError(fmt::format("gnuplot failed on {} (exit status {}): {}", f.script, r.status,
                                 first_lines(r.output, 3)));
  const fs::path png = dir / f.png;
  std::error_code ec;
  if (!fs::exists(png) || fs::file_size(png, ec) == 0)
    throw InputError(fmt::format("gnuplot ran {} but wrote no {}: {}", f.script, f.png,
                                 first_lines(r.output, 3)));
}

// --- report.md ----------------------------------------------------------------------

std::string node_list(const DiagramGrid& g, const std::vector<std::size_t>& nodes,
                      std::size_t limit = 12) {
  std::string s;
  const std::size_t nc = g.composition.size();
  for (std::size_t k = 0; k < nodes.size() && k < limit; ++k) {
    const double d = g.delta[nodes[k] / nc], c = g.composition[nodes[k] % nc];
    s += fmt::format("{}(delta = {:.4g}, X_S = {:.4g})", k ? ", " : "", d, g.xs(d, c));
  }
  if (nodes.size() > limit)
    s += fmt::format(" and {} more", nodes.size() - limit);
  return s;
}

std::string emerging_text(const Analysis& a) {
  const EmergingPoint& e = a.emerging;
  if (!e.found)
    return "No emerging point: no grid point found two transitions in a majority of its "
           "realisations, so the diagram has one transition everywhere it was measured.";
  std::string s =
      fmt::format("**Emerging point: (X_S*, delta*) = ({:.4f} ± {:.4f}, {:.4f} ± {:.4f})**, f_n* = "
                  "{:.4f} ± {:.4f}.\n\n",
                  e.xs, e.xs_error, e.delta, e.delta_error, e.fn, e.fn_error);
  s += fmt::format(
      "The second-transition region is the largest connected set of grid points at which "
      "most realisations found two transitions ({} point(s)); X_S* and delta* are its "
      "largest composition and size ratio, and the uncertainty is half the grid spacing to "
      "the next value up, where the boundary lies.",
      e.region.size());
  if (e.xs_at_edge)
    s += " The region reaches the largest composition of the grid, so X_S* is only a lower "
         "bound.";
  if (e.delta_at_edge)
    s += " The region reaches the largest size ratio of the grid, so delta* is only a lower "
         "bound.";
  s += "\n\nLargest X_S in the region at each size ratio: ";
  bool first = true;
  for (std::size_t i = 0; i < a.grid.delta.size(); ++i)
    if (std::isfinite(e.boundary_xs[i])) {
      s += fmt::format("{}delta = {:.4g}: {:.4g}", first ? "" : "; ", a.grid.delta[i],
                       e.boundary_xs[i]);
      first = false;
    }
  s += ".\n";
  if (!e.outliers.empty())
    s += fmt::format("\nOutside the region, isolated grid points where most realisations "
                     "also found two transitions (not counted): {}.\n",
                     node_list(a.grid, e.outliers));
  return s;
}

std::string extremum_row(const DiagramGrid& g, const Extremum& m) {
  return fmt::format("| {:.4f} | {:.4f} | {:.4f} | {:.5f} | {} |\n", m.x, g.xs(m.x, m.y),
                     g.fn(m.x, m.y), m.value, extremum_place_name(m.place));
}

std::string report_md(const DiagramInput& in, const DiagramOptions& opt, const Analysis& a,
                      const std::string& gnuplot_version) {
  const DiagramGrid& g = a.grid;
  const PointAverage* any = nullptr;
  std::size_t runs = 0, failed = 0;
  for (const PointAverage& p : g.points) {
    if (!any || (any->runs == 0 && p.runs > 0))
      any = &p;
    runs += p.runs;
    failed += p.failed;
  }
  std::size_t present = 0;
  for (long k : g.node)
    present += k >= 0;

  std::string s = std::string(report_marker) + "\n";
  s += fmt::format("# Jamming diagram of {}\n\n", fs::path(in.source).filename().string());
  s += fmt::format("Written by bijam {} (`bijam diagram`) from `{}`: {} backend, {} contact, "
                   "N = {}, {} size ratios x {} compositions ({} grid points, {} runs "
                   "finished, {} failed).\n\n",
                   version, in.source, any->backend, any->contact.empty() ? "?" : any->contact,
                   any->n, g.delta.size(), g.composition.size(), present, runs, failed);

  s += "## Findings\n\n";
  s += "### Emerging point of the second transition\n\n" + emerging_text(a) + "\n";

  s += "### Minima and maximum of phi_J1\n\n";
  s += fmt::format("On the {} interpolant of the grid averages, sampled on a {} x {} lattice "
                   "over the measured rectangle.",
                   interpolation_name(a.interpolation), a.phi.x.size(), a.phi.y.size());
  if (!a.fallback.empty())
    s += " Note: " + a.fallback + ".";
  if (!a.filled_phi.empty())
    s += fmt::format(" {} grid point(s) had no phi_J1 and were filled harmonically from their "
                     "neighbours before interpolating: {}.",
                     a.filled_phi.size(), node_list(g, a.filled_phi));
  s += "\n\n";
  s += fmt::format("Local minima outside the two-transition region ({} found; minima on the "
                   "grid's or the region's edge are constrained ones: the surface still falls "
                   "towards that edge):\n\n",
                   a.minima.size());
  s += "| delta | X_S | f_n | phi_J1 | where |\n| --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k < a.minima.size() && k < 12; ++k)
    s += extremum_row(g, a.minima[k]);
  if (a.minima.size() > 12)
    s += fmt::format("\n({} shallower minima not listed; all are in features.dat.)\n",
                     a.minima.size() - 12);
  s += "\nGlobal maximum of the interpolated surface:\n\n";
  s += "| delta | X_S | f_n | phi_J1 | where |\n| --- | --- | --- | --- | --- |\n";
  s += extremum_row(g, a.maximum);
  s += "\nMinima of the interpolated phi_J1 along X_S at each measured size ratio (Fig. 1b; "
       "an end of the range is marked):\n\n";
  s += "| delta | minima at X_S (phi_J1) |\n| --- | --- |\n";
  for (std::size_t i = 0; i < g.delta.size(); ++i) {
    std::string list;
    for (const Extremum& m : a.minima_per_delta[i])
      list += fmt::format("{}{:.4f} ({:.5f}){}", list.empty() ? "" : ", ", g.xs(m.x, m.y), m.value,
                          m.place == ExtremumPlace::GridEdge ? " [end]" : "");
    s += fmt::format("| {:.4g} | {} |\n", g.delta[i], list);
  }
  s += "\n";

  s += "### Furnas' 2D limits\n\n";
  if (a.phi_mono_given)
    s += fmt::format("phi_mono = {:.5f}, given with --phi-mono (the data's monodisperse "
                     "value, from {}, is {:.5f}).",
                     a.phi_mono, a.mono.source, a.mono.phi);
  else
    s += fmt::format("phi_mono = {:.5f} ± {:.5f}, the mean phi_J1 over {} point(s): {}.",
                     a.phi_mono, a.mono.std, a.mono.points, a.mono.source);
  s += fmt::format(" The limits phi_mono/(1 - X_S) and phi_mono/(phi_mono + (1 - phi_mono) "
                   "X_S) cross at **X_S* = (1 - phi_mono)/(2 - phi_mono) = {:.4f}**, where "
                   "the model peaks at phi_J = {:.4f}.",
                   a.furnas_xs, furnas_large_limit(a.furnas_xs, a.phi_mono));
  if (a.emerging.found)
    s += fmt::format(" The emerging point of the data is at X_S* = {:.4f} ± {:.4f}, {:+.4f} "
                     "from the Furnas crossing.",
                     a.emerging.xs, a.emerging.xs_error, a.emerging.xs - a.furnas_xs);
  s += "\n\n";

  s += "For comparison, the paper (Petit & Sperl, DEM with Hertz contacts, N = 5000, three "
       "realisations) finds the emerging point near (X_S*, delta*) = (0.21, 0.25), minima of "
       "phi_J near (delta, X_S) = (0.8, 0.4) and (0.35, 0.05), and phi_mono ~ 0.81, hence a "
       "Furnas crossing at 0.16.\n\n";
  s += "## Figures\n\n";
  for (const Figure& f : figures())
    s += fmt::format("### {}\n\n![{}]({})\n\n{} Script: `{}`.\n\n", f.title, f.title, f.png,
                     f.caption, f.script);

  s += "## phi_J against the number fraction f_n\n\n";
  s += "f_n = N_S / N, the composition of Koeze et al. 2016 and O'Hern et al. 2003, from "
       "X_S = f_n delta^2 / (1 - f_n + f_n delta^2). Means ± standard deviations over the "
       "finished realisations; phi_J2 over those that found a second transition.\n\n";
  s += "| delta | X_S | f_n | N_S/N_L | runs | two | phi_J1 | phi_J2 |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < g.delta.size(); ++i)
    for (std::size_t j = 0; j < g.composition.size(); ++j) {
      const PointAverage* p = g.at(i, j);
      if (!p)
        continue;
      const double d = g.delta[i], c = g.composition[j];
      s += fmt::format("| {:.4g} | {:.4f} | {:.4f} | {} | {} | {} | {} | {} |\n", d, g.xs(d, c),
                       g.fn(d, c), cell(ns_over_nl(g.xs(d, c), d), 3), p->runs, p->two,
                       plus_minus(mean_or_nan(p->phi_j1), p->phi_j1.std),
                       plus_minus(mean_or_nan(p->phi_j2), p->phi_j2.std));
    }
  s += "\n";

  s += "## Provenance\n\n";
  s += fmt::format("- sweep file: `{}` (written by bijam {}; shard: {}; {} rows for {} grid "
                   "tasks)\n",
                   in.source, in.sweep_version.empty() ? "?" : in.sweep_version, in.header.shard,
                   in.rows, in.header.grid_tasks);
  s += fmt::format("- grid file: `{}`, FNV-1a hash {}\n", in.header.grid_path, in.header.grid_hash);
  s += fmt::format("- backend: {}; contact: {}; N = {}\n", in.header.backend,
                   any->contact.empty() ? "?" : any->contact, any->n);
  s += fmt::format("- composition axis of the grid: {}\n",
                   g.axis == CompositionAxis::Xs ? "X_S" : "f_n");
  s += fmt::format("- this report: bijam {}, {} interpolation, {} x {} lattice, rendered with "
                   "{}\n\n",
                   version, interpolation_name(a.interpolation), opt.resolution, opt.resolution,
                   gnuplot_version);
  s += "The grid file as stored in the sweep:\n\n```toml\n" + in.header.grid_text;
  if (!in.header.grid_text.empty() && in.header.grid_text.back() != '\n')
    s += '\n';
  s += "```\n\n";

  s += "## Files\n\n"
       "- `points.dat`: grid averages, one block per size ratio; `surface.dat`: the "
       "interpolated surfaces on the lattice; `slices.dat`: phi_J1 along X_S per size ratio; "
       "`iso.dat`, `iso_labels.dat`: N_S/N_L lines; `furnas.dat`: the Furnas limits; "
       "`features.dat`: minima and maximum; `values.gp`: the numbers the scripts use.\n"
       "- Each `*.gp` renders the PNG of the same name: `cd` here and run `gnuplot "
       "fig1c_map.gp` after editing it (`common.gp` holds the terminal and palette).\n";
  return s;
}

// --- the folder ------------------------------------------------------------------------

bool is_previous_report(const fs::path& dir) {
  std::ifstream in(dir / "report.md");
  std::string line;
  return in && std::getline(in, line) && line == report_marker;
}

} // namespace

DiagramSummary write_diagram_report(const DiagramInput& input, const DiagramOptions& options) {
  if (options.output.empty())
    throw InputError("diagram: give the report's folder with -o");
  fs::path target = fs::absolute(options.output).lexically_normal();
  if (target.filename().empty())
    target = target.parent_path();
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target))
      throw InputError(fmt::format("{} exists and is not a folder", options.output));
    if (!fs::is_empty(target) && !is_previous_report(target))
      throw InputError(fmt::format("{} exists and is not a bijam diagram report; remove it or "
                                   "choose another folder",
                                   options.output));
  }

  const Analysis a = analyse(input, options);

  // Built in a hidden sibling folder and renamed into place, so a failed report leaves
  // any earlier one intact.
  DiagramSummary summary;
  publish_report_folder(target, [&](const fs::path& temp) {
    const std::string gnuplot_version = check_gnuplot(options.gnuplot, temp);

    std::string iso_labels;
    const std::map<std::string, std::string> files = {
        {"points.dat", points_dat(input, a)}, {"surface.dat", surface_dat(a)},
        {"slices.dat", slices_dat(a)},        {"iso.dat", iso_dat(a, iso_labels)},
        {"furnas.dat", furnas_dat(a)},        {"features.dat", features_dat(a)},
        {"values.gp", values_gp(a)},          {"common.gp", common_gp},
        {"fig1a_surface.gp", fig1a_gp()},     {"fig1c_map.gp", fig1c_gp()},
        {"fig1b_phi_vs_xs.gp", fig1b_gp()},   {"fig2_fractions.gp", fig2_gp()},
        {"figS3_overlap.gp", figs3_gp()},     {"figS4_furnas.gp", figs4_gp()},
    };
    for (const auto& [name, text] : files)
      write_report_file(temp / name, text);
    write_report_file(temp / "iso_labels.dat", iso_labels);
    for (const Figure& f : figures()) {
      render(options.gnuplot, temp, f);
      summary.figures.push_back(f.png);
    }
    write_report_file(temp / "report.md", report_md(input, options, a, gnuplot_version));
  });

  summary.folder = target.string();
  summary.interpolation = interpolation_name(a.interpolation);
  summary.emerging = a.emerging;
  const EmergingPoint& e = a.emerging;
  summary.lines.push_back(
      e.found
          ? fmt::format("emerging point: X_S* = {:.4f} +- {:.4f}, delta* = {:.4f} +- {:.4f}{}",
                        e.xs, e.xs_error, e.delta, e.delta_error,
                        e.xs_at_edge || e.delta_at_edge ? " (region reaches the grid's edge)" : "")
          : std::string("emerging point: none (no grid point has two transitions in most "
                        "realisations)"));
  if (!a.minima.empty())
    summary.lines.push_back(fmt::format(
        "lowest minimum of phi_J1 (one-transition region): {:.5f} at delta = {:.4f}, X_S = "
        "{:.4f}",
        a.minima.front().value, a.minima.front().x,
        a.grid.xs(a.minima.front().x, a.minima.front().y)));
  summary.lines.push_back(fmt::format("maximum of phi_J1: {:.5f} at delta = {:.4f}, X_S = {:.4f}",
                                      a.maximum.value, a.maximum.x,
                                      a.grid.xs(a.maximum.x, a.maximum.y)));
  summary.lines.push_back(
      fmt::format("Furnas crossing: X_S* = {:.4f} (phi_mono = {:.4f})", a.furnas_xs, a.phi_mono));
  if (!a.fallback.empty())
    summary.lines.push_back("note: " + a.fallback);
  return summary;
}

} // namespace bijam
