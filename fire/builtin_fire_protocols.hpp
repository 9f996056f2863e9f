#pragma once

#include "fire/fire_protocols.hpp"

namespace bijam::detail {

// The FIRE protocols bijam ships with, each a row in its own file. The table calls these
// itself on first use (a self-registering static in a static library is dropped by the
// linker when nothing else in its object file is referenced).
using NamedFireProtocol = NamedRegistry<FireProtocolEntry>::Named;
NamedFireProtocol decompress_protocol(); // fire/decompress_protocol.cpp
NamedFireProtocol quench_protocol();     // fire/quench_protocol.cpp

// In the order --protocol's messages list them.
inline constexpr NamedFireProtocol (*builtin_fire_protocols[])() = {
    &decompress_protocol,
    &quench_protocol,
};

} // namespace bijam::detail
