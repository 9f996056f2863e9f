#pragma once

#include "packing/packing.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bijam {

struct PairIndex {
  std::uint32_t i;
  std::uint32_t j;
};

// Verlet list of all pairs closer than r_i + r_j + skin, built with one cell grid
// per species sized for that species' diameter: a disk is looked up only in grids
// of disks at least as large as itself, so small disks never sweep cells sized
// for the large ones against each other, and the cost per disk stays flat as
// delta falls (the two-grid special case of Ogarko & Luding's hierarchical grid).
class NeighbourList {
public:
  explicit NeighbourList(double skin = 0.1);

  void build(const Packing& p);
  // Rebuilds if a contact might otherwise be missed; returns whether it rebuilt.
  bool update(const Packing& p);
  // True once the displacements since the last build, together with any affine
  // rescaling of the box, could have brought a pair from outside the list into contact.
  bool needs_rebuild(const Packing& p) const;

  // A new skin takes effect at the next update, which rebuilds.
  void set_skin(double skin);

  const std::vector<PairIndex>& pairs() const { return pairs_; }
  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }
  // Unique across all lists of the process: what was computed for one build of one
  // list (per-pair constants) is recognised by it, even after the list is gone.
  std::uint64_t build_id() const { return build_id_; }

private:
  double skin_;
  std::vector<PairIndex> pairs_;
  std::vector<double> reduced_at_build_; // positions / box at the last build
  double box_at_build_ = 0.0;
  double max_pair_range_ = 0.0; // 2 r_max
  std::size_t size_at_build_ = 0;
  std::size_t builds_ = 0;
  bool stale_ = false; // the skin changed since the last build
  std::uint64_t build_id_ = 0;
  // Scratch kept between builds so that rebuilding allocates nothing.
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_of_, first_of_;
  std::vector<double> wrapped_;
  std::vector<PairIndex> found_; // in the order the cells were swept
};

// Every pair closer than r_i + r_j + skin by the O(N^2) sweep: the reference the
// cell lists are tested against.
std::vector<PairIndex> brute_force_pairs(const Packing& p, double skin);

// The skin bijam uses unless told otherwise: a quarter of the small diameter,
// so the list stays short at small delta.
double default_skin(const Packing& p);

} // namespace bijam
