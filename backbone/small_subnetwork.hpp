#pragma once

#include "backbone/contact_network.hpp"
#include "backbone/state.hpp"

namespace bijam {

// The small disks' part of the rigid structure, which is what jams at the second
// transition while the large disks' network is already rigid: the observables of
// the whole state (observe_state) except
//   pressure    the virial pressure of the contacts that touch a small backbone disk,
//   z_backbone  the mean number of backbone contacts of a small backbone disk,
//   contacts    the number of those contacts.
StateObservables observe_small_subnetwork(const Packing& p, const NeighbourList& list,
                                          const ContactLaw& law, const NetworkOptions& opt);

} // namespace bijam
