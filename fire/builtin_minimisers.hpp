#pragma once

#include "fire/minimiser.hpp"

#include <string>
#include <utility>
#include <vector>

namespace bijam::detail {

// The minimisers bijam ships with. The registry calls these itself the first
// time it is used: self-registering statics in a static library are dropped by
// the linker when nothing else in their object file is referenced, and their
// order of initialisation against the registry is unspecified.
using NamedFactory = std::pair<std::string, MinimiserFactory>;
std::vector<NamedFactory> fire2_minimisers();
std::vector<NamedFactory> nlopt_minimisers();

} // namespace bijam::detail
