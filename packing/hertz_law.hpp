#pragma once

#include "packing/pair_terms.hpp"

#include <cmath>

namespace bijam {

// F = (4/3) E* sqrt(R*) alpha^(3/2), U = (8/15) E* sqrt(R*) alpha^(5/2).
struct Hertz {
  double e_star = 1.0;

  static constexpr const char* name = "hertz";
  static constexpr const char* constant_name = "E_star";
  double constant() const { return e_star; }
  static constexpr const char* time_unit = "sqrt(m_L / (E_star d_L))";
  static constexpr double force_exponent = 1.5;
  // The paper's form psi = -sqrt(5) beta (approximate; the DEM calibrates it).
  static constexpr double closed_form_psi_per_beta = -2.2360679774997896964;
  // The gas below phi_J carries 3e-8 to 1.1e-7 (paper damping, default rate,
  // N = 256), and P ~ (0.33 (phi - phi_J))^(3/2), so 1e-6 lies about ten times
  // above the gas and 3e-4 in phi above phi_J, inside the 5e-4 over which n_L
  // collapses to zero.
  static constexpr double dem_pressure_threshold = 1e-6;

  PairTerms pair(double alpha, double reff) const {
    const double f = (4.0 / 3.0) * e_star * std::sqrt(reff * alpha) * alpha;
    return {f, 0.4 * f * alpha};
  }
  double secant_stiffness(double alpha, double reff) const {
    return (4.0 / 3.0) * e_star * std::sqrt(reff * alpha);
  }
  double tangent_stiffness(double alpha, double reff) const {
    return 2.0 * e_star * std::sqrt(reff * alpha);
  }
};

} // namespace bijam
