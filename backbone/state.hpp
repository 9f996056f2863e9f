#pragma once

#include "backbone/contact_network.hpp"
#include "packing/contact_law.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/packing.hpp"

#include <cstddef>
#include <vector>

namespace bijam {

// The observables of one state of a packing (docs/definitions.md, "Backbone and observables").
struct StateObservables {
  double phi = 0.0;
  double pressure = 0.0;            // virial, elastic part
  double energy_per_particle = 0.0; // elastic
  double kinetic_per_particle = 0.0;
  double z_mean = 0.0;           // over all disks, contacts above the floor
  double z_backbone = 0.0;       // 2 x contacts between backbone disks / their number
  double n_large = 0.0;          // N_L^c / N_L
  double n_small = 0.0;          // N_S^c / N_S (0 if N_S = 0)
  double n_large_of_all = 0.0;   // N_L^c / N (the paper's normalisation)
  double n_small_of_all = 0.0;   // N_S^c / N
  double mean_overlap = 0.0;     // sum alpha / (d_L N_c) over the network's contacts
  double max_overlap = 0.0;      // over the network's contacts
  double rattler_fraction = 0.0; // disks of class Rattler / N
  // The same fractions under each backbone rule, whichever rule the fields above
  // follow, so a trace can be re-analysed under the other rule without
  // re-simulating: pruned (the rigid cluster, k = 3 core) and z4 (Z >= 4, the
  // paper's class); per species and over all N.
  double pruned_n_large = 0.0, pruned_n_small = 0.0;
  double pruned_n_large_of_all = 0.0, pruned_n_small_of_all = 0.0;
  double z4_n_large = 0.0, z4_n_small = 0.0;
  double z4_n_large_of_all = 0.0, z4_n_small_of_all = 0.0;
  std::size_t contacts = 0; // N_c, contacts above the floor
  bool converged = true;    // the minimiser (or integrator) reached its criterion
  // Added by a bisection refining a transition, after the branch's regular steps.
  bool bisection = false;
};

// The backbone fractions of one state under one rule.
struct BackboneFractions {
  double n_large = 0.0;        // N_L^c / N_L
  double n_small = 0.0;        // N_S^c / N_S
  double n_large_of_all = 0.0; // N_L^c / N
  double n_small_of_all = 0.0; // N_S^c / N
};
BackboneFractions backbone_fractions(const StateObservables& s, BackboneRule rule);

// Pressure and energy from every overlapping pair, the network observables from
// the contacts above opt.contact_energy_floor; kinetic_energy is the total.
StateObservables observe_state(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                               const NetworkOptions& opt, double kinetic_energy = 0.0);
// From a network already built: pressure and energy then sum only its contacts,
// leaving out the pairs below the floor that observe_state counts.
StateObservables observe_network(const Packing& p, const ContactNetwork& net, const ContactLaw& law,
                                 double kinetic_energy);

// A state kept in full: what is stored at each transition.
struct FullState {
  StateObservables observables;
  Packing packing;
  std::vector<int> z;
  std::vector<ParticleClass> cls; // under the run's rule
  // Under each rule by name (empty for a state read from a file that lacks them):
  // the pruned rule's (k = 3 core: backbone or rattler) and the z4 rule's (the
  // paper's Z >= 4 backbone, Z = 3 marginal, Z < 3 rattler).
  std::vector<ParticleClass> cls_pruned, cls_z4;
};

FullState capture_state(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                        const NetworkOptions& opt, double kinetic_energy = 0.0);

} // namespace bijam
