// The rate fit of `bijam converge` on synthetic data whose answer is known: a power law
// towards a limit (recovered), a logarithmic drift (no limit, the slope reported), flat
// data (no rate dependence, the mean is the limit) and too few rates.
#include "stats/rate_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace bijam;

namespace {

const std::vector<double> rates = {1e-3, 3e-4, 1e-4, 3e-5};

// Small deterministic perturbations, well inside the error bars, so a fit that only works
// on exact data does not pass.
const double jitter[] = {0.4, -0.6, 0.5, -0.3, 0.2, -0.5};

std::vector<RatePoint> sample(const std::vector<double>& r, double (*f)(double), double error) {
  std::vector<RatePoint> p;
  for (std::size_t i = 0; i < r.size(); ++i)
    p.push_back({r[i], f(r[i]) + jitter[i] * error, error});
  return p;
}

double power_law(double r) {
  return 0.8400 + 0.4 * std::sqrt(r);
}
double log_drift(double r) {
  return 0.8450 - 0.002 * (std::log10(r) + 3.0); // +0.002 per decade slower
}
double flat(double) {
  return 0.8430;
}

} // namespace

TEST_CASE("A power law towards a limit is recovered with its exponent", "[rate_fit]") {
  const RateFit f = fit_rate_dependence(sample(rates, power_law, 1e-4));
  INFO(f.reason);
  CHECK(f.outcome == RateOutcome::Limit);
  CHECK(f.established);
  CHECK(f.power_law);
  CHECK(std::fabs(f.limit - 0.8400) < 3.0 * f.limit_error);
  CHECK(f.limit_error < 1.5e-3);
  CHECK(f.exponent_lo < 0.5);
  CHECK(f.exponent_hi > 0.5);
  CHECK(f.exponent_lo > 0.1);
  CHECK(f.power_dof == 1);
  CHECK(f.worst_residual < 2.0);
  // The curve goes through the data and towards the limit.
  CHECK(std::fabs(f.curve(1e-4) - power_law(1e-4)) < 2e-4);
  CHECK(std::fabs(f.curve(1e-12) - f.limit) < 1e-4);
}

TEST_CASE("The order of the points does not matter", "[rate_fit]") {
  std::vector<RatePoint> p = sample(rates, power_law, 1e-4);
  std::swap(p[0], p[3]);
  std::swap(p[1], p[2]);
  const RateFit a = fit_rate_dependence(sample(rates, power_law, 1e-4));
  const RateFit b = fit_rate_dependence(p);
  CHECK(a.outcome == b.outcome);
  CHECK(a.limit == Approx(b.limit).epsilon(1e-12));
}

TEST_CASE("A logarithmic drift has no limit and its slope is reported", "[rate_fit]") {
  const RateFit f = fit_rate_dependence(sample(rates, log_drift, 1e-4));
  INFO(f.reason);
  CHECK(f.outcome == RateOutcome::Drift);
  CHECK_FALSE(f.established);
  CHECK(f.drift_per_decade == Approx(0.002).margin(2e-4));
  CHECK(f.drift_error > 0.0);
  CHECK(f.drift_error < 3e-4);
  CHECK(f.reason.find("no limit established") != std::string::npos);
  CHECK(f.curve(1e-5) == Approx(log_drift(1e-5)).margin(5e-4));
}

TEST_CASE("A drift that keeps falling as steeply is no limit either", "[rate_fit]") {
  // Equal steps per decade over more rates: the extrapolation check must refuse it too.
  const std::vector<double> r = {1e-2, 1e-3, 1e-4, 1e-5};
  const RateFit f = fit_rate_dependence(sample(r, log_drift, 5e-5));
  INFO(f.reason);
  CHECK(f.outcome == RateOutcome::Drift);
  CHECK(f.drift_per_decade == Approx(0.002).margin(1e-4));
}

TEST_CASE("Flat data are converged: the limit is their mean", "[rate_fit]") {
  const RateFit f = fit_rate_dependence(sample(rates, flat, 2e-4));
  INFO(f.reason);
  CHECK(f.outcome == RateOutcome::Flat);
  CHECK(f.established);
  CHECK(f.limit == Approx(0.8430).margin(2e-4));
  CHECK(f.limit_error < 2e-4);
  CHECK(std::fabs(f.drift_per_decade) < 2.0 * f.drift_error);
}

TEST_CASE("Flat but noisy data establish no limit", "[rate_fit]") {
  RateFitOptions opt;
  opt.max_limit_error = 1e-4;
  const RateFit f = fit_rate_dependence(sample(rates, flat, 5e-3), opt);
  CHECK(f.outcome == RateOutcome::Flat);
  CHECK_FALSE(f.established);
}

TEST_CASE("Too few rates: one gives nothing, two a trend but no limit", "[rate_fit]") {
  const RateFit none = fit_rate_dependence({});
  CHECK(none.outcome == RateOutcome::Insufficient);
  CHECK(std::isnan(none.curve(1e-3)));
  const RateFit one = fit_rate_dependence({{1e-3, 0.84, 1e-4}});
  CHECK(one.outcome == RateOutcome::Insufficient);
  CHECK_FALSE(one.established);
  const RateFit two = fit_rate_dependence({{1e-3, 0.840, 1e-4}, {1e-4, 0.845, 1e-4}});
  CHECK(two.outcome == RateOutcome::Drift);
  CHECK_FALSE(two.power_law);
  CHECK(two.drift_per_decade == Approx(0.005).margin(1e-6));
  // Two rates that agree are no evidence of a limit either.
  const RateFit same = fit_rate_dependence({{1e-3, 0.8400, 2e-4}, {1e-4, 0.8401, 2e-4}});
  CHECK(same.outcome == RateOutcome::Flat);
  CHECK_FALSE(same.established);
}

TEST_CASE("Zero errors fall back on the resolution floor", "[rate_fit]") {
  std::vector<RatePoint> p = sample(rates, flat, 0.0);
  const RateFit f = fit_rate_dependence(p);
  CHECK(f.outcome == RateOutcome::Flat);
  CHECK(std::isfinite(f.limit_error));
  CHECK(f.limit_error > 0.0);
}
