#include "packing/contact_law.hpp"

namespace bijam {

ContactLaw contact_law_from_name(std::string_view name) {
  return ContactLaws::from_name(name);
}

std::string contact_law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(l.name); }, law);
}

ContactLawInfo contact_law_info(const ContactLaw& law) {
  return ContactLaws::info(law);
}

} // namespace bijam
