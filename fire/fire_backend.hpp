#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "fire/minimiser.hpp"
#include "packing/name_table.hpp"

#include <cstddef>
#include <string>

namespace bijam {

// How phi_J is approached. Decompress: the paper's (compress to phi_max, read phi_J
// on the way down, which anneals). Quench: O'Hern et al. 2003 (a random start
// minimised, then the current state compressed or decompressed in halving steps).
enum class FireProtocol { Decompress, Quench };
inline constexpr NameTable<FireProtocol, 2> fire_protocol_names{
    {{{FireProtocol::Decompress, "decompress"}, {FireProtocol::Quench, "quench"}}}};
const char* fire_protocol_name(FireProtocol p);
// Throws InputError naming the allowed protocols.
FireProtocol fire_protocol_from_name(const std::string& name);

// The energy per disk, as a fraction of the rigidity threshold, below which a
// minimisation may stop and call the state unjammed.
inline constexpr double unjammed_floor_fraction = 0.5;

struct FireSettings {
  FireProtocol protocol = FireProtocol::Decompress;
  std::string minimiser = "fire";
  // Minimiser of the decompression branch and the bisections; empty: the same.
  // The decompression from one jammed state is what phi_J is read from, so
  // swapping only this one checks that phi_J does not depend on the minimiser.
  std::string decompression_minimiser;
  // Relative force tolerance 1e-5 (MinimiserSettings): with the absolute 1e-11,
  // Hertz J1 states lacked 11-18 of the 2N' - 1 contacts of an isostatic
  // backbone (mean over 10 seeds, N = 1000, three mixtures; up to 44); with 1e-5
  // all 30 are isostatic or above, phi_J1 moves by less than its standard error,
  // and a run costs 7-28 % more force evaluations (docs/definitions.md).
  MinimiserSettings minimisation{.relative_force_tolerance = 1e-5};
  double phi_step = 0.005;     // coarse step of the compression and decompression branches
  double j1_resolution = 1e-5; // bracket width on phi_J1 after bisection
  double j2_resolution = 1e-4; // bracket width on phi_J2 after bisection
  // Quench: the first step in phi (halved at every jammed/unjammed switch) and the
  // most minimisations the bracketing may take (it stops there, unbracketed).
  double quench_step = 1e-2;
  std::size_t quench_max_steps = 4000;
  // Quench: look for the second transition above phi_J1 (a quasi-static compression
  // of the J1 state to phi_max); false stops at phi_J1, as the literature's protocol.
  bool quench_second_transition = true;
  // Response above each transition: this many log-spaced dphi in [above_min,
  // above_max], each a fresh minimisation from the stored transition state
  // (traces "above_J1", "above_J2"); 0 measures none.
  std::size_t above_points = 0;
  double above_min = 1e-6;
  double above_max = 1e-1;
};

// Quasi-static compress-and-minimise. Decompress: phi_init -> phi0 (one affine jump and a
// minimisation), steps up to phi_max and back down to phi0 minimising at each,
// then bisection of phi_J1 (energy threshold) and phi_J2 (n_S threshold) on the
// decompression branch. Quench: see fire/quench_protocol.hpp.
RunResult run_fire(const RunRequest& request, const FireSettings& settings);

} // namespace bijam
