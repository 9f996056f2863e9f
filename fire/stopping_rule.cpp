#include "fire/stopping_rule.hpp"

#include <fmt/format.h>

namespace bijam {

StoppingRule::StoppingRule(const MinimiserSettings& settings, std::size_t disks)
    : settings_(settings),
      energy_floor_(settings.energy_floor_per_particle * static_cast<double>(disks)) {}

StopTest StoppingRule::energy_test(const ForceSummary& forces, double tolerance) const {
  return {forces.energy < energy_floor_ ? StopReason::EnergyBelowFloor : StopReason::NotYet,
          tolerance};
}

StopTest StoppingRule::test(const ForceSummary& forces, double max_force) const {
  const double tolerance = force_tolerance_at(settings_, forces);
  if (max_force < tolerance)
    return {StopReason::ForceBelowTolerance, tolerance};
  return energy_test(forces, tolerance);
}

StopTest StoppingRule::test_squared(const ForceSummary& forces, double max_force2) const {
  const double tolerance = force_tolerance_at(settings_, forces);
  if (max_force2 < tolerance * tolerance)
    return {StopReason::ForceBelowTolerance, tolerance};
  return energy_test(forces, tolerance);
}

std::string StoppingRule::converged_status(const StopTest& stop, std::string_view where) const {
  if (stop.reason == StopReason::ForceBelowTolerance)
    return fmt::format("converged: max force below {:.3g} {}", stop.force_tolerance, where);
  return fmt::format("converged: energy per particle below {:.3g} {}",
                     settings_.energy_floor_per_particle, where);
}

} // namespace bijam
