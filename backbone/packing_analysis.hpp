#pragma once

#include "backbone/contact_network.hpp"
#include "backbone/isostaticity.hpp"
#include "backbone/state.hpp"
#include "packing/contact_law.hpp"
#include "packing/packing.hpp"

#include <cstddef>
#include <vector>

// Everything bijam measures on one state, for a packing that did not come from a
// bijam run (`bijam analyse`): the contact network, both backbone rules with their
// classes, per-species fractions in both normalisations and Maxwell's count. The
// same functions a run uses measure it, so a state stored by a run and analysed
// again gives the run's numbers.
namespace bijam {

struct SpeciesCount {
  std::size_t large = 0, small = 0;
  std::size_t total() const { return large + small; }
};

// One backbone rule on the state: its classes and what follows from them.
struct RuleAnalysis {
  BackboneRule rule = BackboneRule::Pruned;
  std::vector<ParticleClass> cls; // per disk, under this rule
  SpeciesCount rattler, marginal, backbone;
  BackboneFractions fractions;
  double z_backbone = 0.0; // 2 x contacts inside the backbone / backbone disks
  Isostaticity isostaticity;
};

struct PackingAnalysis {
  // Observables and per-disk classes under the chosen rule (NetworkOptions::rule),
  // as a run stores its states.
  FullState state;
  SpeciesCount disks;
  double delta = 1.0; // r_S / r_L (1 for one size)
  // Energy per disk above the rigidity threshold: the definition of a jammed state
  // the FIRE backend locates phi_J1 with.
  bool rigid = false;
  double energy_threshold = 0.0;
  RuleAnalysis chosen, other; // chosen follows NetworkOptions::rule
};

// The analysis of `p` as it stands (nothing is moved): contacts are the pairs whose
// elastic energy under `law` exceeds opt.contact_energy_floor.
PackingAnalysis analyse_packing(const Packing& p, const ContactLaw& law, const NetworkOptions& opt,
                                double energy_threshold);

} // namespace bijam
