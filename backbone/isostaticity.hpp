#pragma once

#include "backbone/state.hpp"

#include <cstddef>

namespace bijam {

// Maxwell's count on the backbone of a stored state: a jammed packing of N' disks in
// a periodic 2D box is isostatic with N_c = 2 N' - 1 contacts among them (2 N' - 2
// degrees of freedom once the two translations are removed, plus one for the box,
// i.e. the pressure). Fewer contacts mean the minimiser stopped before the last
// overlaps closed; more, a state some way above jamming.
struct Isostaticity {
  std::size_t disks = 0;     // N', disks in the backbone
  std::size_t contacts = 0;  // contacts with both ends in the backbone
  std::size_t isostatic = 0; // 2 N' - 1 (0 for an empty backbone)
  long excess() const { return static_cast<long>(contacts) - static_cast<long>(isostatic); }
};

// From the state's classes (the backbone under its rule) and its mean backbone
// coordination z_backbone = 2 N_c / N'.
Isostaticity isostaticity(const FullState& state);

} // namespace bijam
