#pragma once

#include "backends/backend.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace bijam {

// Backends register under a name, as minimisers do (fire/minimiser.hpp): a new
// one is its own file and one line in builtin_backends.hpp's list, or a
// register_backend call. False if the name is taken or the entry incomplete.
bool register_backend(Backend backend);
// Throws InputError naming the allowed backends for an unknown name.
const Backend& find_backend(std::string_view name);
// In registration order, the built-in ones first.
std::vector<const Backend*> backends();
std::vector<std::string> backend_names();

} // namespace bijam
