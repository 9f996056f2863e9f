#include "packing/contact_law.hpp"

#include "packing/error.hpp"

#include <fmt/format.h>

namespace bijam {

ContactLaw contact_law_from_name(std::string_view name) {
  if (name == Harmonic::name)
    return Harmonic{};
  if (name == Hertz::name)
    return Hertz{};
  throw InputError(fmt::format("unknown contact law '{}': allowed are harmonic, hertz", name));
}

std::string contact_law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(l.name); }, law);
}

} // namespace bijam
