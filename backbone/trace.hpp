#pragma once

#include "backbone/state.hpp"

#include <string>
#include <vector>

namespace bijam {

// The ordered states along one branch ("compression", "decompression", ...).
struct Trace {
  std::string branch;
  std::vector<StateObservables> states;
};

} // namespace bijam
