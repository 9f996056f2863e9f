#include "dem/dem_stages.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace bijam {

void compact_to_phi0(DemRun& dem, const char* stage) {
  DemSystem& sys = dem.sys;
  dem.begin_stage(stage, dem.background);
  sys.set_overlap_guard(0.0);
  // The gas of stage I moves its disks many skins between steps' worth of list
  // checks (a rebuild every 5 steps at delta 0.15, a third of a whole run's
  // time); a wider skin only adds pairs out of contact, which add exact zeros,
  // so the run is the same to the bit. Capped so the grid still fits the box.
  // Four skins, not more: stage I took 1.3 / 1.9 s (delta 0.15 X_S 0.1 / delta
  // 0.1 X_S 0.5, N 1000) against 1.5-1.6 / 3.5 s with eight, whose extra pairs
  // cost more in the force loop than the builds they save; two took 3.1 / 2.9 s.
  const double skin = dem.skin;
  double r_max = 0.0;
  for (double r : sys.packing().radius)
    r_max = std::max(r_max, r);
  sys.set_skin(std::max(skin, std::min({4.0 * skin, r_max, 0.45 * dem.l0 - 2.0 * r_max})));
  CosineRamp ramp =
      ramp_at_peak_rate(dem.l_init, dem.l0, dem.l0, dem.settings.compaction_rate / dem.tc, 0.0);
  const double t_begin = sys.time();
  const std::size_t steps = dem.ramp_steps(ramp);
  sys.advance(steps, ramp, [] { return false; });
  dem.end_stage(steps, t_begin);
  sys.set_overlap_guard(dem.settings.overlap_guard);
  sys.set_skin(skin);
}

void relax_at_phi0(DemRun& dem, const char* stage) {
  DemSystem& sys = dem.sys;
  dem.begin_stage(stage, dem.relax_drag);
  sys.set_dt(dem.dt);
  const double t_begin = sys.time();
  const double limit =
      dem.settings.relax_kinetic_threshold * static_cast<double>(sys.packing().size());
  const auto max_steps =
      static_cast<std::size_t>(std::ceil(dem.settings.relax_max_time * dem.tc / dem.dt));
  std::size_t steps = 0;
  if (!(sys.kinetic_energy() < limit))
    steps = sys.advance(max_steps, FixedBox{dem.l0}, [&] { return sys.kinetic_energy() < limit; });
  dem.relaxed = sys.kinetic_energy() < limit;
  dem.end_stage(steps, t_begin);
}

void sweep_branch(DemRun& dem, const char* stage, RecordedBranch& branch, double l_from,
                  double l_to, double rate, const BranchSettled& settled) {
  DemSystem& sys = dem.sys;
  dem.begin_stage(stage, dem.background);
  CosineRamp ramp = ramp_at_peak_rate(l_from, l_to, dem.l0, rate / dem.tc, 0.0);
  const double t_begin = sys.time();
  const std::size_t steps = dem.ramp_steps(ramp);
  const double phi_from = sys.phi();
  const double sign = l_to < l_from ? 1.0 : -1.0; // +1: phi grows
  const double dphi = dem.settings.sample_dphi;
  std::size_t next = 1;
  double next_report = 0.05;
  if (branch.trace.states.empty())
    branch.add(dem.observe(), sys.packing(), sys.kinetic_energy());
  std::size_t done = 0;
  const std::size_t taken = sys.advance(steps, ramp, [&] {
    ++done;
    const double phi = sys.phi();
    const double progressed = sign * (phi - phi_from);
    if (progressed >= static_cast<double>(next) * dphi * (1.0 - 1e-12) || done == steps) {
      branch.add(dem.observe(), sys.packing(), sys.kinetic_energy());
      while (static_cast<double>(next) * dphi * (1.0 - 1e-12) <= progressed)
        ++next;
      if (settled(branch.trace, phi))
        return true;
    }
    if (progressed >= next_report) {
      next_report += 0.05;
      const StateObservables& s = branch.trace.states.back();
      dem.say(fmt::format("dem: stage {} phi = {:.4f}, P = {:.3e}, KE/N = {:.3e}, n_L = {:.3f}",
                          stage, s.phi, s.pressure, s.kinetic_per_particle, s.n_large));
    }
    return false;
  });
  dem.end_stage(taken, t_begin);
}

} // namespace bijam
