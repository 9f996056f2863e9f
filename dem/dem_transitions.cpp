#include "dem/dem_transitions.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <vector>

namespace bijam {

namespace {

// Below phi_J1 the disks still collide, and those collisions carry an elastic
// pressure of their own, which grows with the kinetic energy the run leaves in
// them (faster rates, weaker damping). phi_J1 is read where the rigid cluster
// dissolves, so this gas does not move it; but the pressure only confirms the
// cluster where it stands clear of the gas. The gas level is the median
// pressure over [phi_J1 - 0.012, phi_J1 - 0.002], clear of the decay of the
// last contacts.
double gas_pressure_below(const Trace& trace, double phi_j1) {
  std::vector<double> gas;
  for (const StateObservables& st : trace.states)
    if (st.phi <= phi_j1 - gas_window_top && st.phi >= phi_j1 - gas_window_bottom)
      gas.push_back(st.pressure);
  if (gas.empty())
    return 0.0;
  std::nth_element(gas.begin(), gas.begin() + gas.size() / 2, gas.end());
  return gas[gas.size() / 2];
}

} // namespace

double locate_dem_transitions(DemRun& dem, const RecordedBranch& branch) {
  RunResult& out = dem.run.result();
  dem.run.locate(branch.trace, dem.loc);
  if (out.transitions.count == 0)
    return 0.0;
  const double gas_pressure = gas_pressure_below(branch.trace, out.transitions.phi_j1);
  const double p_j1 = branch.trace.states[out.transitions.index_j1].pressure;
  if (!(p_j1 > 3.0 * gas_pressure))
    out.warnings.push_back(fmt::format(
        "the pressure at phi_J1 ({:.3g}) is within a factor 3 of the colliding gas just "
        "below it ({:.3g}): the mechanical signal does not confirm the rigid cluster; use a "
        "lower rate or the overdamped regime",
        p_j1, gas_pressure));
  return gas_pressure;
}

void capture_transition_states(DemRun& dem, const DemBranches& b) {
  Packing placed = dem.sys.packing();
  dem.run.capture(b.branches, {b.located, b.located},
                  [&](const RecordedBranch& branch, std::size_t index) -> const Packing* {
                    if (!branch.kept(index))
                      return nullptr;
                    placed.pos = branch.positions[index];
                    placed.box = branch.boxes[index];
                    placed.wrap();
                    return &placed;
                  });
}

} // namespace bijam
