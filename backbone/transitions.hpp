#pragma once

#include "backbone/trace.hpp"
#include "packing/name_table.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <optional>

namespace bijam {

enum class RigidityCriterion {
  Energy,   // minimised energy per particle above a threshold (FIRE)
  Pressure, // pressure above a threshold (DEM)
};

// The names of LocatorOptions::ns_of_all: "all" (N_S^c / N) or "species" (N_S^c / N_S).
inline constexpr NameTable<bool, 2> ns_normalisation_names{{{{false, "species"}, {true, "all"}}}};

struct LocatorOptions {
  // A state is rigid when its backbone (the fields n_large, n_small, which follow
  // the network's rule) is a macroscopic cluster, the n_L jump of the paper (SM
  // Sec. II), and the mechanical signal confirms it.
  RigidityCriterion criterion = RigidityCriterion::Energy;
  // The backbone must hold at least this fraction of the large disks (of the small
  // ones when it holds no large disk, as without large disks): the midpoint of the
  // n_L jump. In a minimised trace n_L jumps from 0 to 0.90-1.00 at phi_J1 (84 FIRE
  // runs of the equivalence grid), so this changes nothing there; a DEM cluster
  // erodes over 1e-3 to 3e-3 in phi instead (paper damping, delta = 0.9, X_S =
  // 0.05: n_L 0.65 -> 0), leaving a few disks (a small disk in the void of three
  // touching large ones is already a 3-core) in the colliding gas below.
  double min_nl = 0.5;
  double energy_threshold = 1e-16; // per particle, reduced units
  double pressure_threshold = 1e-6;
  double ns_threshold = 0.6; // n_S*
  // Which n_S the threshold is compared with: per species, N_S^c / N_S, by
  // default. The paper's SM Sec. II writes N_S^c / N, but its own statements need
  // the per-species fraction: n_L1 >= 90 % together with n_S1 >= 70 % at delta >=
  // 0.6 (over N the two cannot sum above 1), and a second transition of the 50:50
  // mixture by number (N_S^c / N <= f_n = 0.5 < n_S* = 0.6). docs/definitions.md.
  bool ns_of_all = false; // named by ns_normalisation_names
  // phi_J2 must lie at least this far above phi_J1 to count as a second transition.
  // "Clearly above": five times the seed-to-seed spread of phi_J1 at N = 1000, so
  // the gradual rise of n_S through n_S* just above a single transition is not
  // taken for a second one (it crosses 2-3e-3 above phi_J1 in the 50:50 mixture).
  double min_gap = 5e-3;
  // n_S (in the normalisation of ns_of_all) must rise at least this much from
  // phi_J1 to phi_J2. The paper's second transition is "more than 10 % of small
  // particles" joining the jammed structure (n~_S = n_S2 - n_S1); without it a
  // mixture whose n_S at phi_J1 sits just under n_S* (delta = 0.5, X_S = 0.3:
  // 0.57 of all disks) would report a second transition for a rise of 0.03.
  double min_rise = 0.1;
  // n_S at phi_J1, as the second-transition rule uses it, is the median over the
  // states in [phi_J1, phi_J1 + ns1_window]: a DEM cluster erodes over its last
  // ~1e-3 in phi before it dissolves, and the n_S of one eroding sample is noise.
  // In a minimised trace the window holds the bisection states above phi_J1, all
  // the same contact network within the bracket.
  double ns1_window = 1e-3;
  // A branch counts as unjammed only after this many consecutive unjammed states,
  // so one noisy sample does not end it (1 is exact for minimised traces).
  std::size_t persistence = 1;
};

struct Transitions {
  int count = 0; // 0 (never jammed), 1 or 2
  double phi_j1 = 0.0;
  std::optional<double> phi_j2;
  std::size_t index_j1 = 0; // into the trace's states
  std::optional<std::size_t> index_j2;
  // n_S at phi_J1 as the rule compares it (median over ns1_window) and how many
  // states it was taken over; NaN and 0 without a first transition.
  double ns_j1 = std::numeric_limits<double>::quiet_NaN();
  std::size_t ns_j1_states = 0;
};

// The mechanical signal alone: energy or pressure above its threshold.
bool is_mechanically_rigid(const StateObservables& s, const LocatorOptions& opt);
// A backbone of at least min_nl of all disks, confirmed by the mechanical signal.
bool is_rigid(const StateObservables& s, const LocatorOptions& opt);
// The n_S that opt.ns_threshold applies to (opt.ns_of_all).
double small_fraction_for_threshold(const StateObservables& s, const LocatorOptions& opt);
// n_S at or above n_S*: the other flag the locator reads from each state.
bool small_disks_joined(const StateObservables& s, const LocatorOptions& opt);
// Everything locate_transitions reads of one state (rigid, small disks joined):
// each transition sits on a state whose neighbour along the trace differs from it
// in these, or on an end of the trace.
std::array<bool, 2> transition_flags(const StateObservables& s, const LocatorOptions& opt);

// phi_J1 as soon as a branch recorded from its top settles it: the rigid stretch
// that starts at the highest phi has been closed by `persistence` non-rigid states,
// so no state added below them can move phi_J1, n_S at phi_J1 or phi_J2 (all read
// above). nullopt while the stretch is open or when the top state is not rigid.
std::optional<double> settled_phi_j1(const Trace& trace, const LocatorOptions& opt);

// Locates phi_J1 and phi_J2 on a trace (any order of states; read from high phi
// down, as along a decompression): phi_J1 is the lowest phi of the rigid stretch
// that starts at the highest phi; phi_J2 the lowest phi above phi_J1 from which
// n_S stays at or above n_S* up the branch, reported only if it lies min_gap above
// phi_J1, n_S at phi_J1 was below n_S*, and n_S rose by at least min_rise.
Transitions locate_transitions(const Trace& trace, const LocatorOptions& opt);

} // namespace bijam
