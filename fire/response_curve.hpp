#pragma once

#include "fire/quasistatic.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace bijam {

// n values from lo to hi, equally spaced in log (lo alone for n = 1).
std::vector<double> log_spaced(double lo, double hi, std::size_t n);

// The response of a stored state to compression: the stored state itself first
// (dphi = 0, the reference the response is measured from), then for each dphi the state at
// branch[index] (a transition state) compressed affinely to its phi + dphi and
// minimised, each from the stored state afresh (not from the previous point, so
// the points are independent and none inherits another's path). `small` adds, for
// every point, the small disks' sub-network (observe_small_subnetwork) to
// `small_trace`. Points at or above max_response_phi are left out. The driver is left at the last
// point. Disks overlap by a tenth of their size there: far outside any critical regime.
inline constexpr double max_response_phi = 0.99;

Trace response_above(QuasiStaticDriver& driver, const RecordedBranch& branch, std::size_t index,
                     const std::vector<double>& dphis, const std::string& name,
                     const NetworkOptions& network, Trace* small_trace = nullptr);

} // namespace bijam
