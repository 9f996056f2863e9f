#pragma once

#include "backbone/contact_network.hpp"
#include "packing/contact_law.hpp"
#include "packing/packing.hpp"

#include <cstddef>
#include <string>

// One energy minimisation at fixed box, as the FIRE backend relaxes each state of
// its branches (the same minimiser settings, round-off floor and unjammed-energy
// stop), for a packing that came from elsewhere (`bijam analyse --minimise`).
namespace bijam {

struct RelaxReport {
  bool converged = false;
  std::size_t force_evaluations = 0;
  double energy_per_particle = 0.0; // after the minimisation
};

// Minimises `p` in place with the named minimiser (fire/minimiser.hpp) under the
// FIRE backend's default tolerances; energy_threshold is the rigidity threshold
// per disk below which the descent may stop and call the state unjammed. Throws
// InputError for an unknown minimiser.
RelaxReport relax_packing(Packing& p, const ContactLaw& law, const std::string& minimiser,
                          double energy_threshold);

} // namespace bijam
