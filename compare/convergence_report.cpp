#include "compare/convergence_report.hpp"

#include "dem/damping_regime.hpp"
#include "figures/dat_file.hpp"
#include "figures/number_text.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "packing/dimension.hpp"
#include "packing/version.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

namespace bijam {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string pm(double x, double e, int digits = 5) {
  return with_error(x, e, digits);
}

// A seed mean: one value has no spread to show.
std::string mean_sd(const SeedStat& s) {
  return s.count > 1 ? pm(s.mean, s.std) : pm(s.mean, std::nan(""));
}

std::string signed_pm(double x, double e, int digits = 5) {
  return with_error(x, e, digits, Sign::Always);
}

// --- the table ------------------------------------------------------------------------

struct Cells {
  std::string transition, regime, dem, limit, fire, difference, verdict;
};

Cells cells_of(const ConvergenceLine& l) {
  Cells c;
  c.transition = fmt::format("J{}", l.transition);
  c.regime = l.regime;
  c.dem = l.dem.count ? fmt::format("{} @ {:g}", mean_sd(l.dem), l.slowest_rate) : "–";
  c.limit = l.fit.established                            ? pm(l.fit.limit, l.limit_error)
            : l.fit.outcome == RateOutcome::Insufficient ? std::string("–")
                                                         : std::string("no limit");
  c.fire = l.fire.count ? mean_sd(l.fire) : "–";
  c.difference =
      l.agreement != Agreement::Unknown ? signed_pm(l.difference, l.difference_error) : "–";
  c.verdict = l.verdict;
  return c;
}

const Cells header = {"transition", "regime",           "DEM slowest (mean ± sd @ rate)",
                      "rate->0",    "FIRE (mean ± sd)", "DEM - FIRE (± se)",
                      "verdict"};

// Display width in characters (± and – are one each).
std::size_t width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    n += (c & 0xc0) != 0x80;
  return n;
}

std::string pad(const std::string& s, std::size_t w) {
  return s + std::string(w > width(s) ? w - width(s) : 0, ' ');
}

// --- the figure -------------------------------------------------------------------------

bool is_overdamped(const std::string& regime) {
  return regime == damping_regime_names.name(DampingRegime::Overdamped);
}

const char* regime_colour(const std::string& regime) {
  return is_overdamped(regime) ? "#1b6fb5" : "#d95f02";
}

struct Plot {
  std::string data;
  std::size_t blocks = 0;
  std::size_t add(const std::string& comment, const std::string& rows) {
    if (blocks > 0)
      data += "\n\n";
    data += fmt::format("# index {}: {}\n", blocks, comment) + rows;
    return blocks++;
  }
};

Figure rate_figure(const ConvergenceStudy& study, const ConvergenceAnalysis& a,
                   const FigureFiles& files) {
  double rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
  for (double r : study.rates) {
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  const double xlo = rmin / 14.0, xhi = rmax * 1.8, xlimit = rmin / 8.0;
  Plot p;
  p.data = fmt::format("# bijam converge: phi_J against the DEM strain rate eps_dot t_c, {} "
                       "seed(s)\n# Blocks are addressed by gnuplot's index (listed below).\n",
                       study.seeds.size());
  std::vector<int> transitions;
  for (const ConvergenceLine& l : a.lines)
    if (std::find(transitions.begin(), transitions.end(), l.transition) == transitions.end())
      transitions.push_back(l.transition);

  std::string panels;
  for (int k : transitions) {
    std::vector<std::string> clauses;
    const ConvergenceLine* any = nullptr;
    for (const ConvergenceLine& l : a.lines)
      if (l.transition == k)
        any = &l;
    if (any && any->fire.count) {
      const double m = any->fire.mean, s = any->fire.std;
      const std::size_t i =
          p.add(fmt::format("FIRE phi_J{}: rate, mean - sd, mean + sd, mean", k),
                fmt::format("{} {} {} {}\n{} {} {} {}\n", dat(xlo), dat(m - s), dat(m + s), dat(m),
                            dat(xhi), dat(m - s), dat(m + s), dat(m)));
      clauses.push_back(fmt::format("'' index {} using 1:2:3 with filledcurves lc rgb '#bdbdbd' "
                                    "fs solid 0.5 noborder title 'FIRE mean ± sd ({} seeds)'",
                                    i, any->fire.count));
      clauses.push_back(
          fmt::format("'' index {} using 1:4 with lines lc rgb '#606060' dt 2 notitle", i));
    }
    for (const ConvergenceLine& l : a.lines) {
      if (l.transition != k)
        continue;
      const char* colour = regime_colour(l.regime);
      std::string rows;
      for (const RateRow& r : l.rates)
        if (r.found)
          rows += fmt::format("{} {} {} {} {} {} {}\n", dat(r.rate), dat(r.stat.mean),
                              dat(r.stat.std), dat(r.stat.sem), dat(r.fit_error), r.found, r.runs);
      if (rows.empty())
        continue;
      const std::size_t i =
          p.add(fmt::format("DEM {} phi_J{}: rate, mean, sd, se, fit error, runs with it, runs",
                            l.regime, k),
                rows);
      const RateFit& f = l.fit;
      if (f.outcome != RateOutcome::Insufficient) {
        // A trend without a limit is drawn over the measured rates only: it is no
        // extrapolation.
        double lo = xlimit, hi = rmax * 1.3;
        if (!f.established) {
          lo = std::numeric_limits<double>::infinity();
          hi = 0.0;
          for (const RateRow& r : l.rates)
            if (r.found) {
              lo = std::min(lo, r.rate);
              hi = std::max(hi, r.rate);
            }
        }
        std::string curve;
        for (int j = 0; j <= 80; ++j) {
          const double r = lo * std::pow(hi / lo, j / 80.0);
          curve += fmt::format("{} {}\n", dat(r), dat(f.curve(r)));
        }
        const bool limit = f.established && f.outcome == RateOutcome::Limit;
        const std::size_t c =
            p.add(fmt::format("DEM {} phi_J{}: the fit ({}): rate, value", l.regime, k,
                              limit                            ? "power law"
                              : f.outcome == RateOutcome::Flat ? "constant"
                                                               : "log trend"),
                  curve);
        const std::string what =
            limit ? fmt::format("power law to {:.4f}, b = {:.2f}", f.limit, f.exponent)
            : f.outcome == RateOutcome::Flat
                ? std::string(f.established ? "constant (no rate dependence)"
                                            : "constant (no limit)")
                : fmt::format("log trend {:+.1e} per decade slower (no limit)", f.drift_per_decade);
        clauses.push_back(
            fmt::format("'' index {} using 1:2 with lines lw 1.5 lc rgb '{}' dt {} title '{}: {}'",
                        c, colour, f.established ? 1 : 2, l.regime, what));
      }
      // The regimes are drawn a little apart in rate, so their error bars do not overlap.
      clauses.push_back(fmt::format("'' index {} using ($1*{}):2:3 with yerrorbars pt 7 ps 1.3 lw "
                                    "1.5 lc rgb '{}' title 'DEM {} (mean ± sd)'",
                                    i, is_overdamped(l.regime) ? "1.04" : "0.96", colour,
                                    l.regime));
      if (f.established) {
        const std::size_t m =
            p.add(fmt::format("DEM {} phi_J{}: the rate-zero limit, drawn at the left edge: rate, "
                              "limit, error",
                              l.regime, k),
                  fmt::format("{} {} {}\n", dat(xlimit), dat(f.limit), dat(l.limit_error)));
        clauses.push_back(fmt::format("'' index {} using 1:2:3 with yerrorbars pt 5 ps 1.6 lw 2 "
                                      "lc rgb '{}' title 'rate → 0 ({})'",
                                      m, colour, l.regime));
      }
    }
    if (clauses.empty())
      continue;
    // The first clause names the file; every later '' reuses it.
    clauses.front().replace(0, 2, fmt::format("'{}'", fs::path(files.data).filename().string()));
    panels += fmt::format("set title 'φ_{{J{}}}'\nset ylabel 'φ_{{J{}}}'\n", k, k);
    panels += "plot ";
    for (std::size_t j = 0; j < clauses.size(); ++j)
      panels += (j ? ", \\\n     " : "") + clauses[j];
    panels += "\n";
  }

  const std::size_t n_panels = std::max<std::size_t>(transitions.size(), 1);
  const Composition& c = study.composition;
  Figure fig;
  fig.data = p.data;
  fig.script =
      fmt::format("# phi_J against the DEM strain rate, with FIRE as a band; written by bijam "
                  "converge.\n# Restyle freely, then redraw with\n#   gnuplot {}\n# run in "
                  "this folder.\n"
                  "if (!exists(\"outfile\")) outfile = '{}'\n",
                  fs::path(files.script).filename().string(),
                  fs::path(files.picture).filename().string()) +
      terminal_lines(files.format, std::to_string(700 * n_panels), "800") +
      fmt::format("set output outfile\n"
                  "set datafile missing 'NaN'\n"
                  "set logscale x\n"
                  "set format x '10^{{%L}}'\n"
                  "set xrange [{}:{}]\n"
                  "set xlabel 'strain rate dε/dt t_c  (left edge: rate → 0)'\n"
                  "set grid front lc rgb '#c8c8c8'\n"
                  "set key below vertical maxcols 1 box font ',10'\n"
                  "set multiplot layout 1,{} title '{}'\n"
                  "{}"
                  "unset multiplot\n",
                  dat(xlo), dat(xhi), n_panels,
                  fmt::format("δ = {:.4g}, X_S = {:.4g}, N = {}, {}, {} seed(s)", c.delta, c.xs,
                              c.total(), study.contact, study.seeds.size()),
                  panels);
  return fig;
}

// --- report.md ----------------------------------------------------------------------------

std::string values_list(const std::vector<std::pair<std::uint64_t, double>>& v, int digits = 5) {
  std::string s;
  for (const auto& [seed, x] : v)
    s += fmt::format("{}{}: {:.{}f}", s.empty() ? "" : ", ", seed, x, digits);
  return s.empty() ? "–" : s;
}

std::string line_section(const ConvergenceLine& l) {
  const RateFit& f = l.fit;
  std::string s = fmt::format("### phi_J{}, {} damping\n\n", l.transition, l.regime);
  s += "| rate | runs | with it | mean | sd | se | fit error | per seed |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const RateRow& r : l.rates)
    s += fmt::format("| {:g} | {} | {} | {} | {} | {} | {} | {} |\n", r.rate, r.runs, r.found,
                     r.found ? fmt::format("{:.5f}", r.stat.mean) : "–",
                     r.found > 1 ? fmt::format("{:.5f}", r.stat.std) : "–",
                     r.found > 1 ? fmt::format("{:.5f}", r.stat.sem) : "–",
                     r.found ? fmt::format("{:.5f}", r.fit_error) : "–", values_list(r.values));
  s += fmt::format("| FIRE | {} | {} | {} | {} | {} | | {} |\n\n", l.fire_runs, l.fire.count,
                   l.fire.count ? fmt::format("{:.5f}", l.fire.mean) : "–",
                   l.fire.count > 1 ? fmt::format("{:.5f}", l.fire.std) : "–",
                   l.fire.count > 1 ? fmt::format("{:.5f}", l.fire.sem) : "–",
                   values_list(l.fire_values));
  s += fmt::format("**Fit ({}):** {}.\n\n", rate_outcome_name(f.outcome), f.reason);
  if (f.points >= 2)
    s += fmt::format("Logarithmic trend: phi_J{} = {:.5f} {:+.2e} log10(rate), i.e. {:+.2e} ± "
                     "{:.1e} per decade slower (chi2 = {:.2f} for {} dof). Constant model: "
                     "weighted mean {:.5f} ± {:.5f}, chi2 = {:.2f} for {} dof (p = {:.3f}).\n\n",
                     l.transition, f.intercept, -f.drift_per_decade, f.drift_per_decade,
                     f.drift_error, f.drift_chi2, f.points - 2, f.mean, f.mean_error, f.mean_chi2,
                     f.points - 1, f.mean_p);
  if (f.power_law)
    s += fmt::format("Power law phi_0 + A rate^b: phi_0 = {:.5f} (profile range {:.5f} to "
                     "{:.5f}), A = {:.3g} ± {:.2g}, b = {:.2f} (chi2 within 1 of the minimum for "
                     "b in {:.2f}-{:.2f}), chi2 = {:.2f} for {} dof, worst residual {:.1f} "
                     "sigma; the limit lies {:.1e} from the slowest rate's mean, whose last step "
                     "was {:.1e}.\n\n",
                     f.phi0, f.phi0_lo, f.phi0_hi, f.amplitude, f.amplitude_error, f.exponent,
                     f.exponent_lo, f.exponent_hi, f.power_chi2, f.power_dof, f.worst_residual,
                     f.extrapolation, f.last_step);
  s += !l.errors_known
           ? "Fit errors: unknown, as each rate has one seed with this transition; the fit "
             "uses the phi_J resolution alone, and no limit is claimed.\n\n"
       : l.paired ? fmt::format("Fit errors: seed-paired (every seed at every rate); the shared "
                                "seed offset, ± {:.5f}, is added to the limit.\n\n",
                                l.offset_error)
                  : "Fit errors: pooled standard error over the seeds at each rate (not every "
                    "seed has this transition at every rate, so they are not paired).\n\n";
  if (!l.differences.empty())
    s += fmt::format("DEM at rate {:g} minus FIRE, per seed: {}.\n\n", l.slowest_rate,
                     values_list(l.differences));
  s += fmt::format("**Verdict:** {}.\n\n", l.verdict);
  return s;
}

std::string report_md(const std::string& record, const ConvergenceStudy& study,
                      const ConvergenceAnalysis& a, const ConvergenceOptions& opt,
                      FigureFormat format) {
  const std::string picture = picture_name("rate", format);
  const Composition& c = study.composition;
  const char* particles = particle_noun(c.dimension);
  std::string s = std::string(convergence_report_marker) + "\n";
  s += fmt::format("# Strain-rate convergence: delta = {:.4g}, X_S = {:.4g}, N = {}{}\n\n", c.delta,
                   c.xs, c.total(),
                   c.dimension == 2 ? "" : fmt::format(" {} ({}D)", particles, c.dimension));
  std::string rates, seeds;
  for (double r : study.rates)
    rates += (rates.empty() ? "" : ", ") + fmt::format("{:g}", r);
  for (std::uint64_t x : study.seeds)
    seeds += (seeds.empty() ? "" : ", ") + std::to_string(x);
  std::string dampings;
  for (const auto& d : study.dampings)
    dampings += (dampings.empty() ? "" : ", ") + d;
  s += fmt::format(
      "Written by bijam {} (`{}`), recorded in `{}`. {} contact; N_L = {}, N_S = {} (X_S = {:.4f} "
      "realised, f_n = {:.4f}); seeds {}; DEM rates eps_dot t_c = {} in the {} damping "
      "regime(s); FIRE once per seed on the same initial {}. {} runs, {} failed, {} not "
      "converged.\n\n",
      version, study.command, record, study.contact, c.n_large, c.n_small, c.xs, c.fn, seeds, rates,
      dampings, particles, a.runs, a.failed, a.unconverged);
  if (!study.run_arguments.empty()) {
    std::string args;
    for (const auto& x : study.run_arguments)
      args += (args.empty() ? "" : " ") + x;
    s += fmt::format("Options given to every run: `{}`.\n\n", args);
  }

  s += "## Verdicts\n\n| transition | regime | DEM at the slowest rate (mean ± sd) | rate -> 0 | "
       "FIRE (mean ± sd) | DEM - FIRE (± se) | verdict |\n| --- | --- | --- | --- | --- | --- | "
       "--- |\n";
  for (const ConvergenceLine& l : a.lines) {
    const Cells x = cells_of(l);
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", x.transition, x.regime, x.dem,
                     x.limit, x.fire, x.difference, x.verdict);
  }
  s += "\n";
  for (const std::string& n : a.notes)
    s += "- " + n + "\n";
  if (!a.notes.empty())
    s += "\n";

  s += count_trends_markdown(a.counts, particles);

  s += "## Figure\n\n![phi_J against the strain rate](" + picture +
       ")\n\n"
       "Seed means of phi_J at each DEM rate with their standard deviations over the seeds "
       "(orange: paper damping, blue: overdamped; drawn 4 % either side of their rate so the "
       "bars do not overlap), the fit (solid: a power law or constant with an established "
       "limit, dashed: the logarithmic trend where none is), the rate-zero limit drawn at the "
       "left edge where established, and FIRE on the same " +
       std::string(particles) +
       " as a grey band of mean ± standard deviation. Data: `rate.dat`; script: `rate.gp`.\n\n";

  s += "## Per transition and regime\n\n";
  for (const ConvergenceLine& l : a.lines)
    s += line_section(l);

  s += fmt::format(
      "## Method\n\n"
      "- Every seed gives the same initial {} to every run, so DEM at every rate and FIRE "
      "start from one configuration per seed.\n"
      "- DEM minus FIRE is paired by seed: the mean of the per-seed differences at the slowest "
      "rate, with their standard error (the DEM phi_J resolution {:g} and FIRE's {:g} are "
      "added as uniform errors). It agrees within 2 sigma, or within the tolerance {:g}, or "
      "DEM lies above or below FIRE.\n"
      "- The fit takes the seed mean at each rate. When every seed has the transition at "
      "every rate, the errors are the scatter left after removing each seed's and each rate's "
      "mean (the seeds' offsets are shared by all rates and do not blur the rate "
      "dependence); the uncertainty of the shared offset is added to the limit. Otherwise "
      "they are the pooled standard errors over the seeds.\n"
      "- Models, in order: a constant (no rate dependence: chi2 p-value >= {:g} and the "
      "logarithmic slope within 2 sigma of 0; the limit is the weighted mean); else the power "
      "law phi_0 + A rate^b, a weighted straight line in rate^b for each b of a scan over "
      "[{:g}, {:g}] (GSL), whose profile chi2(b) bounds b and, through phi_0 over the allowed "
      "b, the limit. A limit counts as established only if b is bounded away from the scan's "
      "lower edge (an exponent near 0 is a logarithmic drift), every point lies within 2 "
      "sigma of the curve, the limit's uncertainty is at most {:g}, and it lies at most {:g} "
      "times the last step (slowest minus second slowest rate) beyond the slowest rate's "
      "value. Otherwise no limit is claimed and the drift per decade of the logarithmic fit is "
      "reported.\n"
      "- With few rates the power law has few degrees of freedom (three rates fix its three "
      "parameters exactly, so nothing tests the model; four leave one). An established limit "
      "is the data's best extrapolation, not a proof of convergence.\n\n",
      particles, study.dem_resolution, study.fire_resolution, opt.tolerance, opt.fit.p_value,
      opt.fit.min_exponent, opt.fit.max_exponent, opt.fit.max_limit_error,
      opt.fit.max_extrapolation_steps);
  s += fmt::format("## Files\n\n- `{}`: every run (parameters, traces, states), the table, the "
                   "fits and the verdicts (h5dump, h5py).\n- `rate.dat`, `rate.gp`: the "
                   "figure's data and script; `gnuplot rate.gp` here redraws `{}`.\n",
                   record, picture);
  return s;
}

} // namespace

std::vector<std::string> convergence_table(const ConvergenceAnalysis& a) {
  std::vector<Cells> rows = {header};
  for (const ConvergenceLine& l : a.lines)
    rows.push_back(cells_of(l));
  std::size_t w[6] = {};
  for (const Cells& c : rows) {
    const std::string* f[6] = {&c.transition, &c.regime, &c.dem, &c.limit, &c.fire, &c.difference};
    for (int k = 0; k < 6; ++k)
      w[k] = std::max(w[k], width(*f[k]));
  }
  std::vector<std::string> lines;
  for (const Cells& c : rows)
    lines.push_back(pad(c.transition, w[0]) + "  " + pad(c.regime, w[1]) + "  " + pad(c.dem, w[2]) +
                    "  " + pad(c.limit, w[3]) + "  " + pad(c.fire, w[4]) + "  " +
                    pad(c.difference, w[5]) + "  " + c.verdict);
  return lines;
}

void write_convergence_report(const fs::path& folder, const std::string& record,
                              const ConvergenceStudy& study, const ConvergenceAnalysis& analysis,
                              const ConvergenceOptions& options, FigureFormat format) {
  publish_report_folder(folder, [&](const fs::path& temp) {
    const FigureFiles files = figure_files((temp / picture_name("rate", format)).string(), format);
    render_figure(rate_figure(study, analysis, files), files);
    write_report_file(temp / "report.md", report_md(record, study, analysis, options, format));
  });
}

} // namespace bijam
