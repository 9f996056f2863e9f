#pragma once

#include "packing/pair_terms.hpp"

namespace bijam {

// F = k alpha, U = k alpha^2 / 2.
struct Harmonic {
  double k = 1.0;

  static constexpr const char* name = "harmonic";
  static constexpr const char* constant_name = "k";
  double constant() const { return k; }
  // The unit of time the DEM's collision time t_c is stated in.
  static constexpr const char* time_unit = "sqrt(m_L / k)";
  // F ~ alpha^p: what the DEM's reduced collision (and so its damping) depends on.
  static constexpr double force_exponent = 1.0;
  // psi = this * beta gives restitution e exactly for the linear dashpot.
  static constexpr double closed_form_psi_per_beta = -2.0;
  // DEM rigidity on decompression: the colliding gas below phi_J carries 1e-6 to
  // 3e-6 (paper damping, default rate, N = 256), and P ~ 0.5 (phi - phi_J), so
  // 2e-5 lies about ten times above the gas and 4e-5 in phi above where the
  // pressure extrapolates to zero.
  static constexpr double dem_pressure_threshold = 2e-5;

  PairTerms pair(double alpha, double /*reff*/) const {
    return {k * alpha, 0.5 * k * alpha * alpha};
  }
  // k_n = F / alpha, the stiffness the viscous damping is built on.
  double secant_stiffness(double /*alpha*/, double /*reff*/) const { return k; }
  double tangent_stiffness(double /*alpha*/, double /*reff*/) const { return k; }
};

} // namespace bijam
