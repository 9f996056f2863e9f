#pragma once

#include "packing/pair_terms.hpp"

#include <concepts>
#include <string_view>

// What a contact law is, and how to write one. A law knows one pair and nothing else (the
// role HOOMD-blue's pair evaluators play): the loops that own the neighbours call it for
// every touching pair, with the overlap alpha > 0 and the effective radius
// R* = R_i R_j / (R_i + R_j), lengths in large-disk diameters. It holds no state beyond its
// constant, reads no file and knows no backend.
//
// A new law, for example a Hookean spring cut off at a largest overlap:
//   1. copy harmonic_law.hpp to hooke_cutoff_law.hpp and rename the struct;
//   2. pair(alpha, reff) returns the force magnitude F and the pair energy U, with
//      F = dU/dalpha exactly: the DEM integrates F and FIRE minimises U, and the two must be
//      one landscape (tests/test_contact_law_registry.cpp checks it by finite differences);
//   3. secant_stiffness = F / alpha (the viscous damping is built on it) and
//      tangent_stiffness = dF/dalpha (the Hessian's, for the response);
//   4. the static members below: its name on the command line, its constant's name and
//      value, the unit of the collision time, the force exponent, psi / beta where the
//      restitution has a closed form (0 where it has not) and the DEM's rigidity threshold;
//   5. add it to the std::variant in contact_law.hpp: one line. The force loops are
//      templated on the law and reached through std::visit, so nothing else changes.
namespace bijam {

template <class L>
concept PairLaw = std::default_initializable<L> &&
    requires(const L law, double alpha, double reff) {
  { law.pair(alpha, reff) } -> std::same_as<PairTerms>;
  { law.secant_stiffness(alpha, reff) } -> std::convertible_to<double>;
  { law.tangent_stiffness(alpha, reff) } -> std::convertible_to<double>;
  { law.constant() } -> std::convertible_to<double>;
  {std::string_view(L::name)};
  {std::string_view(L::constant_name)};
  {std::string_view(L::time_unit)};
  {double(L::force_exponent)};
  {double(L::closed_form_psi_per_beta)};
  {double(L::dem_pressure_threshold)};
};

} // namespace bijam
