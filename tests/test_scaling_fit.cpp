// The fits of bijam scaling on data whose answer is known exactly.
#include "fire/response_curve.hpp"
#include "stats/scaling_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace bijam;

namespace {

std::vector<SizePoint> finite_size_data(double phi_inf, double a, double nu) {
  std::vector<SizePoint> p;
  for (double n : {256.0, 512.0, 1024.0, 2048.0, 4096.0})
    p.push_back({n, phi_inf - a * std::pow(n, -1.0 / (2.0 * nu)), 1e-5});
  return p;
}

} // namespace

TEST_CASE("finite-size fit recovers phi_inf and A with nu fixed, and nu when free", "[scaling]") {
  const auto data = finite_size_data(0.842, 0.25, 0.71);
  const FiniteSizeFit fixed = fit_finite_size(data, 0.71, 0.0);
  REQUIRE(fixed.ok);
  CHECK(fixed.phi_inf == Approx(0.842).epsilon(1e-10));
  CHECK(fixed.amplitude == Approx(0.25).epsilon(1e-8));
  CHECK(fixed.chi2 == Approx(0.0).margin(1e-12));
  CHECK(fixed.dof == 3);
  // With errors of 1e-5 the intercept is known to a few 1e-5.
  CHECK(fixed.phi_inf_error > 0.0);
  CHECK(fixed.phi_inf_error < 1e-4);

  const FiniteSizeFit free = fit_finite_size(data, 0.0, 0.0);
  REQUIRE(free.ok);
  CHECK(free.nu == Approx(0.71).epsilon(0.01)); // the scan's grid step in 1/(2 nu) is 0.5 %
  CHECK(free.phi_inf == Approx(0.842).margin(2e-4));
  CHECK(free.nu_lo <= free.nu);
  CHECK(free.nu_hi >= free.nu);
  // The profile over the allowed nu is wider than the error at a fixed nu.
  CHECK(free.phi_inf_error >= fixed.phi_inf_error);

  // A wrong fixed nu fits badly.
  const FiniteSizeFit wrong = fit_finite_size(data, 2.0, 0.0);
  REQUIRE(wrong.ok);
  CHECK(wrong.chi2 > 100.0);
}

TEST_CASE("finite-size fit refuses too few sizes", "[scaling]") {
  auto data = finite_size_data(0.842, 0.25, 0.71);
  data.resize(2);
  CHECK_FALSE(fit_finite_size(data, 0.0, 1e-5).ok);
  CHECK(fit_finite_size(data, 0.71, 1e-5).ok);
  data.resize(1);
  const FiniteSizeFit one = fit_finite_size(data, 0.71, 1e-5);
  CHECK_FALSE(one.ok);
  CHECK(one.reason.find("needs 2") != std::string::npos);
}

TEST_CASE("power law: exact exponent and amplitude, error from the scatter", "[scaling]") {
  const std::vector<double> x = log_spaced(1e-6, 1e-1, 11);
  std::vector<double> y;
  for (double v : x)
    y.push_back(2.0 * std::pow(v, 1.5));
  const PowerLawFit f = fit_power_law(x, y);
  REQUIRE(f.ok);
  CHECK(f.exponent == Approx(1.5).epsilon(1e-10));
  CHECK(f.amplitude == Approx(2.0).epsilon(1e-8));
  CHECK(f.exponent_error < 1e-8);
  // Points with y <= 0 are left out, not taken as log(0).
  y[0] = 0.0;
  y[1] = -1.0;
  const PowerLawFit g = fit_power_law(x, y);
  CHECK(g.points == 9);
  CHECK(g.exponent == Approx(1.5).epsilon(1e-10));
}

TEST_CASE("critical law: a state above its jamming point by u is found, and the exponent with it",
          "[scaling]") {
  // P = 0.5 (dphi + u)^1 with u = 4e-6: a plain log-log fit from the stored state bends.
  const std::vector<double> dphi = log_spaced(1e-6, 1e-1, 16);
  std::vector<double> p;
  for (double d : dphi)
    p.push_back(0.5 * (d + 4e-6));
  const PowerLawFit naive = fit_power_law(dphi, p);
  CHECK(std::abs(naive.exponent - 1.0) > 0.05);
  const PowerLawFit f = fit_critical_law(dphi, p, 2e-8, 2e-5);
  REQUIRE(f.ok);
  CHECK(f.offset == Approx(4e-6).epsilon(0.05)); // the scan's grid: 120 steps over 3 decades
  CHECK(f.exponent == Approx(1.0).margin(0.01));
  CHECK(f.exponent_error < 0.02);
  // Hertz-like, on the same points.
  for (std::size_t k = 0; k < dphi.size(); ++k)
    p[k] = 0.3 * std::pow(dphi[k] + 4e-6, 1.5);
  CHECK(fit_critical_law(dphi, p, 2e-8, 2e-5).exponent == Approx(1.5).margin(0.01));
}
