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

// Per-pair results of the first pass of elastic_forces_into, kept between calls so
// that a minimisation allocates only once.
struct PairScratch {
  std::vector<double> fx, fy, energy, virial, overlap;
};

namespace detail {

// The first pass of elastic_forces_into. Its arguments are distinct arrays; saying
// so (GCC's __restrict, honoured on parameters) is what lets the compiler use
// gathers here, which it will not while the outputs might alias the inputs.
template <class Law>
void pair_terms(std::size_t m, const PairIndex* __restrict pr, const double* __restrict x,
                const double* __restrict r, double box, const Law& law, double* __restrict fx,
                double* __restrict fy, double* __restrict en, double* __restrict vi,
                double* __restrict ov) {
  const double inv_box = 1.0 / box;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = pr[k].i, j = pr[k].j;
    const double dx = minimum_image(x[2 * i] - x[2 * j], box, inv_box);
    const double dy = minimum_image(x[2 * i + 1] - x[2 * j + 1], box, inv_box);
    const double rsum = r[i] + r[j];
    const double d2 = dx * dx + dy * dy;
    const bool touching = d2 < rsum * rsum;
    // Away from contact the distance only needs to be non-zero: it multiplies zero.
    const double d = std::sqrt(touching ? d2 : rsum * rsum);
    const double alpha = touching ? rsum - d : 0.0;
    const PairTerms t = law.pair(alpha, r[i] * r[j] / rsum);
    const double f_over_d = t.force / d;
    fx[k] = f_over_d * dx;
    fy[k] = f_over_d * dy;
    en[k] = t.energy;
    vi[k] = t.force * d;
    ov[k] = touching ? alpha : -1.0;
  }
}

} // namespace detail

// Elastic forces of every pair of the list, in two passes. The first computes
// each pair's force, energy and virial without branches or shared writes, so the
// compiler turns it into SIMD code (8 pairs at a time with AVX-512); the second
// adds them up in list order, as a pair-by-pair loop would. Non-touching pairs are
// evaluated at zero overlap, where every law gives exactly zero. The contacts are
// for_each_contact's (d^2 < (r_i + r_j)^2) and the sums run in the list's order.
template <class Law>
ForceSummary elastic_forces_into(const Packing& p, const NeighbourList& list, const Law& law,
                                 std::vector<double>& force, PairScratch& scratch) {
  force.assign(2 * p.size(), 0.0);
  const std::vector<PairIndex>& pairs = list.pairs();
  const std::size_t m = pairs.size();
  scratch.fx.resize(m);
  scratch.fy.resize(m);
  scratch.energy.resize(m);
  scratch.virial.resize(m);
  scratch.overlap.resize(m);
  const double* fx = scratch.fx.data();
  const double* fy = scratch.fy.data();
  const double* en = scratch.energy.data();
  const double* vi = scratch.virial.data();
  const double* ov = scratch.overlap.data();
  detail::pair_terms(m, pairs.data(), p.pos.data(), p.radius.data(), p.box, law, scratch.fx.data(),
                     scratch.fy.data(), scratch.energy.data(), scratch.virial.data(),
                     scratch.overlap.data());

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

} // namespace bijam
