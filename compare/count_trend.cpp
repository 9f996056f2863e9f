#include "compare/count_trend.hpp"

#include "compare/convergence.hpp"
#include "stats/sign_test.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double significance = 0.05;

bool finished(const ConvergenceRun& r) {
  return r.status != "failed";
}

bool has_two(const ConvergenceRun& r) {
  return r.number("transitions") == 2.0;
}

double smoothed_error(std::size_t two, std::size_t runs) {
  if (runs == 0)
    return nan;
  const double p = (static_cast<double>(two) + 1.0) / (static_cast<double>(runs) + 2.0);
  return std::sqrt(p * (1.0 - p) / static_cast<double>(runs));
}

void fit_line(CountTrend& t) {
  double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t points = 0;
  for (const CountAtRate& c : t.rates) {
    if (c.runs == 0)
      continue;
    const double w = 1.0 / (c.error * c.error), x = std::log10(c.rate);
    s += w;
    sx += w * x;
    sy += w * c.fraction;
    sxx += w * x * x;
    sxy += w * x * c.fraction;
    ++points;
  }
  const double det = s * sxx - sx * sx;
  if (points < 2 || !(det > 0)) {
    t.slope = t.slope_error = nan;
    return;
  }
  t.slope = (s * sxy - sx * sy) / det;
  t.slope_error = std::sqrt(s / det);
}

std::string fraction_text(std::size_t k, std::size_t n) {
  return fmt::format("{}/{}", k, n);
}

} // namespace

const char* count_verdict_name(CountVerdict v) {
  switch (v) {
  case CountVerdict::AgreesWithFire:
    return "indistinguishable from FIRE";
  case CountVerdict::ApproachesFire:
    return "approaches FIRE";
  case CountVerdict::Persists:
    return "persists";
  case CountVerdict::Unknown:
    break;
  }
  return "unknown";
}

std::vector<CountTrend> count_trends(const std::vector<ConvergenceRun>& runs,
                                     const std::vector<std::string>& regimes) {
  std::map<std::uint64_t, bool> fire_two;
  for (const ConvergenceRun& r : runs)
    if (r.backend == "fire" && finished(r))
      fire_two[r.seed] = has_two(r);

  std::vector<CountTrend> out;
  for (const std::string& regime : regimes) {
    CountTrend t;
    t.regime = regime;
    t.fire_runs = fire_two.size();
    for (const auto& [seed, two] : fire_two)
      t.fire_two += two;
    t.fire_fraction = t.fire_runs ? static_cast<double>(t.fire_two) / t.fire_runs : nan;
    t.fire_error = smoothed_error(t.fire_two, t.fire_runs);

    std::vector<double> rates;
    for (const ConvergenceRun& r : runs)
      if (r.backend == "dem" && r.damping == regime)
        rates.push_back(r.rate);
    std::sort(rates.begin(), rates.end(), std::greater<>());
    rates.erase(std::unique(rates.begin(), rates.end()), rates.end());
    for (double rate : rates) {
      CountAtRate c;
      c.rate = rate;
      for (const ConvergenceRun& r : runs) {
        if (r.backend != "dem" || r.damping != regime || r.rate != rate || !finished(r))
          continue;
        ++c.runs;
        c.two += has_two(r);
        const auto f = fire_two.find(r.seed);
        if (f != fire_two.end() && f->second != has_two(r))
          ++(has_two(r) ? c.dem_extra : c.fire_extra);
      }
      c.fraction = c.runs ? static_cast<double>(c.two) / c.runs : nan;
      c.error = smoothed_error(c.two, c.runs);
      c.sign_p = sign_test_p(c.dem_extra, c.fire_extra);
      t.rates.push_back(c);
    }
    fit_line(t);

    const CountAtRate* slowest = nullptr;
    for (const CountAtRate& c : t.rates)
      if (c.runs > 0)
        slowest = &c;
    t.decades_to_fire = nan;
    if (!slowest || t.fire_runs == 0) {
      t.verdict = CountVerdict::Unknown;
      t.verdict_text = "unknown: no finished DEM run or no FIRE run";
      out.push_back(t);
      continue;
    }
    const double gap = t.fire_fraction - slowest->fraction;
    // Slower is down in log10(rate): the line moves by -slope per decade slower.
    if (std::isfinite(t.slope) && t.slope != 0.0 && gap / -t.slope > 0)
      t.decades_to_fire = gap / -t.slope;
    const std::string at_slowest = fmt::format(
        "at eps_dot t_c = {:g} DEM finds two transitions in {} seeds, FIRE in {} (paired: {} "
        "seeds DEM's way, {} FIRE's, sign test p = {:.2g})",
        slowest->rate, fraction_text(slowest->two, slowest->runs),
        fraction_text(t.fire_two, t.fire_runs), slowest->dem_extra, slowest->fire_extra,
        slowest->sign_p);
    const std::string trend =
        std::isfinite(t.slope)
            ? fmt::format("{:+.2f} ± {:.2f} per decade of rate", t.slope, t.slope_error)
            : std::string("no trend (one rate)");
    if (slowest->sign_p >= significance) {
      t.verdict = CountVerdict::AgreesWithFire;
      t.verdict_text = fmt::format("indistinguishable from FIRE at the slowest rate: {}; trend {}",
                                   at_slowest, trend);
    } else if (std::isfinite(t.decades_to_fire) && std::abs(t.slope) > 2.0 * t.slope_error) {
      t.verdict = CountVerdict::ApproachesFire;
      t.verdict_text =
          fmt::format("approaches FIRE: {}; trend {}, reaching FIRE's fraction about {:.1f} "
                      "decade(s) below the slowest rate (extrapolated)",
                      at_slowest, trend, t.decades_to_fire);
    } else {
      t.verdict = CountVerdict::Persists;
      t.verdict_text =
          fmt::format("persists: {}; trend {}, not significantly towards FIRE", at_slowest, trend);
    }
    out.push_back(t);
  }
  return out;
}

std::string count_trends_markdown(const std::vector<CountTrend>& trends,
                                  const std::string& particles) {
  std::string s = fmt::format(
      "## How often DEM finds two transitions, against the rate\n\n"
      "The fraction of seeds with two transitions at each rate (± its binomial error, sqrt(p (1 "
      "- p) / n) at p = (k + 1) / (n + 2)), the seeds whose count differs from FIRE's on the "
      "same {} (DEM's way : FIRE's way) with the exact sign test, and the weighted straight "
      "line in log10(rate).\n\n",
      particles);
  for (const CountTrend& t : trends) {
    s += fmt::format("### {} damping\n\n| eps_dot t_c | two transitions | fraction | differing "
                     "seeds (DEM : FIRE) | sign test p |\n| --- | --- | --- | --- | --- |\n",
                     t.regime);
    for (const CountAtRate& c : t.rates)
      s += fmt::format("| {:g} | {} of {} | {:.2f} ± {:.2f} | {} : {} | {:.2g} |\n", c.rate, c.two,
                       c.runs, c.fraction, c.error, c.dem_extra, c.fire_extra, c.sign_p);
    s += fmt::format("| FIRE | {} of {} | {:.2f} ± {:.2f} | | |\n\n", t.fire_two, t.fire_runs,
                     t.fire_fraction, t.fire_error);
    s += fmt::format("**Verdict:** {}.\n\n", t.verdict_text);
  }
  return s;
}

std::vector<std::string> count_trend_lines(const std::vector<CountTrend>& trends) {
  std::vector<std::string> lines;
  for (const CountTrend& t : trends) {
    std::string per_rate;
    for (const CountAtRate& c : t.rates)
      per_rate += fmt::format("{}{:g}: {}/{}", per_rate.empty() ? "" : ", ", c.rate, c.two, c.runs);
    lines.push_back(fmt::format("two transitions, {} damping: {} (FIRE {}/{}): {}", t.regime,
                                per_rate, t.fire_two, t.fire_runs, count_verdict_name(t.verdict)));
  }
  return lines;
}

} // namespace bijam
