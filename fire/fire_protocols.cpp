#include "fire/fire_protocols.hpp"

#include "fire/builtin_fire_protocols.hpp"

namespace bijam {

const char* fire_protocol_name(FireProtocol p) {
  return fire_protocol_names.name(p);
}

NamedRegistry<FireProtocolEntry>& fire_protocols() {
  static NamedRegistry<FireProtocolEntry> table("protocol", [] {
    std::vector<detail::NamedFireProtocol> rows;
    for (auto row : detail::builtin_fire_protocols)
      rows.push_back(row());
    return rows;
  });
  return table;
}

} // namespace bijam
