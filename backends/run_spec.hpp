#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "backends/backend.hpp"

#include <any>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bijam {

// One fully specified run: the backend by its registered name, what every
// backend is asked (the request), and that backend's own settings.
struct RunSpec {
  std::string backend = "fire";
  RunRequest request;
  BackendSettings settings; // empty: the backend's defaults
  // Threads inside the run (packing/loop_threads.hpp), 1 to max_loop_threads; the results do not
  // depend on it, so it is recorded nowhere a run's identity is.
  std::size_t threads = 1;

  // The settings as the type the caller knows the backend to take.
  template <class S> const S& settings_of() const {
    if (const S* s = std::any_cast<S>(&settings))
      return *s;
    throw std::logic_error("RunSpec: backend '" + backend + "' holds settings of another type");
  }
};

// Runs the spec through its backend's registry entry (find_backend), its loops split over
// spec.threads threads (a LoopThreads scope on the calling thread; InputError outside [1, 64]).
RunResult execute(const RunSpec& spec);

// Turns `bijam run` arguments into a RunSpec, validating them (throws InputError).
// The command line owns the option definitions; sweeps receive this so that a
// grid file's [options] mean exactly what they mean on the command line.
using RunArgumentParser = std::function<RunSpec(const std::vector<std::string>& arguments)>;

} // namespace bijam
