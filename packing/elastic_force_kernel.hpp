#pragma once

#include "packing/contact_law.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/packing.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace bijam {

struct ForceSummary {
  double energy = 0.0;      // total elastic energy
  double virial = 0.0;      // sum over contacts of F_ij |r_ij|
  std::size_t contacts = 0; // overlapping pairs
  double max_overlap = 0.0;
};

// Per-pair results of the first pass of pair_forces_into, kept between calls so
// that a minimisation allocates only once, and the per-pair constants (r_i + r_j,
// R*, the damping's pair constant) of the pairs they were computed for: loaded
// contiguously, they spare the loop two gathers and a division per pair. The
// constants are computed once per Verlet list build and copied out for each set
// of near pairs.
struct PairScratch {
  std::vector<double> fx, fy, energy, virial, overlap;
  std::vector<double> rsum, reff, pair_constant; // per near pair
  std::uint64_t list_build_id = 0;               // NeighbourList::build_id of the near pairs
  std::vector<double> verlet_rsum, verlet_reff, verlet_pair_constant; // per Verlet pair
  std::uint64_t verlet_build_id = 0; // NeighbourList::verlet_build_id of those
};

// What the minimisers see: the elastic force alone. A damped force loop (DEM)
// passes a policy with damped = true,
//   double pair_constant(r_i, r_j), computed once per pair and list build, and
//   double coefficient(const Law&, alpha, reff, pair_constant, separating, touching),
// the dashpot coefficient gamma of one pair given the rate d|r_ij|/dt at which it
// separates; it must be branch-free (selects, not jumps) to keep the loop SIMD.
struct Undamped {
  static constexpr bool damped = false;
  double strain_rate = 0.0;
};

namespace detail {

#ifdef BIJAM_AVX2_CLONES
#define BIJAM_PAIR_LOOP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BIJAM_PAIR_LOOP_CLONES
#endif

// The first pass of pair_forces_into. Its arguments are distinct arrays; saying
// so (GCC's __restrict, honoured on parameters) is what lets the compiler use
// gathers here, which it will not while the outputs might alias the inputs.
// v (velocities, read only when damped) sits among them for the same reason.
template <class Law, class Damping = Undamped>
BIJAM_PAIR_LOOP_CLONES void
pair_terms(std::size_t m, const PairIndex* __restrict pr, const double* __restrict x,
           const double* __restrict rs, const double* __restrict rf, const double* __restrict pc,
           double box, const Law& law, double* __restrict fx, double* __restrict fy,
           double* __restrict en, double* __restrict vi, double* __restrict ov,
           const double* __restrict v = nullptr, const Damping& damping = {}) {
  const double inv_box = 1.0 / box;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = pr[k].i, j = pr[k].j;
    const double dx = minimum_image(x[2 * i] - x[2 * j], box, inv_box);
    const double dy = minimum_image(x[2 * i + 1] - x[2 * j + 1], box, inv_box);
    const double rsum = rs[k];
    const double d2 = dx * dx + dy * dy;
    const bool touching = d2 < rsum * rsum;
    // Away from contact the distance only needs to be non-zero: it multiplies zero.
    // Selecting after the root, not before it: GCC if-converts sqrt(select) into two
    // roots and a blend, and the divider the roots share bounds this loop.
    const double d = touching ? std::sqrt(d2) : rsum;
    const double alpha = touching ? rsum - d : 0.0;
    const double reff = rf[k];
    const PairTerms t = law.pair(alpha, reff);
    double f_over_d;
    if constexpr (Damping::damped) {
      const double inv_d = 1.0 / d;
      // d|r_ij|/dt = -alpha_dot: relative velocity along n plus the affine part.
      const double separating =
          ((v[2 * i] - v[2 * j]) * dx + (v[2 * i + 1] - v[2 * j + 1]) * dy) * inv_d +
          damping.strain_rate * d;
      const double gamma = damping.coefficient(law, alpha, reff, pc[k], separating, touching);
      f_over_d = (t.force - gamma * separating) * inv_d;
    } else {
      f_over_d = t.force / d;
    }
    fx[k] = f_over_d * dx;
    fy[k] = f_over_d * dy;
    en[k] = t.energy;
    vi[k] = t.force * d;
    ov[k] = touching ? alpha : -1.0;
  }
}

// Refreshes the per-pair constants of scratch if they are not those of this list build.
// The damping's pair constant may depend only on the radii and on parameters that
// stay fixed for the owner of the scratch (DemSystem: psi).
template <class Damping>
void pair_constants(const Packing& p, const NeighbourList& list, const Damping& damping,
                    PairScratch& scratch) {
  const std::vector<PairIndex>& pairs = list.pairs();
  if (scratch.list_build_id == list.build_id() && scratch.rsum.size() == pairs.size())
    return;
  const std::vector<PairIndex>& verlet = list.verlet_pairs();
  const std::size_t all = verlet.size();
  if (scratch.verlet_build_id != list.verlet_build_id() || scratch.verlet_rsum.size() != all) {
    scratch.verlet_rsum.resize(all);
    scratch.verlet_reff.resize(all);
    scratch.verlet_pair_constant.resize(Damping::damped ? all : 0);
    const double* r = p.radius.data();
    for (std::size_t k = 0; k < all; ++k) {
      const double ri = r[verlet[k].i], rj = r[verlet[k].j];
      scratch.verlet_rsum[k] = ri + rj;
      scratch.verlet_reff[k] = ri * rj / (ri + rj);
      if constexpr (Damping::damped)
        scratch.verlet_pair_constant[k] = damping.pair_constant(ri, rj);
    }
    scratch.verlet_build_id = list.verlet_build_id();
  }
  const std::size_t m = pairs.size();
  const std::uint32_t* source = list.near_source().data();
  scratch.rsum.resize(m);
  scratch.reff.resize(m);
  scratch.pair_constant.resize(Damping::damped ? m : 0);
  for (std::size_t k = 0; k < m; ++k) {
    scratch.rsum[k] = scratch.verlet_rsum[source[k]];
    scratch.reff[k] = scratch.verlet_reff[source[k]];
    if constexpr (Damping::damped)
      scratch.pair_constant[k] = scratch.verlet_pair_constant[source[k]];
  }
  scratch.list_build_id = list.build_id();
}

} // namespace detail

// The first pass of pair_forces_into over the whole list, into scratch.
template <class Law, class Damping = Undamped>
void pair_terms_into(const Packing& p, const NeighbourList& list, const Law& law,
                     PairScratch& scratch, const double* v = nullptr, const Damping& damping = {}) {
  const std::vector<PairIndex>& pairs = list.pairs();
  const std::size_t m = pairs.size();
  scratch.fx.resize(m);
  scratch.fy.resize(m);
  scratch.energy.resize(m);
  scratch.virial.resize(m);
  scratch.overlap.resize(m);
  detail::pair_constants(p, list, damping, scratch);
  detail::pair_terms(m, pairs.data(), p.pos.data(), scratch.rsum.data(), scratch.reff.data(),
                     scratch.pair_constant.data(), p.box, law, scratch.fx.data(), scratch.fy.data(),
                     scratch.energy.data(), scratch.virial.data(), scratch.overlap.data(), v,
                     damping);
}

// The totals of the last first pass, summed in list order.
inline ForceSummary pair_summary(const PairScratch& scratch) {
  ForceSummary s;
  for (std::size_t k = 0; k < scratch.fx.size(); ++k) {
    s.energy += scratch.energy[k];
    s.virial += scratch.virial[k];
    s.contacts += scratch.overlap[k] >= 0.0 ? 1 : 0;
    s.max_overlap = scratch.overlap[k] > s.max_overlap ? scratch.overlap[k] : s.max_overlap;
  }
  return s;
}

// The second pass without the totals: adds the pair forces of the last first pass
// into `force` (overwritten, 2N entries) and returns how many overlaps exceed
// overlap_limit. Leaving the sums out removes their serial chains of dependent
// additions, which bound a pass that also sums to about 4 cycles per pair.
inline std::size_t scatter_pair_forces(const NeighbourList& list, const PairScratch& scratch,
                                       std::vector<double>& force, double overlap_limit) {
  std::fill(force.begin(), force.end(), 0.0);
  const PairIndex* pairs = list.pairs().data();
  const double* fx = scratch.fx.data();
  const double* fy = scratch.fy.data();
  const double* ov = scratch.overlap.data();
  double* f = force.data();
  std::size_t beyond = 0;
  for (std::size_t k = 0; k < scratch.fx.size(); ++k) {
    const std::uint32_t i = pairs[k].i, j = pairs[k].j;
    f[2 * i] += fx[k];
    f[2 * i + 1] += fy[k];
    f[2 * j] -= fx[k];
    f[2 * j + 1] -= fy[k];
    beyond += ov[k] > overlap_limit ? 1 : 0;
  }
  return beyond;
}

// Pair forces of every pair of the list, in two passes. The first computes each
// pair's force, energy and virial without branches or shared writes, so the
// compiler turns it into SIMD code (8 pairs at a time with AVX-512); the second
// adds them up in list order, as a pair-by-pair loop would. Non-touching pairs are
// evaluated at zero overlap, where every law (and every dashpot) gives exactly
// zero. The contacts are for_each_contact's (d^2 < (r_i + r_j)^2) and the sums
// run in the list's order. Energy and virial are the elastic part's only; with a
// damping policy the forces include the dashpot at the velocities v.
template <class Law, class Damping = Undamped>
ForceSummary pair_forces_into(const Packing& p, const NeighbourList& list, const Law& law,
                              std::vector<double>& force, PairScratch& scratch,
                              const double* v = nullptr, const Damping& damping = {}) {
  force.assign(2 * p.size(), 0.0);
  pair_terms_into(p, list, law, scratch, v, damping);
  const std::vector<PairIndex>& pairs = list.pairs();
  const std::size_t m = pairs.size();
  const double* fx = scratch.fx.data();
  const double* fy = scratch.fy.data();
  const double* en = scratch.energy.data();
  const double* vi = scratch.virial.data();
  const double* ov = scratch.overlap.data();
  ForceSummary s;
  double* f = force.data();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t i = pairs[k].i, j = pairs[k].j;
    f[2 * i] += fx[k];
    f[2 * i + 1] += fy[k];
    f[2 * j] -= fx[k];
    f[2 * j + 1] -= fy[k];
    s.energy += en[k];
    s.virial += vi[k];
    s.contacts += ov[k] >= 0.0 ? 1 : 0;
    s.max_overlap = ov[k] > s.max_overlap ? ov[k] : s.max_overlap;
  }
  return s;
}

// The minimisers' elastic forces.
template <class Law>
ForceSummary elastic_forces_into(const Packing& p, const NeighbourList& list, const Law& law,
                                 std::vector<double>& force, PairScratch& scratch) {
  return pair_forces_into(p, list, law, force, scratch);
}

} // namespace bijam
