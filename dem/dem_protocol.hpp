#pragma once

#include "dem/dem_run.hpp"
#include "packing/named_registry.hpp"
#include "protocol/recorded_branch.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bijam {

// What a DEM protocol hands back to run_dem: its branches, in the order the run's traces
// list them, and the one the transitions are read on (recorded with dem.loc, so that its
// configurations are kept where a transition can fall).
struct DemBranches {
  std::vector<RecordedBranch> branches;
  std::size_t located = 0;
};

// A DEM protocol: the sequence of stages (dem/dem_stages.hpp) that takes the prepared
// system through its branches. run_dem does the rest, the same for every protocol:
// it prepares the system, locates the transitions on the branch named, measures the
// gas below phi_J1, captures the transition states and records the parameters.
struct DemProtocol {
  std::string summary;
  std::function<DemBranches(DemRun&)> run;
};

// The table DemSettings::protocol is looked up in: the built-in protocols
// (dem/builtin_dem_protocols.hpp), then any added at run time with add().
NamedRegistry<DemProtocol>& dem_protocols();

} // namespace bijam
