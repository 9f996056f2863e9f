#pragma once

#include "backbone/trace.hpp"
#include "packing/name_table.hpp"

#include <cstddef>
#include <optional>

namespace bijam {

enum class RigidityCriterion {
  Energy,   // minimised energy per particle above a threshold (FIRE)
  Pressure, // pressure above a threshold (DEM)
};

// The names of LocatorOptions::ns_of_all: "all" (N_S^c / N) or "species" (N_S^c / N_S).
inline constexpr NameTable<bool, 2> ns_normalisation_names{{{{false, "species"}, {true, "all"}}}};

struct LocatorOptions {
  RigidityCriterion criterion = RigidityCriterion::Energy;
  double energy_threshold = 1e-16; // per particle, reduced units
  double pressure_threshold = 1e-6;
  double ns_threshold = 0.6; // n_S*
  // Which n_S the threshold is compared with: the paper defines n_S = N_S^c / N
  // for this criterion (Supplemental Sec. II), so that is the default; the
  // per-species N_S^c / N_S is the alternative.
  bool ns_of_all = true; // named by ns_normalisation_names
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
};

bool is_rigid(const StateObservables& s, const LocatorOptions& opt);
// The n_S that opt.ns_threshold applies to.
double small_fraction_for_threshold(const StateObservables& s, const LocatorOptions& opt);

// Locates phi_J1 and phi_J2 on a trace (any order of states; read from high phi
// down, as along a decompression): phi_J1 is the lowest phi of the rigid stretch
// that starts at the highest phi; phi_J2 the lowest phi above phi_J1 from which
// n_S stays at or above n_S* up the branch, reported only if it lies min_gap above
// phi_J1, n_S at phi_J1 was below n_S*, and n_S rose by at least min_rise.
Transitions locate_transitions(const Trace& trace, const LocatorOptions& opt);

} // namespace bijam
