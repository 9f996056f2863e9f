#pragma once

#include "backbone/run_request.hpp"
#include "dem/dem_settings.hpp"

namespace bijam {

// The DEM owns the ranges of its settings; the command line only parses them
// (backends/dem_entry.cpp). Both throw InputError with one line.

// Everything run_dem would reject, checked before any work: the phi order, each
// setting's range and the protocol's name.
void check_dem_settings(const RunRequest& request, const DemSettings& settings);

// What a run from the command line or a grid file is held to: first the bounds that keep
// every run finite (a rate slower than 1e-8 / t_c, a sample spacing under 1e-6, a step
// count outside [10, 100000]), named by their options, then check_dem_settings.
void check_dem_options(const RunRequest& request, const DemSettings& settings);

} // namespace bijam
