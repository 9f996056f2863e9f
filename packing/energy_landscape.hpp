#pragma once

#include "packing/contact_law.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/packing.hpp"
#include "packing/pair_forces.hpp"

#include <cstddef>
#include <vector>

namespace bijam {

// The elastic energy of a packing at fixed box as a function of the positions:
// what a minimiser descends and what the DEM integrates. It owns the neighbour
// list and keeps it valid for whatever positions it is asked about.
class EnergyLandscape {
public:
  EnergyLandscape(Packing& packing, ContactLaw law, double skin);

  // Energy at packing().pos; writes the forces (minus the gradient) into `force`.
  ForceSummary evaluate(std::vector<double>& force);
  // The same for a caller that moved no disk further than `moved` (a length) since
  // its previous evaluation, at the same box: the neighbour list then trusts the
  // bound instead of sweeping the displacements (NeighbourList::update).
  ForceSummary evaluate(std::vector<double>& force, double moved);

  Packing& packing() { return *packing_; }
  const Packing& packing() const { return *packing_; }
  const ContactLaw& law() const { return law_; }
  NeighbourList& neighbours() { return list_; }
  std::size_t evaluations() const { return evaluations_; }

private:
  ForceSummary forces(std::vector<double>& force);

  Packing* packing_;
  ContactLaw law_;
  NeighbourList list_;
  PairScratch scratch_;
  std::size_t evaluations_ = 0;
};

} // namespace bijam
