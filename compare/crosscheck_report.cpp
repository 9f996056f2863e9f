#include "compare/crosscheck_report.hpp"

#include "figures/dat_file.hpp"
#include "figures/figure_style.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "packing/dimension.hpp"
#include "packing/version.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace fs = std::filesystem;

namespace {

std::string mean_cell(const SeedStat& s) {
  if (s.count == 0)
    return "–";
  return s.count > 1 ? fmt::format("{:.5f} ± {:.5f}", s.mean, s.std)
                     : fmt::format("{:.5f}", s.mean);
}

std::string difference_cell(const Difference& d) {
  if (!d.present)
    return "–";
  return std::isfinite(d.error) ? fmt::format("{:+.5f} ± {:.5f}", d.value, d.error)
                                : fmt::format("{:+.5f}", d.value);
}

std::string counts_cell(const CrosscheckPoint& p) {
  if (p.count_mismatch == 0)
    return "agree";
  return p.paired ? fmt::format("**{} seed(s) differ**", p.count_mismatch)
                  : std::string("**majorities differ**");
}

std::string side_name(const CrosscheckSide& s) {
  return fs::path(s.source).filename().string();
}

// The side's label, led by what its packings are where they are not the disks of 2D.
std::string described(const CrosscheckSide& s) {
  return s.dimension == 2
             ? s.label
             : fmt::format("{}D {}, {}", s.dimension, particle_noun(s.dimension), s.label);
}

// Text inside a gnuplot single-quoted string: a quote is doubled.
std::string quoted_text(const std::string& s) {
  std::string out;
  for (char ch : s)
    out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out;
}

std::string summary_line(const CrosscheckSide& a, const CrosscheckSide& b, const Crosscheck& c) {
  std::string s;
  if (c.worst_j1 >= 0) {
    const CrosscheckPoint& w = c.points[static_cast<std::size_t>(c.worst_j1)];
    s = fmt::format("max |dphi_J1| = {:.5f} at delta = {:.4g}, X_S = {:.4g}; mean dphi_J1 "
                    "({} - {}) = {:+.5f}, mean |dphi_J1| = {:.5f}; {} of {} point(s) differ by "
                    "more than 2 sigma",
                    c.max_abs_j1, w.delta, w.xs_requested, side_name(a), side_name(b), c.mean_j1,
                    c.mean_abs_j1, c.significant_j1, c.compared_j1);
  } else {
    s = "no point has phi_J1 on both sides";
  }
  if (c.compared_j2)
    s += fmt::format("; phi_J2 at {} point(s): max |dphi_J2| = {:.5f}, mean {:+.5f}", c.compared_j2,
                     c.max_abs_j2, c.mean_j2);
  s += fmt::format("; transition counts differ at {} point(s)", c.mismatches);
  return s;
}

// --- the figure ---------------------------------------------------------------------------

std::string data_file(const Crosscheck& c) {
  std::vector<const CrosscheckPoint*> order;
  for (const CrosscheckPoint& p : c.points)
    order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const CrosscheckPoint* x, const CrosscheckPoint* y) {
    return x->delta != y->delta ? x->delta < y->delta : x->xs_requested < y->xs_requested;
  });
  std::string s =
      "# bijam compare: A - B at the common grid points, one block per size ratio\n"
      "# columns: 1 delta  2 X_S (requested)  3 f_n  4 N  5 runs_A  6 runs_B  7 two_A  8 two_B\n"
      "#   9 count_mismatch  10 dphi_J1  11 dphi_J1_err  12 dphi_J2  13 dphi_J2_err\n"
      "#   14 phi_J1_A  15 phi_J1_B  16 phi_J2_A  17 phi_J2_B  18 mark_J1  19 mark_J2\n"
      "#   20 dphi_J1_err_or_0  21 dphi_J2_err_or_0\n"
      "# NaN: absent. mark_*: where a count mismatch is circled (the difference, or 0).\n";
  for (std::size_t k = 0; k < order.size(); ++k) {
    const CrosscheckPoint& p = *order[k];
    if (k > 0 && p.delta != order[k - 1]->delta)
      s += "\n\n";
    auto value = [](const Difference& d) {
      return d.present ? d.value : std::numeric_limits<double>::quiet_NaN();
    };
    auto error = [](const Difference& d) {
      return d.present ? d.error : std::numeric_limits<double>::quiet_NaN();
    };
    auto error0 = [](const Difference& d) {
      return d.present && std::isfinite(d.error) ? d.error : 0.0;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool mark = p.count_mismatch > 0;
    s += fmt::format(
        "{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n", dat(p.delta),
        dat(p.xs_requested), dat(p.fn), p.n, p.a.runs, p.b.runs, p.a.two, p.b.two, p.count_mismatch,
        dat(value(p.j1)), dat(error(p.j1)), dat(value(p.j2)), dat(error(p.j2)),
        dat(p.a.j1.count ? p.a.j1.mean : nan), dat(p.b.j1.count ? p.b.j1.mean : nan),
        dat(p.a.j2.count ? p.a.j2.mean : nan), dat(p.b.j2.count ? p.b.j2.mean : nan),
        dat(mark ? (p.j1.present ? p.j1.value : 0.0) : nan),
        dat(mark ? (p.j2.present ? p.j2.value : 0.0) : nan), dat(error0(p.j1)), dat(error0(p.j2)));
  }
  return s;
}

Figure figure_of(const CrosscheckSide& a, const CrosscheckSide& b, const Crosscheck& c,
                 FigureFormat format) {
  double dlo = c.points.front().delta, dhi = dlo, xlo = c.points.front().xs_requested, xhi = xlo;
  for (const CrosscheckPoint& p : c.points) {
    dlo = std::min(dlo, p.delta);
    dhi = std::max(dhi, p.delta);
    xlo = std::min(xlo, p.xs_requested);
    xhi = std::max(xhi, p.xs_requested);
  }
  if (dhi - dlo < 1e-6) {
    dlo -= 0.01;
    dhi += 0.01;
  }
  const double pad = std::max(0.02, 0.05 * (xhi - xlo));
  const bool two = c.compared_j2 > 0;
  auto panel = [&](int k) {
    const int value = k == 1 ? 10 : 12, err = k == 1 ? 20 : 21, mark = k == 1 ? 18 : 19;
    return fmt::format(
        "set title 'Δφ_{{J{}}} = A - B'\n"
        "set ylabel 'Δφ_{{J{}}}'\n"
        "# The zero line (a curve, so autoscaling keeps it inside the padded range).\n"
        "plot 0 with lines lt -1 lw 1 notitle, \\\n"
        "     'crosscheck.dat' using 2:{}:1 with lines lw 1.2 lc palette notitle, \\\n"
        "     '' using 2:{}:{}:1 with yerrorbars pt 7 ps 1.1 lc palette title 'A - B (± error)', "
        "\\\n"
        "     '' using 2:{} with points pt 6 ps 3 lw 2 lc rgb '#d62728' title 'transition counts "
        "differ'\n",
        k, k, value, value, err, mark);
  };
  Figure f;
  f.data = data_file(c);
  const std::string picture = picture_name("delta_phi", format);
  f.script =
      fmt::format(
          "# A - B of phi_J at the common grid points against X_S, coloured by delta; written "
          "by\n# bijam compare. Restyle freely, then redraw with\n#   gnuplot delta_phi.gp\n"
          "# run in this folder.\n"
          "if (!exists(\"outfile\")) outfile = '{}'\n",
          picture) +
      terminal_lines(format, std::to_string(two ? 1400 : 800), "650") +
      // Viridis without its last yellow, which lines and points on white hardly show.
      sequential_palette(0.8) +
      fmt::format("set output outfile\n"
                  "set xlabel 'X_S'\n"
                  "set xrange [{}:{}]\n"
                  "set cbrange [{}:{}]\n"
                  "set cblabel 'δ'\n"
                  "set xzeroaxis lt -1 lw 1\n"

                  "set offsets 0, 0, graph 0.06, graph 0.06\n"
                  "set grid lc rgb '#d0d0d0'\n"
                  "set key below horizontal box\n"
                  "set multiplot layout 1,{} title 'A = {} ({}), B = {} ({})' noenhanced\n"
                  "{}{}"
                  "unset multiplot\n",
                  dat(xlo - pad), dat(xhi + pad), dat(dlo), dat(dhi), two ? 2 : 1,
                  quoted_text(side_name(a)), quoted_text(described(a)), quoted_text(side_name(b)),
                  quoted_text(described(b)), panel(1), two ? panel(2) : "");
  return f;
}

// --- report.md ------------------------------------------------------------------------------

std::string side_line(const char* tag, const CrosscheckSide& s) {
  std::size_t failed = 0;
  for (const CrosscheckRun& r : s.runs)
    failed += !r.finished;
  return fmt::format("- **{}** = `{}`: a {} file, {}; {} run(s), {} failed\n", tag, s.source,
                     s.kind, described(s), s.runs.size(), failed);
}

std::string unshared_text(const Crosscheck& c) {
  return c.unshared
             ? fmt::format(" Where the files hold different seeds of a point, it is compared "
                           "on the seeds both hold: {} run(s) of one file only are left "
                           "out.",
                           c.unshared)
             : std::string();
}

std::string report_md(const CrosscheckSide& a, const CrosscheckSide& b, const Crosscheck& c,
                      FigureFormat format) {
  const std::string picture = picture_name("delta_phi", format);
  std::string s = std::string(crosscheck_report_marker) + "\n";
  s += fmt::format("# Cross-check: {} against {}\n\n", side_name(a), side_name(b));
  s += fmt::format("Written by bijam {} (`bijam compare`).\n\n", version);
  s += side_line("A", a) + side_line("B", b) + "\n";
  s += fmt::format("**{} grid point(s) in common** ({} only in A, {} only in B). {}.{}\n\n",
                   c.points.size(), c.only_a, c.only_b, summary_line(a, b, c), unshared_text(c));
  s += "## Points, worst first\n\nPoints where the transition counts differ come first, then "
       "by |dphi_J1|. Differences are A - B; phi_J values are means ± standard deviations "
       "over the realisations.\n\n";
  s += "| delta | X_S | f_n | N | runs A / B | two A / B | phi_J1 A | phi_J1 B | dphi_J1 | "
       "phi_J2 A | phi_J2 B | dphi_J2 | counts |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CrosscheckPoint& p : c.points)
    s += fmt::format("| {:.4g} | {:.4g} | {:.4f} | {} | {} / {} | {} / {} | {} | {} | {} | {} | "
                     "{} | {} | {} |\n",
                     p.delta, p.xs_requested, p.fn, p.n, p.a.runs, p.b.runs, p.a.two, p.b.two,
                     mean_cell(p.a.j1), mean_cell(p.b.j1), difference_cell(p.j1), mean_cell(p.a.j2),
                     mean_cell(p.b.j2), difference_cell(p.j2), counts_cell(p));
  s += "\n## Figure\n\n![A - B against X_S](" + picture +
       ")\n\n"
       "A - B of phi_J1 (and of phi_J2 where both files found a second transition) against "
       "the requested X_S, one line per size ratio (colour), with the difference's error; red "
       "circles: points where the transition counts differ (drawn at 0 where one side has no "
       "such transition). Data: `crosscheck.dat`; script: `delta_phi.gp`.\n\n";
  s += "## Method\n\n"
       "- Grid points are matched on (delta, X_S requested, N); a composition given as f_n "
       "is converted to X_S first.\n"
       "- Where both files finished the same seeds, the seeds are the same initial " +
       std::string(particle_noun(a.dimension)) +
       ": the difference is the mean of the per-seed differences and its error their standard "
       "error (none with one seed). Otherwise the difference of the means, with the error "
       "from both standard deviations (a side with one run borrows the other side's).\n"
       "- phi_J2 is averaged over the runs that found a second transition. Transition counts "
       "differ when, over the same seeds, some seed has two transitions on one side and one on "
       "the other, or, without common seeds, when most runs of one side find two and most of "
       "the other do not.\n\n";
  s += "## Files\n\n- `crosscheck.dat`: every common point (columns in its header), one block "
       "per size ratio.\n- `delta_phi.gp`: the figure's script; `gnuplot delta_phi.gp` here "
       "redraws `" +
       picture + "`.\n";
  return s;
}

} // namespace

void write_crosscheck_report(const fs::path& folder, const CrosscheckSide& a,
                             const CrosscheckSide& b, const Crosscheck& c, FigureFormat format) {
  publish_report_folder(folder, [&](const fs::path& temp) {
    const FigureFiles files =
        figure_files((temp / picture_name("delta_phi", format)).string(), format);
    FigureFiles named = files;
    named.data = (temp / "crosscheck.dat").string();
    render_figure(figure_of(a, b, c, format), named);
    write_report_file(temp / "report.md", report_md(a, b, c, format));
  });
}

std::vector<std::string> crosscheck_summary(const CrosscheckSide& a, const CrosscheckSide& b,
                                            const Crosscheck& c, std::size_t worst) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("A = {} ({}), B = {} ({}): {} common grid point(s), {} only in A, "
                              "{} only in B",
                              a.source, described(a), b.source, described(b), c.points.size(),
                              c.only_a, c.only_b));
  lines.push_back(summary_line(a, b, c) + unshared_text(c));
  lines.push_back("worst points (delta, X_S, N: dphi_J1, dphi_J2, two transitions A / B):");
  for (std::size_t k = 0; k < c.points.size() && k < worst; ++k) {
    const CrosscheckPoint& p = c.points[k];
    std::string counts = fmt::format("{}/{} vs {}/{}", p.a.two, p.a.runs, p.b.two, p.b.runs);
    if (p.count_mismatch)
      counts += " (counts differ)";
    auto plain = [](const Difference& d) {
      if (!d.present)
        return std::string("-");
      return std::isfinite(d.error) ? fmt::format("{:+.5f} +- {:.5f}", d.value, d.error)
                                    : fmt::format("{:+.5f}", d.value);
    };
    lines.push_back(fmt::format("  {:.4g}, {:.4g}, {}: {}, {}, {}", p.delta, p.xs_requested, p.n,
                                plain(p.j1), plain(p.j2), counts));
  }
  return lines;
}

} // namespace bijam
