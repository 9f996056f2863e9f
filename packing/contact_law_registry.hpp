#pragma once

#include "packing/named_registry.hpp"
#include "packing/pair_law.hpp"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

// The registry of contact laws, generic over the list of laws so that a test can
// register one of its own beside the built-in ones. A law is a small struct that
// knows one pair: the PairLaw concept (pair_law.hpp) says what it must have, with a
// guide to writing one, and every entry of the list is checked against it at compile
// time. The force loops are templated on it and reached through std::visit, once per loop.
namespace bijam {

// What a backend records and decides from a law, without knowing which it is.
struct ContactLawInfo {
  std::string name;          // "harmonic", "hertz", ...
  std::string constant_name; // "k", "E_star", ...
  double constant = 1.0;
  std::string time_unit; // the unit t_c is stated in
  double force_exponent = 1.0;
  double closed_form_psi_per_beta = 0.0;
  double dem_pressure_threshold = 0.0;
};

template <class Laws> struct LawRegistry;

template <PairLaw... Laws> struct LawRegistry<std::variant<Laws...>> {
  using Law = std::variant<Laws...>;

  static std::vector<std::string> names() { return {Laws::name...}; }

  // "a, b or c", for help texts and messages.
  static std::string names_text() { return bijam::names_text(names()); }

  // The law of that name with its default constant; throws InputError listing
  // the names otherwise. The only place a law's name is compared.
  static Law from_name(std::string_view name) {
    Law out;
    const bool found = ((name == Laws::name ? (out = Laws{}, true) : false) || ...);
    if (!found)
      throw_unknown_name("contact law", name, names_text());
    return out;
  }

  static ContactLawInfo info(const Law& law) {
    return std::visit(
        [](const auto& l) {
          using L = std::decay_t<decltype(l)>;
          return ContactLawInfo{L::name,
                                L::constant_name,
                                l.constant(),
                                L::time_unit,
                                L::force_exponent,
                                L::closed_form_psi_per_beta,
                                L::dem_pressure_threshold};
        },
        law);
  }
};

} // namespace bijam
