#pragma once

#include "backbone/state.hpp"
#include "backbone/transitions.hpp"
#include "dem/box_motion.hpp"
#include "dem/dem_settings.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "protocol/protocol_run.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace bijam {

// What one stage did, recorded as the run's stage_<name>_* parameters.
struct StageRecord {
  const char* name;
  double phi_start = 0.0, phi_end = 0.0;
  double duration = 0.0; // t_c
  std::size_t steps = 0;
  double dt = 0.0;             // t_c
  double drag = 0.0;           // 1/t_c
  std::size_t list_builds = 0; // neighbour-list rebuilds, the stage's other cost
};

// One DEM run as its stages see it: the request and settings, what follows from them
// (time scales, damping, the rigidity rule, the box sides at phi_init, phi0 and
// phi_max), the system being integrated, and what each stage did. The stages
// (dem/dem_stages.hpp) advance it; a protocol (dem/dem_protocol.hpp) is their sequence.
struct DemRun {
  // Prepares the system: the skeleton's packing moved in, with velocities uniform in
  // [-v0, v0] and no total momentum, the dashpot calibrated, the overlap guard armed.
  DemRun(ProtocolRun& run, const DemSettings& settings);

  ProtocolRun& run;
  const RunRequest& request;
  const DemSettings& settings;
  const ContactLaw& law;
  const double skin;
  const DemTimescales ts;
  const double tc;         // t_c in internal units
  const double dt;         // t_c_min / steps_per_collision, internal units
  const double psi;        // calibrated dashpot coefficient
  const double background; // 1/t_c
  const double relax_drag; // 1/t_c, stage II
  const LocatorOptions loc;
  const double l_init, l0, l_max; // box sides at phi_init, phi0 and phi_max
  DemSystem sys;
  std::vector<StageRecord> stages;
  bool relaxed = true; // stage II brought the kinetic energy below its threshold

  void say(const std::string& line) const { run.say(line); }
  StateObservables observe() const;
  // A stage starts: its name (in messages and parameters) and background drag (1/t_c).
  void begin_stage(const char* name, double drag);
  // The stage that began last ends after `steps` steps begun at time t_begin.
  void end_stage(std::size_t steps, double t_begin);
  // A cosine ramp starting now, in whole steps of at most dt, so it ends on its end
  // point: sets the time step and returns the count.
  std::size_t ramp_steps(CosineRamp& ramp);
};

} // namespace bijam
