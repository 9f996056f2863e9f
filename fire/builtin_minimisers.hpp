#pragma once

#include "fire/minimiser.hpp"
#include "packing/named_registry.hpp"

#include <vector>

namespace bijam::detail {

// The minimisers bijam ships with, a group per file. The registry (fire/minimiser.cpp) walks
// this list itself the first time it is used: self-registering statics in a static library
// are dropped by the linker when nothing else in their object file is referenced, and their
// order of initialisation against the registry is unspecified. A new minimiser is its own
// file with its group function, declared here, and one line in builtin_minimiser_groups.
using NamedFactory = NamedRegistry<MinimiserFactory>::Named;
std::vector<NamedFactory> fire2_minimisers();
std::vector<NamedFactory> nlopt_minimisers();

// In the order help texts and messages list them (by name, as they always were).
inline constexpr std::vector<NamedFactory> (*builtin_minimiser_groups[])() = {
    &fire2_minimisers,
    &nlopt_minimisers,
};

} // namespace bijam::detail
