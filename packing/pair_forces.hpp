#pragma once

#include "packing/contact_law.hpp"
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

// Calls visit(const Contact&) for every overlapping pair of the list. The one
// pair loop of bijam: forces, energies, damping and contact networks all use it.
template <class Visit>
void for_each_contact(const Packing& p, const NeighbourList& list, Visit&& visit) {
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
}

struct ForceSummary {
  double energy = 0.0;      // total elastic energy
  double virial = 0.0;      // sum over contacts of F_ij |r_ij|
  std::size_t contacts = 0; // overlapping pairs
  double max_overlap = 0.0;
};

// Virial pressure P = sum F_ij |r_ij| / (d A) with d = 2, which equals -dU/dA
// under affine deformation.
inline double virial_pressure(const ForceSummary& s, double box) {
  return s.virial / (2.0 * box * box);
}

// Elastic forces (written into `force`, 2N entries, overwritten) and totals.
template <class Law>
ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const Law& law,
                            std::vector<double>& force) {
  force.assign(2 * p.size(), 0.0);
  ForceSummary s;
  double* f = force.data();
  for_each_contact(p, list, [&](const Contact& c) {
    const PairTerms t = law.pair(c.alpha, c.reff);
    const double fx = t.force * c.nx;
    const double fy = t.force * c.ny;
    f[2 * c.i] += fx;
    f[2 * c.i + 1] += fy;
    f[2 * c.j] -= fx;
    f[2 * c.j + 1] -= fy;
    s.energy += t.energy;
    s.virial += t.force * c.distance;
    ++s.contacts;
    s.max_overlap = c.alpha > s.max_overlap ? c.alpha : s.max_overlap;
  });
  return s;
}

ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                            std::vector<double>& force);

} // namespace bijam
