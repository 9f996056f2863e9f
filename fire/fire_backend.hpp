#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "fire/minimiser.hpp"

#include <string>

namespace bijam {

struct FireSettings {
  std::string minimiser = "fire";
  // Minimiser of the decompression branch and the bisections; empty: the same.
  // The decompression from one jammed state is what phi_J is read from, so
  // swapping only this one checks that phi_J does not depend on the minimiser.
  std::string decompression_minimiser;
  MinimiserSettings minimisation;
  double phi_step = 0.005;     // coarse step of the compression and decompression branches
  double j1_resolution = 1e-5; // bracket width on phi_J1 after bisection
  double j2_resolution = 1e-4; // bracket width on phi_J2 after bisection
};

// Quasi-static compress-and-minimise: phi_init -> phi0 (one affine jump and a
// minimisation), steps up to phi_max and back down to phi0 minimising at each,
// then bisection of phi_J1 (energy threshold) and phi_J2 (n_S threshold) on the
// decompression branch.
RunResult run_fire(const RunRequest& request, const FireSettings& settings);

} // namespace bijam
