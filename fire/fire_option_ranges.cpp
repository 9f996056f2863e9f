#include "fire/fire_option_ranges.hpp"

#include "fire/fire_protocols.hpp"
#include "fire/minimiser.hpp"
#include "packing/error.hpp"
#include "packing/named_registry.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace bijam {

namespace {

[[noreturn]] void bad(const std::string& what) {
  throw InputError(what);
}

void check_minimisers(const FireSettings& f) {
  const std::vector<std::string> names = minimiser_names();
  auto known = [&](const std::string& m) {
    return std::find(names.begin(), names.end(), m) != names.end();
  };
  if (!known(f.minimiser))
    throw_unknown_name("minimiser", f.minimiser, names_text(names));
  if (!f.decompression_minimiser.empty() && !known(f.decompression_minimiser))
    throw_unknown_name("decompression minimiser", f.decompression_minimiser, names_text(names));
}

void check_tolerances(const FireOptionValues& v) {
  const MinimiserSettings& m = v.settings.minimisation;
  if (!(m.force_tolerance > 0.0))
    bad(fmt::format("--ftol = {} must be positive", m.force_tolerance));
  if (!(m.relative_force_tolerance >= 0.0 && m.relative_force_tolerance < 1.0))
    bad(fmt::format("--ftol-relative = {} must lie in [0, 1)", m.relative_force_tolerance));
  if (v.ftol_given && v.ftol_relative_given && m.relative_force_tolerance > 0.0)
    bad("--ftol and --ftol-relative > 0 exclude each other: give one of the two tolerances");
}

void check_resolution(const char* option, double resolution) {
  if (!(resolution >= min_resolution && resolution <= max_resolution))
    bad(fmt::format("{} = {} must lie in [{:g}, {:g}]", option, resolution, min_resolution,
                    max_resolution));
}

} // namespace

FireSettings checked_fire_settings(const FireOptionValues& v, RunRequest& rq) {
  FireSettings f = v.settings;
  check_minimisers(f);
  rq.locator.criterion = RigidityCriterion::Energy;
  if (!(v.energy_threshold > 0.0))
    bad(fmt::format("--energy-threshold = {} must be positive", v.energy_threshold));
  rq.locator.energy_threshold = v.energy_threshold;
  (void)fire_protocols().find(v.protocol);
  f.protocol = v.protocol;
  if (v.above_points < 0 || v.above_points > max_above_points)
    bad(fmt::format("--above-points = {} must lie in [0, {}]", v.above_points, max_above_points));
  f.above_points = static_cast<std::size_t>(v.above_points);
  check_tolerances(v);
  if (v.ftol_given && !v.ftol_relative_given)
    f.minimisation.relative_force_tolerance = 0.0;
  if (v.max_iterations < 1 || v.max_iterations > max_minimiser_iterations)
    bad(fmt::format("--max-iterations = {} must lie in [1, {}]", v.max_iterations,
                    max_minimiser_iterations));
  f.minimisation.max_iterations = static_cast<std::size_t>(v.max_iterations);
  if (!(f.phi_step >= min_phi_step && f.phi_step <= rq.phi_max - rq.phi0))
    bad(fmt::format("--phi-step = {} must lie in [{:g}, --phi-max - --phi0 = {}]", f.phi_step,
                    min_phi_step, rq.phi_max - rq.phi0));
  check_resolution("--j1-resolution", f.j1_resolution);
  check_resolution("--j2-resolution", f.j2_resolution);
  return f;
}

} // namespace bijam
