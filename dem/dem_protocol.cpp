#include "dem/dem_protocol.hpp"

#include "dem/builtin_dem_protocols.hpp"

namespace bijam {

// Built on first use, so a lookup from any static initialiser or thread finds the
// built-in protocols already there.
NamedRegistry<DemProtocol>& dem_protocols() {
  static NamedRegistry<DemProtocol> registry("DEM protocol", detail::builtin_dem_protocols);
  return registry;
}

} // namespace bijam
