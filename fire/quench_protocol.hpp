#pragma once

#include "fire/quasistatic.hpp"

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>

// The protocol of O'Hern, Silbert, Liu and Nagel (PRE 68, 011306, 2003): from a
// minimised random start, the *current* minimised state is compressed when it is
// unjammed and decompressed when it is jammed, by a step that is halved at every
// switch between the two, until the last jammed and the last unjammed packing
// fractions lie closer than a resolution. Unlike the paper's protocol it never
// visits phi far above phi_J, so it does not anneal the packing. Its row of the FIRE
// protocol table (`--protocol quench`, fire/fire_protocols.hpp) walks with quench_bracket from
// a random start at phi0 and, above phi_J1, compresses the J1 state quasi-statically to
// phi_max to look for the second transition.
namespace bijam {

struct QuenchSteps {
  double first_step = 1e-2;
  double resolution = 1e-5; // stop when |phi_jammed - phi_unjammed| is below this
  // The walk stops, unbracketed, before leaving (phi_low, phi_high) or after
  // max_steps minimisations, so no setting makes it endless.
  double phi_low = 0.0;
  double phi_high = 1.0;
  std::size_t max_steps = 4000;
};

struct QuenchBracket {
  bool bracketed = false;
  // The most recent jammed and unjammed packing fractions of the walk.
  double phi_jammed = std::numeric_limits<double>::quiet_NaN();
  double phi_unjammed = std::numeric_limits<double>::quiet_NaN();
  std::optional<std::size_t> index_jammed; // in the walk: the state at phi_jammed
  std::size_t steps = 0;                   // minimisations after the start
  std::size_t switches = 0;
  std::string stop_reason; // why it stopped, in words

  // The bracket's middle (NaN unless bracketed).
  double phi_j() const;
};

// Walks from the driver's current state, which must be minimised and recorded as
// the last state of `walk`; every state visited is appended to `walk`.
QuenchBracket quench_bracket(QuasiStaticDriver& driver, RecordedBranch& walk,
                             const QuenchSteps& steps,
                             const std::function<bool(const StateObservables&)>& jammed);

} // namespace bijam
