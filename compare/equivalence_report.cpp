#include "compare/equivalence_report.hpp"

#include "figures/figure_style.hpp"
#include "figures/number_text.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "packing/dimension.hpp"
#include "packing/version.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

namespace bijam {

namespace fs = std::filesystem;

namespace {

std::string dat(double x) {
  return std::isfinite(x) ? fmt::format("{:.9g}", x) : std::string("NaN");
}

// phi_J1 with the standard error its verdict used; phi_J2 with the point's own.
std::string diff_cell(const std::optional<CrosscheckPoint>& p, bool j2, const RegimeVerdict& v) {
  if (!p)
    return "–";
  const Difference& d = j2 ? p->j2 : p->j1;
  if (!d.present)
    return "–";
  const double error = j2 ? d.error : v.j1_error;
  if (!(std::isfinite(error) && error > 0.0))
    return fmt::format("{:+.4f} (1 seed)", d.value);
  // Sides with different seeds: the difference of the means, its error from the
  // seed-to-seed spreads.
  return with_error(d.value, error, 4, Sign::Always) + (d.pairs == 0 ? " (unpaired)" : "");
}

std::string fire_cell(const EquivalencePoint& p) {
  const auto& cp = p.overdamped ? p.overdamped : p.paper;
  if (!cp || cp->b.j1.count == 0)
    return "–";
  const SeedStat& s = cp->b.j1;
  return s.count > 1 ? with_error(s.mean, s.sem, 4) : fmt::format("{:.4f} (1 run)", s.mean);
}

std::string counts_cell(const EquivalencePoint& p) {
  auto two = [](const std::optional<CrosscheckPoint>& cp, bool dem) -> std::string {
    if (!cp)
      return "–";
    const CrosscheckCell& c = dem ? cp->a : cp->b;
    return fmt::format("{}/{}", c.two, c.runs);
  };
  return fmt::format("{} · {} · {}", two(p.overdamped ? p.overdamped : p.paper, false),
                     two(p.overdamped, true), two(p.paper, true));
}

std::string short_verdict(const RegimeVerdict& v) {
  if (!v.present)
    return "–";
  if (v.counts_agree && v.j1_agree)
    return "agree";
  std::string s;
  if (!v.counts_agree)
    s = "**counts**";
  if (!v.j1_agree)
    s += std::string(s.empty() ? "" : ", ") + "**phi_J1**";
  return s;
}

std::string percent(std::size_t k, std::size_t n) {
  return n ? fmt::format("{} of {} ({:.0f} %)", k, n,
                         100.0 * static_cast<double>(k) / static_cast<double>(n))
           : std::string("none");
}

std::string regime_lines(const char* name, const RegimeSummary& s, const EquivalenceOptions& o,
                         bool bar) {
  const bool sign = o.count_rule == CountRule::SignTest;
  std::string out = fmt::format(
      "- **{}**: transition counts agree at {} ({}); phi_J1 agrees (within {} or {} standard "
      "errors) at {}; both at {}. Mean DEM - FIRE of phi_J1 {:+.4f}; {} point(s) differ by more "
      "than {} standard errors.",
      name, percent(s.counts_agree, s.points), sign ? "by the sign test" : "every seed the same",
      o.phi_tolerance, o.sigmas, percent(s.j1_agree, s.points), percent(s.both_agree, s.points),
      s.mean_j1, s.significant_j1, o.sigmas);
  out += fmt::format(
      " Counts under the other rule ({}): {}. Of {} paired seeds over the map, {} differ in "
      "their count: {} with the extra transition on DEM's side, {} on FIRE's (sign test p = "
      "{:.2g}{}).",
      sign ? "every seed the same" : "sign test",
      percent(sign ? s.counts_agree_every_seed : s.counts_agree_sign_test, s.points),
      s.paired_seeds, s.dem_more + s.fire_more, s.dem_more, s.fire_more, s.count_p,
      s.count_p < o.count_alpha ? fmt::format(": one side finds more, at {:g}", o.count_alpha)
                                : std::string(": neither side finds more"));
  if (o.pooled_errors)
    out += fmt::format(" Standard errors from the per-seed differences pooled over the points "
                       "(one seed's scatter {:.4f}, {} degrees of freedom); with each point's "
                       "own error instead, phi_J1 agrees at {}.",
                       s.pooled_sd, s.pooled_dof, percent(s.j1_agree_own_error, s.points));
  if (s.unshared)
    out += fmt::format(" Compared on the seeds both files hold: {} run(s) of one file only left "
                       "out.",
                       s.unshared);
  if (bar)
    out +=
        fmt::format(" Verdict: **{}** (needs {:.0f} % on both).",
                    s.passes ? "equivalent" : "not shown equivalent", 100.0 * o.required_fraction);
  return out + "\n";
}

std::string source_line(const char* tag, const CrosscheckSide* s) {
  if (!s)
    return fmt::format("- {}: not given\n", tag);
  // A side pooled from several files (pooled_side) names each: "a.h5 + b.h5".
  std::vector<std::string> paths;
  const std::string& src = s->source;
  for (std::size_t from = 0; from <= src.size();) {
    std::size_t to = src.find(" + ", from);
    if (to == std::string::npos)
      to = src.size();
    paths.push_back(src.substr(from, to - from));
    from = to + 3;
  }
  // File names alone, unless two of them are the same name in different folders.
  std::set<std::string> seen;
  bool clash = false;
  for (const std::string& p : paths)
    clash |= !seen.insert(fs::path(p).filename().string()).second;
  std::string names;
  for (const std::string& p : paths)
    names += (names.empty() ? "`" : " + `") + (clash ? p : fs::path(p).filename().string()) + "`";
  return fmt::format("- {}: {} ({}, {} runs{})\n", tag, names, s->label, s->runs.size(),
                     s->dimension == 2
                         ? ""
                         : fmt::format(" of {}D {}", s->dimension, particle_noun(s->dimension)));
}

std::string data_file(const Equivalence& e) {
  std::string s = "# delta X_S od_dphi_J1 od_error paper_dphi_J1 paper_error od_counts_differ "
                  "paper_counts_differ\n";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const EquivalencePoint& p : e.points) {
    auto value = [&](const std::optional<CrosscheckPoint>& cp) {
      return cp && cp->j1.present ? cp->j1.value : nan;
    };
    auto error = [&](const std::optional<CrosscheckPoint>& cp) {
      return cp && cp->j1.present && std::isfinite(cp->j1.error) ? cp->j1.error : nan;
    };
    s += fmt::format("{} {} {} {} {} {} {} {}\n", dat(p.delta), dat(p.xs_requested),
                     dat(value(p.overdamped)), dat(error(p.overdamped)), dat(value(p.paper)),
                     dat(error(p.paper)), p.overdamped && p.overdamped->count_mismatch ? 1 : 0,
                     p.paper && p.paper->count_mismatch ? 1 : 0);
  }
  return s;
}

Figure maps_figure(const Equivalence& e, FigureFormat format) {
  double lim = 0.002;
  for (const EquivalencePoint& p : e.points) {
    if (p.overdamped && p.overdamped->j1.present)
      lim = std::max(lim, std::fabs(p.overdamped->j1.value));
    if (p.paper && p.paper->j1.present)
      lim = std::max(lim, std::fabs(p.paper->j1.value));
  }
  auto panel = [&](const char* title, int value, int mismatch) {
    return fmt::format(
        "set title '{}'\n"
        "plot 'maps.dat' using 2:1:{} with points pt 5 ps 3.2 lc palette notitle, \\\n"
        // Outlined: a difference near 0 is near white, the background's colour.
        "     '' using 2:(${} == ${} ? $1 : NaN) with points pt 4 ps 3.2 lw 0.5 lc rgb 'gray50' "
        "notitle, \\\n"
        "     '' using 2:(${} > 0 ? $1 : NaN) with points pt 6 ps 4 lw 2 lc rgb 'black' "
        "title 'transition count differs at some seed'\n",
        title, value, value, value, mismatch);
  };
  Figure f;
  f.data = data_file(e);
  f.script =
      fmt::format("# DEM - FIRE of phi_J1 over the grid, written by bijam equivalence. Restyle "
                  "freely,\n# then redraw with `gnuplot maps.gp` run in this folder.\n"
                  "if (!exists(\"outfile\")) outfile = '{}'\n",
                  picture_name("maps", format)) +
      terminal_lines(format, std::to_string(e.has_paper ? 1400 : 760), "600") +
      diverging_palette() +
      fmt::format("set output outfile\n"
                  "set xlabel 'X_S (requested)'\n"
                  "set ylabel 'δ = r_S / r_L'\n"
                  "set xrange [-0.05:1.0]\n"
                  "set yrange [0:1.0]\n"
                  "set cbrange [{}:{}]\n"
                  // The colour's meaning goes in the titles: a cblabel beside each colour box
                  // runs into the next panel or over the box's tick labels.
                  "unset cblabel\n"
                  "set rmargin 10\n"
                  "set grid lc rgb '#d0d0d0'\n"
                  "set key below\n"
                  "set multiplot layout 1,{}\n"
                  "{}{}"
                  "unset multiplot\n",
                  dat(-lim), dat(lim), e.has_paper ? 2 : 1,
                  panel("Δφ_{J1} = overdamped DEM - FIRE", 3, 7),
                  e.has_paper ? panel("Δφ_{J1} = paper-damped DEM - FIRE", 5, 8) : std::string());
  return f;
}

std::string report_md(const EquivalenceSources& src, const Equivalence& e, FigureFormat format) {
  const EquivalenceOptions& o = e.options;
  // The sides are of one dimension (crosscheck refuses others).
  const std::string particles = particle_noun(src.fire ? src.fire->dimension : 2);
  const std::string particle = particles.substr(0, particles.size() - 1);
  std::string s = std::string(equivalence_report_marker) + "\n";
  s += "# Slow DEM against energy minimisation: the equivalence map\n\n";
  s += fmt::format("Written by bijam {}. Same seed = same initial {} in every file; "
                   "differences are DEM - FIRE, the mean of the per-seed differences ± its "
                   "standard error.\n\n",
                   version, particles);
  s += source_line("FIRE (reference)", src.fire);
  s += source_line("DEM, overdamped", src.overdamped);
  s += source_line("DEM, paper damping", src.paper);
  s += "\n## Verdict\n\n";
  s += regime_lines("overdamped DEM", e.overdamped, o, true);
  if (e.has_paper)
    s += regime_lines("paper-damped DEM", e.paper, o, false);
  s += "\n![DEM - FIRE of phi_J1 over the grid](" + picture_name("maps", format) + ")\n\n";
  s += "## Every grid point\n\n";
  s += fmt::format("Counts: seeds with two transitions / finished seeds, for FIRE · overdamped "
                   "DEM · paper DEM. Differences of phi_J1 ± the {} standard error the verdict "
                   "used; of phi_J2 ± the point's own.\n\n",
                   o.pooled_errors ? "pooled" : "point's own");
  s += "| delta | X_S | FIRE phi_J1 | overdamped - FIRE: J1 | J2 | paper - FIRE: J1 | J2 | "
       "counts | overdamped | paper |\n";
  s += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const EquivalencePoint& p : e.points)
    s += fmt::format(
        "| {:g} | {:g} | {} | {} | {} | {} | {} | {} | {} | {} |\n", p.delta, p.xs_requested,
        fire_cell(p), diff_cell(p.overdamped, false, p.overdamped_verdict),
        diff_cell(p.overdamped, true, p.overdamped_verdict),
        diff_cell(p.paper, false, p.paper_verdict), diff_cell(p.paper, true, p.paper_verdict),
        counts_cell(p), short_verdict(p.overdamped_verdict), short_verdict(p.paper_verdict));
  auto disagreements = [&](bool paper) {
    std::string out;
    for (const EquivalencePoint& p : e.points) {
      const RegimeVerdict& v = paper ? p.paper_verdict : p.overdamped_verdict;
      if (v.present && !(v.counts_agree && v.j1_agree))
        out += fmt::format("- delta = {:g}, X_S = {:g}: {}\n", p.delta, p.xs_requested, v.verdict);
    }
    return out.empty() ? std::string("none\n") : out;
  };
  s += "\n## Where overdamped DEM and FIRE disagree\n\n" + disagreements(false);
  if (e.has_paper)
    s += "\n## Where paper-damped DEM and FIRE differ\n\n" + disagreements(true);
  s += fmt::format(
      "\n## Method\n\n"
      "Both backends locate the transitions with the same code (backbone/transitions): "
      "phi_J1 is the lowest phi of the decompression branch whose rigid cluster holds at least "
      "--min-nl of the large {} (default 0.5, the midpoint of the n_L jump) "
      "and whose mechanical signal (FIRE: minimised energy per {}; DEM: pressure) is above "
      "its threshold; phi_J2 where n_S reaches n_S*. FIRE brackets phi_J1 to its "
      "--j1-resolution by bisection; DEM resolves it to its sample spacing. A point's "
      "transition counts agree {}; phi_J1 agrees when |DEM - FIRE| <= {} or <= {} standard "
      "errors of the paired difference{}.\n",
      particles, particle,
      o.count_rule == CountRule::SignTest
          ? fmt::format(
                "(--count-rule sign-test) unless the seeds whose counts differ are "
                "significantly more often one side's extra second transition than the "
                "other's: exact two-sided sign test at {:g}, at the point and over all paired "
                "seeds of the map (a point's own test rejects only when at least six of its "
                "seeds differ, nearly all of them one way: with a few seeds the map-wide test "
                "carries "
                "the power)",
                o.count_alpha)
          : std::string("(--count-rule every-seed) when every seed finds the same number of "
                        "transitions in both files; where n_S1 sits at n_S* a seed's count is "
                        "a coin flip on both sides, and that rule fails there more often the "
                        "more seeds are run (the sign test's numbers are given beside it)"),
      o.phi_tolerance, o.sigmas,
      o.pooled_errors
          ? ", the standard error of a point being s / sqrt(n): s the scatter of one seed's "
            "difference about its point's mean, pooled over all points of the regime (a point's "
            "own error from two seeds has one degree of freedom), n its paired seeds; "
            "--point-errors uses each point's own"
          : ", from the point's own seeds (--point-errors)");
  return s;
}

} // namespace

void write_equivalence_report(const fs::path& folder, const EquivalenceSources& src,
                              const Equivalence& e, FigureFormat format) {
  publish_report_folder(folder, [&](const fs::path& temp) {
    FigureFiles files = figure_files((temp / picture_name("maps", format)).string(), format);
    render_figure(maps_figure(e, format), files);
    write_report_file(temp / "report.md", report_md(src, e, format));
  });
}

std::vector<std::string> equivalence_summary(const Equivalence& e) {
  std::vector<std::string> out;
  auto line = [&](const char* name, const RegimeSummary& s) {
    out.push_back(fmt::format(
        "{}: counts agree at {} of {} points ({}; {} every seed, {} sign test), phi_J1 at {}; "
        "seeds with an extra transition DEM {}, FIRE {} (p = {:.2g}); mean DEM - FIRE "
        "{:+.4f}{}",
        name, s.counts_agree, s.points, count_rule_names.name(e.options.count_rule),
        s.counts_agree_every_seed, s.counts_agree_sign_test, s.j1_agree, s.dem_more, s.fire_more,
        s.count_p, s.mean_j1,
        &s == &e.overdamped ? (s.passes ? "; equivalent" : "; not shown equivalent") : ""));
  };
  line("overdamped DEM - FIRE", e.overdamped);
  if (e.has_paper)
    line("paper-damped DEM - FIRE", e.paper);
  return out;
}

} // namespace bijam
