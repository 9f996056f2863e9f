#pragma once

#include "backbone/transitions.hpp"
#include "fire/fire_settings.hpp"
#include "fire/quasistatic.hpp"
#include "packing/named_registry.hpp"
#include "protocol/protocol_run.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

// The table of FIRE protocols: what `--protocol NAME` (FireSettings::protocol) runs. run_fire
// (fire/fire_backend.cpp) sets a run up the same way for every protocol, hands it to the
// protocol's row, then captures the transition states, measures the responses above them and
// finishes the run. A new protocol is its own file with its row (as fire/quench_protocol.cpp)
// and one line in fire/builtin_fire_protocols.hpp, or a fire_protocols().add() call.
namespace bijam {

// What a protocol works on, as run_fire set it up.
struct FireRun {
  ProtocolRun& run; // the skeleton: the request, the packing being minimised, the result
  QuasiStaticDriver& driver;
  const FireSettings& settings;
  LocatorOptions locator; // the request's, with FIRE's energy criterion
  // For the decompression branch and its bisections; nullptr: the driver's own.
  std::unique_ptr<Minimiser> decompression_minimiser;

  // What the protocol leaves: its branches, result().transitions (run.locate or by hand)
  // and where in `branches` each transition lies.
  std::vector<RecordedBranch> branches;
  ProtocolRun::Sites sites;

  const RunRequest& request() const { return run.request(); }
  RunResult& result() { return run.result(); }
  Packing& packing() { return run.packing; }
  bool rigid(const StateObservables& s) const { return is_rigid(s, locator); }
  void say(const std::string& line) const { run.say(line); }
};

// A row of the table.
struct FireProtocolEntry {
  // Records the protocol's branches and transitions into the run.
  std::function<void(FireRun&)> run_branches;
  // Its own parameters, recorded after the step and resolutions every run records; empty:
  // none.
  std::function<void(Parameters&, const FireSettings&)> record_parameters;
};

// Built on first use from the built-in rows; find() throws InputError "unknown protocol 'x':
// allowed are decompress or quench" (and any added) for an unknown name.
NamedRegistry<FireProtocolEntry>& fire_protocols();

} // namespace bijam
