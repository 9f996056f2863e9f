#pragma once

#include "packing/contact_law_registry.hpp"
#include "packing/harmonic_law.hpp"
#include "packing/hertz_law.hpp"
#include "packing/pair_terms.hpp"

#include <string>
#include <string_view>
#include <vector>

// The contact laws both backends and every observable use, so that the DEM
// elastic force is exactly minus the gradient of the energy FIRE minimises.
// Adding a law: one header beside harmonic_law.hpp, its #include here and its
// name in the list below; nothing else names a law.
namespace bijam {

using ContactLaw = std::variant<Harmonic, Hertz>; // the registration: one entry per law
using ContactLaws = LawRegistry<ContactLaw>;

// The law of that name; throws InputError naming the allowed laws otherwise.
ContactLaw contact_law_from_name(std::string_view name);
std::string contact_law_name(const ContactLaw& law);
ContactLawInfo contact_law_info(const ContactLaw& law);

} // namespace bijam
