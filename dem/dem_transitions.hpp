#pragma once

#include "dem/dem_protocol.hpp"
#include "dem/dem_run.hpp"
#include "protocol/recorded_branch.hpp"

namespace bijam {

// Locates the transitions on `branch` into the run's result and returns the pressure of
// the colliding gas below phi_J1 (0 when no transition was found), warning when the
// pressure at phi_J1 does not stand clear of it.
double locate_dem_transitions(DemRun& dem, const RecordedBranch& branch);

// The full states at the transitions, from the configurations the located branch kept.
void capture_transition_states(DemRun& dem, const DemBranches& branches);

} // namespace bijam
