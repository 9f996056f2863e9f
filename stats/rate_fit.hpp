#pragma once

#include <cstddef>
#include <string>
#include <vector>

// How phi_J depends on the DEM strain rate, and whether it has a rate-zero limit.
// Plain numbers in, plain numbers out: the caller decides what the points are
// (seed means) and what their errors are.
namespace bijam {

// One strain rate: the value measured there and its one-sigma error.
struct RatePoint {
  double rate = 0.0;  // eps_dot t_c, > 0
  double value = 0.0; // e.g. the seed mean of phi_J1
  double error = 0.0; // one sigma of value (> 0 after the resolution floor)
};

struct RateFitOptions {
  // The exponents b of phi_0 + A rate^b scanned (log-spaced). A best b at the lower
  // edge means the data look logarithmic (x^b -> 1 + b ln x): no limit.
  double min_exponent = 0.1;
  double max_exponent = 3.0;
  std::size_t exponent_steps = 600;
  // phi_J is only known to this resolution (the DEM trace spacing); it is added in
  // quadrature, as a uniform error resolution / sqrt(12), to every point's error.
  double resolution = 1e-4;
  // A limit counts as established only if its one-sigma uncertainty is at most this ...
  double max_limit_error = 2e-3;
  // ... and it lies at most this many times the last step (slowest minus second
  // slowest rate) beyond the slowest rate's value (or within 2 sigma of it).
  double max_extrapolation_steps = 3.0;
  // Significance level of the chi^2 tests (constant model, power law).
  double p_value = 0.05;
};

enum class RateOutcome {
  Insufficient, // fewer than two rates: nothing to fit
  Flat,         // no significant rate dependence: with 3+ rates, the limit is the weighted mean
  Limit,        // a power law towards a limit the data support
  Drift,        // rate dependent without an established limit: the trend is reported
};
const char* rate_outcome_name(RateOutcome o);

struct RateFit {
  RateOutcome outcome = RateOutcome::Insufficient;
  bool established = false; // Flat or Limit: limit and limit_error are meaningful
  double limit = 0.0, limit_error = 0.0;
  std::size_t points = 0;

  // Constant model: weighted mean and its chi^2 (points - 1 degrees of freedom).
  double mean = 0.0, mean_error = 0.0, mean_chi2 = 0.0, mean_p = 0.0;

  // phi_J = intercept + slope log10(rate): the trend whatever the outcome. drift_per_decade
  // is the change when the rate falls tenfold (= -slope).
  double intercept = 0.0, drift_per_decade = 0.0, drift_error = 0.0, drift_chi2 = 0.0;

  // Power law phi_0 + A rate^b (points >= 3), scanned over b; [exponent_lo, exponent_hi]
  // holds the b with chi^2 <= minimum + 1, and phi0_lo / phi0_hi bound phi_0 +- its
  // error over those b (the profile: the limit whatever exponent the data allow).
  bool power_law = false;
  double phi0 = 0.0, phi0_error = 0.0, amplitude = 0.0, amplitude_error = 0.0;
  double exponent = 0.0, exponent_lo = 0.0, exponent_hi = 0.0;
  double phi0_lo = 0.0, phi0_hi = 0.0;
  double power_chi2 = 0.0, power_p = 1.0;
  int power_dof = 0;
  double worst_residual = 0.0; // max |residual| / error at the best b
  double extrapolation = 0.0;  // |phi_0 - value at the slowest rate|
  double last_step = 0.0;      // |value(slowest) - value(second slowest)|

  // Why the outcome is what it is, one sentence for people.
  std::string reason;

  // The fitted curve at `rate` (power law if fitted, else the logarithmic trend).
  double curve(double rate) const;
};

// Fits the points (any order; rates must be distinct and positive). Never throws for
// data it cannot fit: it says so in outcome and reason.
RateFit fit_rate_dependence(std::vector<RatePoint> points, const RateFitOptions& options = {});

} // namespace bijam
