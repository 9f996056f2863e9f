#include "fire/quench_protocol.hpp"

#include <cmath>
#include <fmt/format.h>

namespace bijam {

double QuenchBracket::phi_j() const {
  return bracketed ? 0.5 * (phi_jammed + phi_unjammed) : std::numeric_limits<double>::quiet_NaN();
}

QuenchBracket quench_bracket(QuasiStaticDriver& driver, RecordedBranch& walk,
                             const QuenchSteps& steps,
                             const std::function<bool(const StateObservables&)>& jammed) {
  QuenchBracket b;
  const auto note = [&](std::size_t index) {
    const StateObservables& s = walk.trace.states[index];
    if (jammed(s)) {
      b.phi_jammed = s.phi;
      b.index_jammed = index;
      return true;
    }
    b.phi_unjammed = s.phi;
    return false;
  };
  bool is_jammed = note(walk.trace.states.size() - 1);
  double step = steps.first_step;
  double phi = walk.trace.states.back().phi;
  while (true) {
    // Both seen, and only a switch can have brought them this close.
    if (std::isfinite(b.phi_jammed) && std::isfinite(b.phi_unjammed) &&
        std::abs(b.phi_jammed - b.phi_unjammed) < steps.resolution) {
      b.bracketed = true;
      b.stop_reason = fmt::format("bracketed to {:.3g} after {} switches",
                                  std::abs(b.phi_jammed - b.phi_unjammed), b.switches);
      return b;
    }
    if (b.steps >= steps.max_steps) {
      b.stop_reason = fmt::format("no bracket after {} minimisations", b.steps);
      return b;
    }
    const double next = is_jammed ? phi - step : phi + step;
    if (!(next > steps.phi_low && next < steps.phi_high)) {
      b.stop_reason =
          is_jammed ? fmt::format("still jammed at phi = {:.6f}, the lowest allowed", phi)
                    : fmt::format("never jammed up to phi = {:.6f}, the highest allowed", phi);
      return b;
    }
    walk.add(driver.relax_at(next), driver.packing());
    ++b.steps;
    phi = next;
    const bool now = note(walk.trace.states.size() - 1);
    if (now != is_jammed) {
      ++b.switches;
      step *= 0.5;
    }
    is_jammed = now;
  }
}

} // namespace bijam
