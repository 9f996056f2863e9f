#include "sweeps/run_spec.hpp"

#include "packing/error.hpp"

#include <fmt/format.h>

namespace bijam {

RunResult execute(const RunSpec& spec) {
  if (spec.backend == "fire")
    return run_fire(spec.request, spec.fire);
  if (spec.backend == "dem")
    return run_dem(spec.request, spec.dem);
  throw InputError(fmt::format("unknown backend '{}': allowed are fire, dem", spec.backend));
}

} // namespace bijam
