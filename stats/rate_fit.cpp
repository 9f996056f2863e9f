#include "stats/rate_fit.hpp"

#include "stats/straight_line.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <limits>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double chi2_q(double chi2, int dof) {
  return dof > 0 ? gsl_cdf_chisq_Q(chi2, static_cast<double>(dof)) : 1.0;
}

} // namespace

const char* rate_outcome_name(RateOutcome o) {
  switch (o) {
  case RateOutcome::Insufficient:
    return "insufficient";
  case RateOutcome::Flat:
    return "flat";
  case RateOutcome::Limit:
    return "limit";
  case RateOutcome::Drift:
    return "drift";
  }
  return "?";
}

double RateFit::curve(double rate) const {
  switch (outcome) {
  case RateOutcome::Limit:
    return phi0 + amplitude * std::pow(rate, exponent);
  case RateOutcome::Flat:
    return mean;
  case RateOutcome::Insufficient:
    return points > 0 ? mean : nan;
  case RateOutcome::Drift:
    break;
  }
  return intercept - drift_per_decade * std::log10(rate);
}

namespace {

// The points fastest first, with the weights every model is fitted with: each value's
// error combined with the resolution's floor, so that no point is weighted infinitely.
struct WeightedPoints {
  std::vector<double> rate, y, e, w, logr;
  std::size_t size() const { return rate.size(); }
};

WeightedPoints weighted_points(std::vector<RatePoint> points, const RateFitOptions& opt) {
  std::sort(points.begin(), points.end(),
            [](const RatePoint& a, const RatePoint& b) { return a.rate > b.rate; });
  const std::size_t n = points.size();
  const double floor = opt.resolution / std::sqrt(12.0);
  WeightedPoints d{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
                   std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    d.rate[i] = points[i].rate;
    d.y[i] = points[i].value;
    d.e[i] = std::hypot(std::isfinite(points[i].error) ? points[i].error : 0.0, floor);
    if (!(d.e[i] > 0.0))
      d.e[i] = std::numeric_limits<double>::min();
    d.w[i] = 1.0 / (d.e[i] * d.e[i]);
    d.logr[i] = std::log10(d.rate[i]);
  }
  return d;
}

// The constant model: is there any rate dependence at all?
void fit_constant(const WeightedPoints& d, RateFit& f) {
  const std::size_t n = d.size();
  double sw = 0.0, swy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sw += d.w[i];
    swy += d.w[i] * d.y[i];
  }
  f.mean = swy / sw;
  f.mean_error = 1.0 / std::sqrt(sw);
  for (std::size_t i = 0; i < n; ++i)
    f.mean_chi2 += d.w[i] * (d.y[i] - f.mean) * (d.y[i] - f.mean);
  f.mean_p = chi2_q(f.mean_chi2, static_cast<int>(n) - 1);
}

// The logarithmic trend, reported whatever the outcome.
void fit_trend(const WeightedPoints& d, RateFit& f) {
  const std::size_t n = d.size();
  const Line trend = weighted_line(d.logr, d.y, d.w);
  f.intercept = trend.c0;
  f.drift_per_decade = -trend.c1;
  f.drift_error = std::sqrt(trend.cov11);
  f.drift_chi2 = trend.chi2;
  f.last_step = std::fabs(d.y[n - 1] - d.y[n - 2]);
}

// A curve that neither the constant's chi^2 nor the trend tells from flat: the limit is the
// weighted mean, established from three rates or more.
void accept_flat(std::size_t n, const RateFitOptions& opt, const std::string& drift_text,
                 RateFit& f) {
  f.outcome = RateOutcome::Flat;
  f.limit = f.mean;
  f.limit_error = f.mean_error;
  // Two rates cannot tell a flat curve from one that bends: no limit from them.
  f.established = n >= 3 && f.mean_error <= opt.max_limit_error;
  const std::string test = fmt::format("constant: chi2 = {:.2f} for {} dof, p = {:.2f}; {}",
                                       f.mean_chi2, n - 1, f.mean_p, drift_text);
  if (f.established)
    f.reason = fmt::format("no significant rate dependence ({}): the limit is the weighted "
                           "mean",
                           test);
  else if (n < 3)
    f.reason = fmt::format("no significant rate dependence between two rates ({}), but two "
                           "rates establish no limit",
                           test);
  else
    f.reason = fmt::format("no significant rate dependence, but the weighted mean is uncertain "
                           "by {:.1e} (more than {:.1e}): no limit established",
                           f.mean_error, opt.max_limit_error);
}

struct ExponentFit {
  double b;
  Line line;
};

// phi_0 + A rate^b, linear in x = (rate / rate_max)^b for each b of the scan: the
// profile chi^2(b) tells which exponents the data allow.
std::vector<ExponentFit> scan_exponents(const WeightedPoints& d, const RateFitOptions& opt) {
  const std::size_t n = d.size();
  std::vector<ExponentFit> scan;
  const double rmax = d.rate[0];
  const std::size_t steps = std::max<std::size_t>(opt.exponent_steps, 2);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double b = opt.min_exponent *
                     std::pow(opt.max_exponent / opt.min_exponent, static_cast<double>(k) / steps);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::pow(d.rate[i] / rmax, b);
    const Line l = weighted_line(x, d.y, d.w);
    if (std::isfinite(l.chi2) && std::isfinite(l.c0))
      scan.push_back({b, l});
  }
  return scan;
}

// The best exponent of the scan, and phi_0 over the exponents within chi^2 + 1 of it: the
// limit with the exponent's uncertainty included. Returns the point the law misses most.
std::size_t fit_power_law(const WeightedPoints& d, const std::vector<ExponentFit>& scan,
                          RateFit& f) {
  const std::size_t n = d.size();
  const ExponentFit& best =
      *std::min_element(scan.begin(), scan.end(), [](const ExponentFit& a, const ExponentFit& b) {
        return a.line.chi2 < b.line.chi2;
      });
  f.power_law = true;
  f.exponent = best.b;
  f.phi0 = best.line.c0;
  const double scale = std::pow(d.rate[0], -best.b);
  f.amplitude = best.line.c1 * scale;
  f.amplitude_error = std::sqrt(best.line.cov11) * scale;
  f.power_chi2 = best.line.chi2;
  f.power_dof = static_cast<int>(n) - 3;
  f.power_p = chi2_q(f.power_chi2, f.power_dof);
  f.exponent_lo = std::numeric_limits<double>::infinity();
  f.exponent_hi = -f.exponent_lo;
  f.phi0_lo = f.exponent_lo;
  f.phi0_hi = -f.exponent_lo;
  for (const ExponentFit& s : scan)
    if (s.line.chi2 <= best.line.chi2 + 1.0) {
      f.exponent_lo = std::min(f.exponent_lo, s.b);
      f.exponent_hi = std::max(f.exponent_hi, s.b);
      const double err = std::sqrt(s.line.cov00);
      f.phi0_lo = std::min(f.phi0_lo, s.line.c0 - err);
      f.phi0_hi = std::max(f.phi0_hi, s.line.c0 + err);
    }
  f.phi0_error = std::max(f.phi0_hi - f.phi0, f.phi0 - f.phi0_lo);
  std::size_t worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r =
        std::fabs(d.y[i] - f.phi0 - f.amplitude * std::pow(d.rate[i], f.exponent)) / d.e[i];
    if (r > f.worst_residual) {
      f.worst_residual = r;
      worst = i;
    }
  }
  f.extrapolation = std::fabs(f.phi0 - d.y[n - 1]);
  return worst;
}

// Why the fitted power law gives no limit, or empty when its limit stands.
std::string power_law_refusal(const WeightedPoints& d, std::size_t worst, const RateFitOptions& opt,
                              const RateFit& f) {
  const std::size_t n = d.size();
  const double allowed_extrapolation =
      std::max(opt.max_extrapolation_steps * f.last_step, 2.0 * d.e[n - 1]);
  if (f.exponent_lo <= opt.min_exponent * (1.0 + 1e-9))
    return fmt::format("exponents down to the scan's lowest, b = {:g}, fit as well as any (a "
                       "logarithmic drift), so b is not bounded away from 0",
                       opt.min_exponent);
  if (f.worst_residual > 2.0)
    return fmt::format("the power law misses the point at rate {:.3g} by {:.1f} sigma",
                       d.rate[worst], f.worst_residual);
  if (f.power_dof > 0 && f.power_p < opt.p_value)
    return fmt::format("the power law fits badly (p = {:.3f})", f.power_p);
  if (!(f.phi0_error <= opt.max_limit_error))
    return fmt::format("the limit is uncertain by {:.1e} (more than {:.1e})", f.phi0_error,
                       opt.max_limit_error);
  if (!(f.extrapolation <= allowed_extrapolation))
    return fmt::format("the limit lies {:.1e} beyond the slowest rate's value, more than {:g} "
                       "times the last step ({:.1e})",
                       f.extrapolation, opt.max_extrapolation_steps, f.last_step);
  return {};
}

} // namespace

// The models in turn, simplest first: constant, logarithmic trend, power law; the first
// the data do not reject decides the outcome.
RateFit fit_rate_dependence(std::vector<RatePoint> points, const RateFitOptions& opt) {
  RateFit f;
  const WeightedPoints d = weighted_points(std::move(points), opt);
  const std::size_t n = d.size();
  f.points = n;
  if (n == 0) {
    f.reason = "no rate has a value";
    return f;
  }
  fit_constant(d, f);
  if (n == 1) {
    f.reason = "one rate: no rate dependence can be measured";
    return f;
  }
  fit_trend(d, f);
  const bool trend_significant = std::fabs(f.drift_per_decade) > 2.0 * f.drift_error;
  const std::string drift_text = fmt::format("drifting by {:+.2e} ± {:.1e} per decade slower",
                                             f.drift_per_decade, f.drift_error);
  if (f.mean_p >= opt.p_value && !trend_significant) {
    accept_flat(n, opt, drift_text, f);
    return f;
  }
  f.outcome = RateOutcome::Drift;
  if (n < 3) {
    f.reason = fmt::format("no limit established: two rates give a trend but not a power law "
                           "(it needs three or more); {}",
                           drift_text);
    return f;
  }
  const std::vector<ExponentFit> scan = scan_exponents(d, opt);
  if (scan.empty()) {
    f.reason = "no limit established: the power-law fit failed; " + drift_text;
    return f;
  }
  const std::size_t worst = fit_power_law(d, scan, f);
  const std::string fit_text = fmt::format(
      "phi_0 + A rate^b with b = {:.2f} (allowed {:.2f}-{:.2f}), chi2 = {:.2f} for {} dof",
      f.exponent, f.exponent_lo, f.exponent_hi, f.power_chi2, f.power_dof);
  if (const std::string why = power_law_refusal(d, worst, opt, f); !why.empty()) {
    f.reason = fmt::format("no limit established: {} ({}); {}", why, fit_text, drift_text);
    return f;
  }
  f.outcome = RateOutcome::Limit;
  f.established = true;
  f.limit = f.phi0;
  f.limit_error = f.phi0_error;
  f.reason = fmt::format("limit from {}{}", fit_text,
                         f.power_dof == 0 ? "; with three rates the three parameters are fixed "
                                            "exactly, so the model itself is not tested"
                                          : "");
  return f;
}

} // namespace bijam
