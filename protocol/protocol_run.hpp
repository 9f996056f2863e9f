#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "packing/packing.hpp"
#include "protocol/recorded_branch.hpp"

#include <chrono>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace bijam {

// Throws InputError unless 0 < phi_init < phi0 < phi_max < 1.
void check_phi_order(const RunRequest& request);

// The protocol skeleton every backend fills in, in this order:
//
//   ProtocolRun run(request, "name");   // phi order, packing set-up, skin, densest-box
//                                       // check, the result's header
//   ... the backend's own branches, each a RecordedBranch ...
//   run.locate(branch, locator);        // the transitions ("never jammed" noted)
//   run.capture(branches, where, place) // the full states at the transitions
//   RunResult out = run.finish(branches, extra traces);
//
// A backend checks its own settings before constructing it, and records its own
// parameters (record_header first) and counters into result().
class ProtocolRun {
public:
  ProtocolRun(const RunRequest& request, std::string backend);

  const RunRequest& request() const { return request_; }
  // The starting configuration at phi_init (request.initial or seeded random
  // disks); the backend may move it into its own system.
  Packing packing;
  double skin = 0.0; // request.skin, or default_skin() of the packing
  RunResult& result() { return result_; }
  // One progress line, if the request asked for them.
  void say(const std::string& line) const;

  // The parameters every run file opens with: backend, then `first`, then the
  // contact law and its constant.
  void record_header(std::initializer_list<std::pair<std::string, ParameterValue>> first = {});

  // Locates the transitions on `trace` into result().transitions; finish() warns
  // if the packing never jammed there.
  void locate(const Trace& trace, const LocatorOptions& locator);

  // Where each transition sits: the branch (an index into the branches) and the
  // state index in it (result().transitions).
  struct Sites {
    std::size_t branch_j1 = 0, branch_j2 = 0;
  };
  // Puts the configuration recorded for a state into a packing and returns it,
  // or nullptr where none was kept.
  using Place = std::function<const Packing*(const RecordedBranch&, std::size_t index)>;
  // Captures the full states at the transitions found (with the recorded kinetic
  // energy and the state's convergence); a state without a configuration is
  // left out with a warning.
  void capture(const std::vector<RecordedBranch>& branches, Sites where, const Place& place);

  // The branches' traces in order, then `extra`; the wall time; the warning of a
  // packing that never jammed where it was located.
  RunResult finish(std::vector<RecordedBranch>& branches, std::vector<Trace> extra = {});

private:
  const RunRequest& request_;
  RunResult result_;
  std::string located_on_; // the branch locate() read, empty if none
  std::chrono::steady_clock::time_point start_;
};

} // namespace bijam
