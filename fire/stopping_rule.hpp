#pragma once

#include "fire/minimiser.hpp"

#include <cstddef>
#include <string>
#include <string_view>

// When a minimisation has converged: one rule for every minimiser, as LAMMPS' Min owns it for
// every style. A state is converged when max_i |F_i| is below the force tolerance of the state
// (force_tolerance_at: relative or absolute, never below the floor) or, failing that, when its
// energy per disk is below the floor of MinimiserSettings. A new minimiser asks this rule and
// words its stop with converged_status, so every minimiser stops, and says why, alike.
namespace bijam {

enum class StopReason { NotYet, ForceBelowTolerance, EnergyBelowFloor };

struct StopTest {
  StopReason reason = StopReason::NotYet;
  double force_tolerance = 0.0; // the tolerance of the state tested
  bool converged() const { return reason != StopReason::NotYet; }
};

class StoppingRule {
public:
  StoppingRule(const MinimiserSettings& settings, std::size_t disks);

  // The state of these force totals and largest per-disk force max_i |F_i|.
  StopTest test(const ForceSummary& forces, double max_force) const;
  // The same from max_i |F_i|^2, against the tolerance squared: FIRE's sweep keeps squared
  // norms, and a square root per step would change which states it accepts in the last bit
  // (sqrt(m2) < t and m2 < t * t differ where t * t rounds), so each keeps its arithmetic.
  StopTest test_squared(const ForceSummary& forces, double max_force2) const;

  // "converged: max force below 1e-11 <where>" or "converged: energy per particle below ...".
  std::string converged_status(const StopTest& stop, std::string_view where) const;

private:
  StopTest energy_test(const ForceSummary& forces, double tolerance) const;

  const MinimiserSettings& settings_;
  double energy_floor_; // total, over the disks
};

} // namespace bijam
