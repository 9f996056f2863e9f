#include "backends/run_packing.hpp"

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
  return execute(make_run_spec(std::move(request), std::move(settings)));
}

RunResult run_packing(RunRequest request, DemSettings settings) {
  return execute(make_run_spec(std::move(request), std::move(settings)));
}

} // namespace bijam
