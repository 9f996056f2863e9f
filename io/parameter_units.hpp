#pragma once

#include <string>
#include <string_view>

namespace bijam {

// The units of a run parameter (the /parameters attributes, io/run_record.hpp), in
// bijam's units: d_L the large diameter, F_0 the contact law's force unit, t_c the
// DEM's collision time (itself in the t_c_unit parameter's unit); "1" for a pure
// number, "count", "flag", "index" or "text" for the rest. Empty for a key no
// backend writes, so a test can require every written key to have one. A pressure's unit
// depends on the run's dimension (F_0/d_L in 2D, F_0/d_L^2 in 3D); the contact constants' do
// not (k = F_0 / d_L and E* = F_0 / d_L^2 in both, the laws being the same).
std::string parameter_units(std::string_view key, int dimension = 2);

} // namespace bijam
