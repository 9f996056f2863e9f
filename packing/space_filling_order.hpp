#pragma once

#include "packing/packing.hpp"

#include <cstdint>
#include <vector>

namespace bijam {

// Position of (x, y) along the Hilbert curve over a 2^bits x 2^bits grid of the
// box, 0 <= x, y < 2^bits.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits);

// The disk indices in the order the Hilbert curve over the box visits their
// (wrapped) positions; ties keep their index order.
std::vector<std::uint32_t> hilbert_order(const Packing& p);

// Relabels the disks: new disk k is old disk order[k], with its position, radius
// and species. The packing is the same set of disks; only the labels change.
void relabel_disks(Packing& p, const std::vector<std::uint32_t>& order);

} // namespace bijam
