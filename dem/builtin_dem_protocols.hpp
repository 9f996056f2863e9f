#pragma once

#include "dem/dem_protocol.hpp"

#include <vector>

namespace bijam::detail {

// The DEM protocols bijam ships with, each in its own file. The registry calls this
// itself on first use (a self-registering static in a static library is dropped by the
// linker when nothing else in its object file is referenced). A new protocol: its file
// and one line here. Named dem_*: fire/builtin_fire_protocols.hpp declares FIRE's rows in
// the same namespace.
DemProtocol dem_decompress_protocol(); // dem/decompress_protocol.cpp

inline std::vector<NamedRegistry<DemProtocol>::Named> builtin_dem_protocols() {
  return {
      {"decompress", dem_decompress_protocol()},
  };
}

} // namespace bijam::detail
