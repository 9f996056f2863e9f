#include "dem/dem_settings_check.hpp"

#include "dem/dem_protocol.hpp"
#include "packing/error.hpp"
#include "protocol/protocol_run.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <utility>

namespace bijam {

namespace {

// Bounds that keep every run finite (said in the messages).
constexpr double min_sample_dphi = 1e-6;
constexpr double min_dem_rate = 1e-8;

bool finite_in(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}

// The integrator flushes subnormal numbers to zero (denormals_as_zero.hpp), so a positive
// setting below the smallest normal double would silently act as 0 ("off", "the default").
void check_normal_or_zero(const DemSettings& s) {
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"overlap guard", s.overlap_guard},
        {"pressure threshold", s.pressure_threshold},
        {"background damping", s.background_damping},
        {"relaxation damping", s.relax_damping},
        {"v0", s.v0},
        {"relaxation kinetic-energy threshold", s.relax_kinetic_threshold}})
    if (value != 0.0 && std::abs(value) < std::numeric_limits<double>::min())
      throw InputError(fmt::format("{} = {} is below the smallest normal double (2.2e-308), "
                                   "which the DEM integration reads as 0: give 0 or a normal "
                                   "number",
                                   name, value));
}

} // namespace

void check_dem_settings(const RunRequest& r, const DemSettings& s) {
  check_phi_order(r);
  // A peak rate of 0.1 / t_c moves the box by a tenth of its size per collision:
  // nothing at or above that is a compression the contacts can follow.
  if (!finite_in(s.rate, 1e-300, 0.1) || s.rate <= 0.0)
    throw InputError(fmt::format("rate = {} must lie in (0, 0.1] (eps_dot t_c)", s.rate));
  if (!finite_in(s.compaction_rate, 1e-300, 0.1) || s.compaction_rate <= 0.0)
    throw InputError(
        fmt::format("compaction rate = {} must lie in (0, 0.1] (eps_dot t_c)", s.compaction_rate));
  if (!finite_in(s.decompression_ratio, 1e-3, 1e3))
    throw InputError(
        fmt::format("decompression ratio = {} must lie in [1e-3, 1e3]", s.decompression_ratio));
  if (!(s.restitution > 0.0 && s.restitution <= 1.0))
    throw InputError(fmt::format("restitution e = {} must lie in (0, 1]", s.restitution));
  if (!finite_in(s.background_damping, 0.0, 1e3))
    throw InputError(
        fmt::format("background damping = {} must lie in [0, 1e3] (1/t_c)", s.background_damping));
  if (!finite_in(s.relax_damping, 0.0, 1e3))
    throw InputError(
        fmt::format("relaxation damping = {} must lie in [0, 1e3] (1/t_c)", s.relax_damping));
  // Fewer than 10 steps per collision does not resolve a contact (Verlet itself is
  // unstable near 2 steps per oscillation period); beyond 1e5 a run never ends.
  if (s.steps_per_collision < 10 || s.steps_per_collision > 100000)
    throw InputError(fmt::format("steps per collision = {} must lie in [10, 100000] (dt = t_c / n)",
                                 s.steps_per_collision));
  if (!finite_in(s.v0, 0.0, 1e3))
    throw InputError(fmt::format("v0 = {} must lie in [0, 1e3] (d_L / t_c)", s.v0));
  if (!(s.relax_kinetic_threshold > 0.0) || !std::isfinite(s.relax_kinetic_threshold))
    throw InputError(fmt::format("relaxation kinetic-energy threshold = {} must be positive",
                                 s.relax_kinetic_threshold));
  if (!finite_in(s.relax_max_time, 1e-300, 1e9) || s.relax_max_time <= 0.0)
    throw InputError(
        fmt::format("relaxation time limit = {} must lie in (0, 1e9] t_c", s.relax_max_time));
  if (!(s.sample_dphi > 0.0 && s.sample_dphi <= r.phi_max - r.phi0))
    throw InputError(fmt::format("sample spacing = {} must be positive and at most phi_max - phi0",
                                 s.sample_dphi));
  if (!(s.decompression_margin == 0.0 || finite_in(s.decompression_margin, gas_window_bottom, 1.0)))
    throw InputError(fmt::format("decompression margin = {} must be 0 (decompress to phi0) or lie "
                                 "in [{}, 1], below the gas-pressure window",
                                 s.decompression_margin, gas_window_bottom));
  if (!finite_in(s.reference_strain, 1e-6, 0.5) || s.reference_strain <= 0.0)
    throw InputError(fmt::format("reference strain = {} must lie in (0, 0.5]", s.reference_strain));
  if (!finite_in(s.overlap_guard, 0.0, 2.0))
    throw InputError(
        fmt::format("overlap guard = {} must lie in [0, 2] (0: off)", s.overlap_guard));
  if (!finite_in(s.pressure_threshold, 0.0, 1e300))
    throw InputError(
        fmt::format("pressure threshold = {} must be at least 0", s.pressure_threshold));
  if (s.persistence < 1)
    throw InputError(fmt::format("persistence = {} must be at least 1", s.persistence));
  check_normal_or_zero(s);
  dem_protocols().find(s.protocol); // an unknown name: one line naming the allowed ones
}

void check_dem_options(const RunRequest& r, const DemSettings& s) {
  if (s.steps_per_collision < 10 || s.steps_per_collision > 100'000)
    throw InputError(fmt::format("--dt-factor = {} must lie in [10, 100000] (dt = t_c / n)",
                                 s.steps_per_collision));
  // Each sample is at least one time step, so a finer spacing only repeats
  // states; slower rates than the bound take more than ~1e9 steps.
  if (!(s.sample_dphi >= min_sample_dphi))
    throw InputError(
        fmt::format("--sample-dphi = {} must be at least {:g}", s.sample_dphi, min_sample_dphi));
  for (const auto& [name, rate] :
       {std::pair{"--rate", s.rate}, {"--compaction-rate", s.compaction_rate}})
    if (rate > 0.0 && rate < min_dem_rate)
      throw InputError(fmt::format("{} = {} is slower than bijam runs: it must lie in [{:g}, 0.1]",
                                   name, rate, min_dem_rate));
  check_dem_settings(r, s);
}

} // namespace bijam
