#pragma once

#include "dem/dem_run.hpp"

namespace bijam {

// Every parameter the run used, with what it derived and what each stage did, into the
// run's result (after the skeleton's header); gas_pressure is the colliding gas's
// below phi_J1 (locate_dem_transitions).
void record_dem_parameters(DemRun& dem, double gas_pressure);

// The step and force-evaluation counts and whether the run converged (stage II relaxed),
// with the warning of one that did not.
void record_dem_counters(DemRun& dem);

} // namespace bijam
