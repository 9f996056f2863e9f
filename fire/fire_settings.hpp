#pragma once

#include "fire/minimiser.hpp"
#include "packing/name_table.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>

namespace bijam {

// The built-in protocols, as C++ callers name them (FireSettings::protocol =
// FireProtocol::Quench). Decompress: the paper's (compress to phi_max, read phi_J on the way
// down, which anneals). Quench: O'Hern et al. 2003 (a random start minimised, then the current
// state compressed or decompressed in halving steps). The protocols themselves are rows of the
// protocol table (fire/fire_protocols.hpp), which also takes protocols of no enum value.
enum class FireProtocol { Decompress, Quench };
inline constexpr NameTable<FireProtocol, 2> fire_protocol_names{
    {{{FireProtocol::Decompress, "decompress"}, {FireProtocol::Quench, "quench"}}}};
const char* fire_protocol_name(FireProtocol p);

// Which protocol a run follows: a name in the protocol table, given as a name or, for a
// built-in one, as its FireProtocol value.
struct FireProtocolName {
  FireProtocolName(FireProtocol p) : name(fire_protocol_names.name(p)) {}
  FireProtocolName(std::string n) : name(std::move(n)) {}
  FireProtocolName(const char* n) : name(n) {}
  std::string name;
};

// The energy per disk, as a fraction of the rigidity threshold, below which a
// minimisation may stop and call the state unjammed.
inline constexpr double unjammed_floor_fraction = 0.5;

// The energy floor per disk a FIRE minimisation stops at: a descent whose energy has fallen
// below the rigidity threshold ends below it whatever it does next, so the state is unjammed
// and minimisation stops there (near phi_J an unjammed packing creeps down towards zero energy
// for tens of thousands of steps). Half the threshold leaves room for FIRE's small
// non-monotonic excursions.
inline double unjammed_energy_floor(const MinimiserSettings& s, double energy_threshold) {
  return std::max(s.energy_floor_per_particle, unjammed_floor_fraction * energy_threshold);
}

struct FireSettings {
  FireProtocolName protocol = FireProtocol::Decompress;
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

} // namespace bijam
