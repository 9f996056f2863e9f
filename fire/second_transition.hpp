#pragma once

#include "backbone/transitions.hpp"
#include "fire/quasistatic.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace bijam {

// The next-lower state below `index` on a branch (any order of states); `index`
// itself if there is none.
std::size_t next_lower(const Trace& t, std::size_t index);

// Bisects phi_J2 on `branch` to `resolution`: where n_S first crosses n_S* above
// the branch's phi_J1 (whatever min_gap and min_rise say, which the caller's
// locate_transitions applies afterwards), between that state and the one below.
void refine_second_transition(QuasiStaticDriver& driver, RecordedBranch& branch,
                              const LocatorOptions& locator, double resolution,
                              const std::function<void(const std::string&)>& say);

} // namespace bijam
