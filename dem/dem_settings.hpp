#pragma once

#include "dem/damping_regime.hpp"

#include <cstdint>
#include <string>

namespace bijam {

// Units: d_L = 1, m_L = 1 (mass proportional to area), the law's constant (k or
// E*) = 1; times and rates in t_c, the undamped head-on collision time of two
// large disks (Hertz: at a largest overlap of reference_strain d_L). Energies are
// in the law's units (k d_L^2, E* d_L^3), the same as the trace's elastic energy.
// The colliding gas's pressure is measured over [phi_J1 - bottom, phi_J1 - top]
// of the decompression branch, clear of the decay of the last contacts.
inline constexpr double gas_window_top = 0.002;
inline constexpr double gas_window_bottom = 0.012;

// The protocol a DemSettings names unless told otherwise: the paper's four stages.
inline constexpr const char* default_dem_protocol = "decompress";

struct DemSettings {
  // Which entry of the DEM's protocol table runs (dem/dem_protocol.hpp).
  std::string protocol = default_dem_protocol;
  // Peak compression rate eps_dot * t_c (dimensionless). Halving the default moves
  // the mean phi_J1 of the 50:50 mixture (Hertz, N = 1000, seeds 1-3, paper
  // damping) by +0.0012 (0.8455 -> 0.8467), under the 0.002 asked for, in about
  // 20 s per run on one core; 2e-4 -> 1e-4 moved it by +0.0001.
  // tests/test_dem_validation.cpp re-measures it.
  double rate = 1e-4;
  double decompression_ratio = 2; // decompression this many times slower (the paper's 2:1)
  double restitution = 0.9;       // e in (0, 1]
  DampingRegime damping = DampingRegime::Paper;
  // Drag -gamma_b m v on peculiar velocities, in units of 1/t_c; 0: the regime's
  // default (paper: none outside stage II; overdamped: 1 in every stage).
  double background_damping = 0;
  // dt = t_c / n. 25 keeps the restitution within 0.24 % of e = 0.9 (0.85 % at e = 0.5) at
  // overlaps up to 10 % of r_i + r_j (bench_dem_restitution), above the 3 % the
  // protocol reaches; halving dt moves the mean phi_J1 by -0.00044 +- 0.00030 (50:50)
  // and +0.00009 +- 0.00108 (delta 0.15, X_S 0.1), 16 seeds each (bench/PERFORMANCE.md).
  // 64 bits wide, so that --dt-factor parses into it whole and its range is checked here.
  std::int64_t steps_per_collision = 25;
  double v0 = 1e-2; // initial velocities uniform in [-v0, v0] (units d_L / t_c)
  double relax_kinetic_threshold = 1e-12; // stage II ends below this KE per disk (law units)
  double sample_dphi = 1e-4;              // trace spacing in phi along stages III and IV
  // Stage IV ends this far below phi_J1 once the trace has settled it (the rigid
  // stretch closed by `persistence` unjammed samples): nothing recorded further
  // down can move either transition, and the margin holds the gas-pressure window
  // (0.002-0.012 below phi_J1) and room for re-analysis under other definitions.
  // 0 decompresses all the way to phi0.
  double decompression_margin = 0.02;

  // Rates are eps_dot = |dL/dt| / L(phi0), peak values of the cosine ramps.
  double compaction_rate = 1e-3; // stage I (phi_init -> phi0) peak rate
  // Background damping of the paper regime while relaxing (stage II), 1/t_c; the
  // overdamped regime uses its background damping in every stage.
  double relax_damping = 0.1;
  double relax_max_time = 1e5; // stage II gives up (converged = false) after this, in t_c
  // Collision times (and so dt) are taken at a largest overlap of this fraction of
  // the pair's contact distance r_i + r_j (Hertz; harmonic ones do not depend on it).
  double reference_strain = 0.1;
  // Stop (DemInstability) once an overlap exceeds this fraction of the smaller
  // diameter of its pair, from stage II on; 0 disables it. Stage I starts from a
  // random configuration whose overlaps are arbitrary by construction. At 1 the
  // smaller disk lies wholly inside the larger, where the contact law's geometry
  // is gone; below it the guard also stops sound runs: at delta 0.1 a small disk
  // struck in a rearrangement near phi_max reaches half its diameter (0.53 at
  // phi 0.946, X_S 0.05, seed 6 of the portable build) while the integration
  // stays smooth, the step having been sized for overlaps of a tenth of r_i + r_j.
  double overlap_guard = 1.0;
  // Rigidity on the decompression branch: pressure above this (law units, force
  // per length); 0 takes the law's default (dem_default_pressure_threshold).
  double pressure_threshold = 0;
  // Consecutive unjammed samples that end the rigid stretch: a rearrangement can
  // dip the pressure of a jammed packing below the threshold for a sample or two.
  int persistence = 3;
};

} // namespace bijam
