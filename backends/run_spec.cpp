#include "backends/run_spec.hpp"

#include "backends/backend_registry.hpp"
#include "packing/loop_threads.hpp"

namespace bijam {

RunResult execute(const RunSpec& spec) {
  const LoopThreads scope(spec.threads);
  return find_backend(spec.backend).run(spec.request, spec.settings);
}

} // namespace bijam
