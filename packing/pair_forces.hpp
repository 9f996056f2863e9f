#pragma once

#include "packing/contact_law.hpp"
#include "packing/elastic_force_kernel.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/packing.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace bijam {

// One overlapping pair: unit vector n from j to i, centre distance, overlap
// alpha = r_i + r_j - |r_ij| > 0 and effective radius R*.
struct Contact {
  std::uint32_t i, j;
  double nx, ny;
  double distance;
  double alpha;
  double reff;
};

// Calls visit(const Contact&) for every overlapping pair of the list and returns
// the visitor: the pair loop of DEM forces, contact networks and stiffness bounds,
// with the same contact test and geometry as elastic_forces_into, the minimisers'
// SIMD kernel. The visitor is taken and handed back by value so that an
// accumulator kept in it can live in registers.
template <class Visit>
Visit for_each_contact(const Packing& p, const NeighbourList& list, Visit visit) {
  const double box = p.box;
  const double inv_box = 1.0 / box;
  const double* x = p.pos.data();
  const double* r = p.radius.data();
  for (const PairIndex& pr : list.pairs()) {
    const double dx = minimum_image(x[2 * pr.i] - x[2 * pr.j], box, inv_box);
    const double dy = minimum_image(x[2 * pr.i + 1] - x[2 * pr.j + 1], box, inv_box);
    const double rsum = r[pr.i] + r[pr.j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum)
      continue;
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    visit(Contact{pr.i, pr.j, dx * inv_d, dy * inv_d, d, rsum - d, r[pr.i] * r[pr.j] / rsum});
  }
  return visit;
}

// Virial pressure P = sum F_ij |r_ij| / (d A) with d = 2, which equals -dU/dA
// under affine deformation.
inline double virial_pressure(const ForceSummary& s, double box) {
  return s.virial / (2.0 * box * box);
}

// Elastic forces (written into `force`, 2N entries, overwritten) and totals.
template <class Law>
ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const Law& law,
                            std::vector<double>& force) {
  PairScratch scratch;
  return elastic_forces_into(p, list, law, force, scratch);
}

ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                            std::vector<double>& force);

} // namespace bijam
