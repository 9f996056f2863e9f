#include "dem/contact_damping.hpp"

#include "packing/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <variant>

namespace bijam {

double force_exponent(const ContactLaw& law) {
  return contact_law_info(law).force_exponent;
}

double restitution_beta(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw InputError(fmt::format("restitution e = {} must lie in (0, 1]", e));
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double closed_form_psi(const ContactLaw& law, double e) {
  const double beta = restitution_beta(e);
  return contact_law_info(law).closed_form_psi_per_beta * beta;
}

namespace {

// x^p and x^((p-1)/2) without pow for the two laws bijam has.
struct ReducedForce {
  double p;
  double accel(double x, double v, double psi) const {
    const double xc = x > 0.0 ? x : 0.0;
    if (p == 1.0)
      return -xc - psi * v;
    if (p == 1.5) {
      const double s = std::sqrt(xc);
      return -xc * s - psi * std::sqrt(s) * v;
    }
    return -std::pow(xc, p) - psi * std::pow(xc, 0.5 * (p - 1.0)) * v;
  }
};

struct Phase {
  double x, v;
};

Phase rk4(const ReducedForce& f, Phase y, double h, double psi) {
  const double k1x = y.v, k1v = f.accel(y.x, y.v, psi);
  const double k2x = y.v + 0.5 * h * k1v, k2v = f.accel(y.x + 0.5 * h * k1x, k2x, psi);
  const double k3x = y.v + 0.5 * h * k2v, k3v = f.accel(y.x + 0.5 * h * k2x, k3x, psi);
  const double k4x = y.v + h * k3v, k4v = f.accel(y.x + h * k3x, k4x, psi);
  return {y.x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
          y.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

} // namespace

double reduced_restitution(double p, double psi) {
  const ReducedForce f{p};
  // The reduced collision lasts about pi (harmonic) to 3.2 (Hertz) undamped; the
  // step resolves the x^(1/4) damping near first and last touch.
  const double h = 2e-4;
  const double s_max = 1e3;
  Phase y{0.0, 1.0};
  for (double s = 0.0; s < s_max; s += h) {
    const Phase next = rk4(f, y, h, psi);
    if (next.x < 0.0 && s > 0.0) {
      // Locate the separation inside the last step: the restitution is the
      // speed at x = 0, not at the end of a step.
      double lo = 0.0, hi = h;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rk4(f, y, mid, psi).x < 0.0 ? hi : lo) = mid;
      }
      return -rk4(f, y, 0.5 * (lo + hi), psi).v;
    }
    if (next.v >= 0.0 && y.v < 0.0)
      return 0.0; // overdamped: creeps back to zero overlap without separating
    y = next;
  }
  return 0.0;
}

double calibrated_psi(const ContactLaw& law, double e) {
  restitution_beta(e); // validates e
  if (e == 1.0)
    return 0.0;
  const double p = force_exponent(law);
  // The closed forms are exact (harmonic) or within 1e-6 (Hertz, measured), so a
  // bracket around them closes in a few Illinois steps.
  const double guess = closed_form_psi(law, e);
  double lo = 0.9 * guess, hi = 1.1 * guess;
  double f_lo = reduced_restitution(p, lo) - e;
  double f_hi = reduced_restitution(p, hi) - e;
  while (f_lo < 0.0 && lo > 1e-300) {
    lo *= 0.5;
    f_lo = reduced_restitution(p, lo) - e;
  }
  while (f_hi > 0.0) {
    hi *= 2.0;
    if (hi > 1e4)
      throw InputError(fmt::format("restitution e = {} is too small to be calibrated", e));
    f_hi = reduced_restitution(p, hi) - e;
  }
  // e(psi) falls monotonically: f_lo >= 0 >= f_hi.
  int side = 0;
  for (int it = 0; it < 100 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f_mid = reduced_restitution(p, mid) - e;
    if (f_mid == 0.0)
      return mid;
    if (f_mid > 0.0) {
      lo = mid;
      f_lo = f_mid;
      if (side == 1)
        f_hi *= 0.5;
      side = 1;
    } else {
      hi = mid;
      f_hi = f_mid;
      if (side == -1)
        f_lo *= 0.5;
      side = -1;
    }
  }
  return 0.5 * (lo + hi);
}

double collision_time(const ContactLaw& law, double m_eff, double reff, double max_overlap) {
  const double p = force_exponent(law);
  const double energy =
      std::visit([&](const auto& l) { return l.pair(max_overlap, reff).energy; }, law);
  const double v = std::sqrt(2.0 * energy / m_eff);
  const double a = 1.0 / (p + 1.0);
  const double beta_fn = std::tgamma(a) * std::tgamma(0.5) / std::tgamma(a + 0.5);
  return 2.0 * max_overlap / v * a * beta_fn;
}

} // namespace bijam
