#include "backends/run_spec.hpp"

#include "backends/backend_registry.hpp"

namespace bijam {

RunResult execute(const RunSpec& spec) {
  return find_backend(spec.backend).run(spec.request, spec.settings);
}

} // namespace bijam
