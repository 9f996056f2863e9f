#pragma once

#include "backends/backend.hpp"

namespace bijam::detail {

// The backends bijam ships with, each in its own file. The registry calls these
// itself on first use (a self-registering static in a static library is dropped
// by the linker when nothing else in its object file is referenced).
Backend fire_backend();
Backend dem_backend();

inline constexpr Backend (*builtin_backends[])() = {&fire_backend, &dem_backend};

} // namespace bijam::detail
