#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"

#include <string>

namespace bijam {

enum class DampingRegime {
  Paper,      // restitution-only contact damping (plus background damping while relaxing)
  Overdamped, // strong background damping, of order 1/t_c: quasi-static motion
};

struct DemSettings {
  double rate = 1e-4;             // peak compression rate eps_dot * t_c (dimensionless)
  double decompression_ratio = 2; // decompression this many times slower (the paper's 2:1)
  double restitution = 0.9;       // e in (0, 1]
  DampingRegime damping = DampingRegime::Paper;
  double background_damping = 0;  // in units of 1/t_c; 0: the regime's default
  int steps_per_collision = 50;   // dt = t_c / n
  double v0 = 1e-2;               // initial velocities uniform in [-v0, v0] (units d_L / t_c)
  double relax_kinetic_threshold = 1e-12; // stage II ends below this KE per particle
  double sample_dphi = 1e-4;      // trace spacing in phi along stages III and IV
};

// The paper's four-stage protocol (Supplemental Material, Sec. I).
RunResult run_dem(const RunRequest& request, const DemSettings& settings);

} // namespace bijam
