#pragma once

#include <string>
#include <string_view>

namespace bijam {

// The units of a run parameter (the /parameters attributes, io/run_record.hpp), in
// bijam's units: d_L the large diameter, F_0 the contact law's force unit, t_c the
// DEM's collision time (itself in the t_c_unit parameter's unit); "1" for a pure
// number, "count", "flag", "index" or "text" for the rest. Empty for a key no
// backend writes, so a test can require every written key to have one.
std::string parameter_units(std::string_view key);

} // namespace bijam
