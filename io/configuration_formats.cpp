#include "io/configuration_formats.hpp"

#include "io/builtin_configuration_formats.hpp"

namespace bijam {

NamedRegistry<ConfigurationFormatEntry>& configuration_formats() {
  static NamedRegistry<ConfigurationFormatEntry> table("configuration format", [] {
    std::vector<detail::NamedConfigurationFormat> entries;
    for (auto entry : detail::builtin_configuration_formats)
      entries.push_back(entry());
    return entries;
  });
  return table;
}

} // namespace bijam
