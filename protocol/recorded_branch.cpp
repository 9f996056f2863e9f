#include "protocol/recorded_branch.hpp"

#include <utility>

namespace bijam {

RecordedBranch::RecordedBranch(std::string branch) {
  trace.branch = std::move(branch);
}

RecordedBranch::RecordedBranch(std::string branch, const LocatorOptions& locator)
    : only_at_flag_changes_(locator) {
  trace.branch = std::move(branch);
}

RecordedBranch RecordedBranch::trace_only(std::string branch) {
  RecordedBranch b(std::move(branch));
  b.keep_none_ = true;
  return b;
}

void RecordedBranch::add(const StateObservables& s, const Packing& p, double kinetic_energy) {
  const std::size_t index = trace.states.size();
  trace.states.push_back(s);
  if (keep_none_) {
    positions.emplace_back();
    boxes.push_back(p.box);
    kinetic.push_back(kinetic_energy);
    return;
  }
  if (only_at_flag_changes_) {
    const std::array<bool, 2> flags = transition_flags(s, *only_at_flag_changes_);
    const bool changed = index > 0 && flags != last_flags_;
    // The previous state is released unless it is the first, its flags differ
    // from its predecessor's, or this state's differ from its own.
    const std::size_t previous = index - 1;
    if (index > 1 && !last_changed_ && !changed && !positions[previous].empty()) {
      spare_ = std::move(positions[previous]);
      positions[previous] = {};
    }
    last_flags_ = flags;
    last_changed_ = changed;
  }
  std::vector<double> slot = std::move(spare_);
  spare_ = {};
  slot.assign(p.pos.begin(), p.pos.end());
  positions.push_back(std::move(slot));
  boxes.push_back(p.box);
  kinetic.push_back(kinetic_energy);
}

} // namespace bijam
