#pragma once

#include "backbone/trace.hpp"
#include "backbone/transitions.hpp"
#include "packing/packing.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace bijam {

// One branch as a backend records it: its trace, and the configurations (positions,
// box, kinetic energy) a transition state can be captured from or a bisection
// restarted from. Slots are by state index; a slot not kept is empty.
//
// A quasi-static branch keeps every configuration (a bisection restarts from any
// state). A dynamic branch samples thousands of states, so it keeps only those a
// transition can sit on: the locator puts each transition on a state whose
// neighbour along the trace differs from it in transition_flags(), or on an end
// of the trace, so keeping exactly those lets every transition state be captured
// without storing every sample. The flags are the locator's own, so the two
// cannot disagree.
struct RecordedBranch {
  Trace trace;
  std::vector<std::vector<double>> positions;
  std::vector<double> boxes;
  std::vector<double> kinetic;

  RecordedBranch() = default;
  // Keeps every configuration.
  explicit RecordedBranch(std::string branch);
  // Keeps only the configurations a transition under `locator` can sit on.
  RecordedBranch(std::string branch, const LocatorOptions& locator);
  // Keeps the trace and no configuration.
  static RecordedBranch trace_only(std::string branch);

  void add(const StateObservables& s, const Packing& p, double kinetic_energy = 0.0);
  bool kept(std::size_t index) const {
    return index < positions.size() && !positions[index].empty();
  }

private:
  bool keep_none_ = false;
  std::optional<LocatorOptions> only_at_flag_changes_;
  std::array<bool, 2> last_flags_{};
  bool last_changed_ = false; // the newest state's flags differ from its predecessor's
  std::vector<double> spare_; // a released slot's storage, reused
};

} // namespace bijam
