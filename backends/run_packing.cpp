#include "backends/run_packing.hpp"

#include "packing/loop_threads.hpp"

#include <utility>

namespace bijam {

RunSpec make_run_spec(RunRequest request, FireSettings settings) {
  RunSpec spec;
  spec.backend = "fire";
  spec.request = std::move(request);
  spec.settings = std::move(settings);
  return spec;
}

RunSpec make_run_spec(RunRequest request, DemSettings settings) {
  RunSpec spec;
  spec.backend = "dem";
  spec.request = std::move(request);
  spec.settings = std::move(settings);
  return spec;
}

RunResult run_packing(RunRequest request, FireSettings settings) {
  RunSpec spec = make_run_spec(std::move(request), std::move(settings));
  spec.threads = loop_threads(); // a LoopThreads scope of the caller's carries on into the run
  return execute(spec);
}

RunResult run_packing(RunRequest request, DemSettings settings) {
  RunSpec spec = make_run_spec(std::move(request), std::move(settings));
  spec.threads = loop_threads();
  return execute(spec);
}

} // namespace bijam
