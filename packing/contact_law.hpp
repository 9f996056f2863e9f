#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <variant>

namespace bijam {

// A contact law knows one pair: given the overlap alpha > 0 and the effective
// radius R* = R_i R_j / (R_i + R_j) it returns the repulsive force magnitude and
// the pair energy. Both backends and every observable go through these, so the
// DEM elastic force is exactly minus the gradient of the energy FIRE minimises.
struct PairTerms {
  double force;
  double energy;
};

// F = k alpha, U = k alpha^2 / 2.
struct Harmonic {
  double k = 1.0;
  static constexpr const char* name = "harmonic";
  PairTerms pair(double alpha, double /*reff*/) const {
    return {k * alpha, 0.5 * k * alpha * alpha};
  }
  // k_n = F / alpha, the stiffness the viscous damping is built on.
  double secant_stiffness(double /*alpha*/, double /*reff*/) const { return k; }
  double tangent_stiffness(double /*alpha*/, double /*reff*/) const { return k; }
};

// F = (4/3) E* sqrt(R*) alpha^(3/2), U = (8/15) E* sqrt(R*) alpha^(5/2).
struct Hertz {
  double e_star = 1.0;
  static constexpr const char* name = "hertz";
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

using ContactLaw = std::variant<Harmonic, Hertz>;

// "harmonic" or "hertz"; throws InputError otherwise.
ContactLaw contact_law_from_name(std::string_view name);
std::string contact_law_name(const ContactLaw& law);

} // namespace bijam
