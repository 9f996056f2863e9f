#include "dem/dem_backend.hpp"

#include "dem/dem_parameters.hpp"
#include "dem/dem_protocol.hpp"
#include "dem/dem_run.hpp"
#include "dem/dem_transitions.hpp"
#include "protocol/protocol_run.hpp"

namespace bijam {

RunResult run_dem(const RunRequest& request, const DemSettings& settings) {
  check_dem_settings(request, settings);
  const DemProtocol& protocol = dem_protocols().find(settings.protocol);
  ProtocolRun run(request, "dem");
  DemRun dem(run, settings);
  DemBranches b = protocol.run(dem);
  const double gas_pressure = locate_dem_transitions(dem, b.branches.at(b.located));
  capture_transition_states(dem, b);
  record_dem_parameters(dem, gas_pressure);
  record_dem_counters(dem);
  return run.finish(b.branches);
}

} // namespace bijam
