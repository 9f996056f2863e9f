#include "fire/second_transition.hpp"

#include <fmt/format.h>

namespace bijam {

std::size_t next_lower(const Trace& t, std::size_t index) {
  std::size_t best = index;
  for (std::size_t k = 0; k < t.states.size(); ++k)
    if (t.states[k].phi < t.states[index].phi &&
        (best == index || t.states[k].phi > t.states[best].phi))
      best = k;
  return best;
}

void refine_second_transition(QuasiStaticDriver& driver, RecordedBranch& branch,
                              const LocatorOptions& locator, double resolution,
                              const std::function<void(const std::string&)>& say) {
  const Transitions coarse = locate_transitions(branch.trace, locator);
  if (coarse.count == 0)
    return;
  LocatorOptions any_gap = locator;
  any_gap.min_gap = 0.0;
  any_gap.min_rise = 0.0;
  const Transitions candidate = locate_transitions(branch.trace, any_gap);
  if (!candidate.index_j2)
    return;
  const std::size_t upper = *candidate.index_j2;
  const std::size_t below = next_lower(branch.trace, upper);
  if (below == upper || branch.trace.states[below].phi < coarse.phi_j1)
    return;
  say(fmt::format("fire: bisecting phi_J2 in [{:.5f}, {:.5f}]", branch.trace.states[below].phi,
                  *candidate.phi_j2));
  const auto small_jammed = [&](const StateObservables& s) {
    return is_rigid(s, locator) && small_fraction_for_threshold(s, locator) >= locator.ns_threshold;
  };
  driver.bisect(branch, upper, branch.trace.states[below].phi, resolution, small_jammed);
}

} // namespace bijam
