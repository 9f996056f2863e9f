#pragma once

#include "compare/crosscheck.hpp"

#include <string>

namespace bijam::app {

// A sweep file's table, or one run file as a one-point input, as the cross-checks
// (compare, equivalence) read them. Throws InputError for anything else.
CrosscheckSide read_side(const std::string& path);

} // namespace bijam::app
