#pragma once

#include "backbone/contact_network.hpp"
#include "backbone/run_result.hpp"
#include "backbone/transitions.hpp"

#include <optional>
#include <string>

namespace bijam {

// The locator a stored run was analysed with, rebuilt from its /parameters
// (record_request_parameters and the backends' own entries). Throws InputError
// naming the first entry that is missing or of the wrong type.
LocatorOptions locator_from_parameters(const Parameters& p);
NetworkOptions network_from_parameters(const Parameters& p);

// What a re-analysis changes; everything left empty keeps the run's own value.
struct ReanalysisChoice {
  std::optional<BackboneRule> rule;
  std::optional<bool> ns_of_all;
  std::optional<double> ns_threshold, min_gap, min_rise, ns1_window, min_nl;
};

// The same run with its transitions located again on the stored trace states under
// `choice`: nothing is simulated, so phi_J1 and phi_J2 have the resolution of the
// stored points (the sample spacing of a DEM branch; a FIRE branch's steps and the
// bisection points its own definitions asked for). A full state at a transition is
// kept, its network rebuilt under the new rule, where the transition still sits on
// the state it was captured at; elsewhere it is dropped and the summary reads the
// trace. Throws InputError if the file's traces lack the fractions of the rule
// asked for (files of schema 1 hold one rule only).
RunResult reanalyse_run(const RunResult& run, const ReanalysisChoice& choice);

// The note every re-analysed run carries in its warnings and parameters, in the words of the
// runs' dimension (2: disks, 3: spheres).
std::string reanalysis_note(BackboneRule rule, const LocatorOptions& opt, int dimension = 2);

} // namespace bijam
