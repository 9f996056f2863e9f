#pragma once

#include "backends/backend.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace bijam {

// Backends register under a name in the one registry (packing/named_registry.hpp), as
// minimisers do: a new one is its own file and one line in builtin_backends.hpp's list, or a
// register_backend call. False if the name is empty or taken or the entry has no run.
bool register_backend(Backend backend);
// Throws InputError "unknown backend 'x': allowed are fire, dem or ..." for an unknown name.
const Backend& find_backend(std::string_view name);
// In registration order, the built-in ones first.
std::vector<const Backend*> backends();
std::vector<std::string> backend_names();

} // namespace bijam
