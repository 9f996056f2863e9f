#pragma once

#include "dem/dem_run.hpp"
#include "protocol/recorded_branch.hpp"

#include <functional>

namespace bijam {

// The stages a DEM protocol is made of, each named in the run's messages and its
// stage_<name>_* parameters.

// The random start compressed to phi0 at the compaction rate. The overlap guard waits for
// the next stage: the random start overlaps arbitrarily, and the energy it releases is
// what randomises it.
void compact_to_phi0(DemRun& dem, const char* stage);

// Relaxation at phi0 until the kinetic energy per disk is below its threshold, or the
// time limit (then dem.relaxed is false).
void relax_at_phi0(DemRun& dem, const char* stage);

// Whether a branch may end before its ramp does, asked at each recorded state with the
// branch's trace and the present phi.
using BranchSettled = std::function<bool(const Trace&, double phi)>;

// A cosine ramp of the box from l_from to l_to at peak rate `rate` (eps_dot t_c), recorded
// into `branch` every sample_dphi (its first state too, if it has none yet) until the ramp
// ends or `settled` says so.
void sweep_branch(DemRun& dem, const char* stage, RecordedBranch& branch, double l_from,
                  double l_to, double rate, const BranchSettled& settled);

} // namespace bijam
