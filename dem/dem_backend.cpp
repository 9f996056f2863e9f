#include "dem/dem_backend.hpp"

#include "backbone/state.hpp"
#include "backbone/transitions.hpp"
#include "dem/box_motion.hpp"
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "protocol/protocol_run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <utility>

namespace bijam {

namespace {

bool finite_in(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}

struct StageRecord {
  const char* name;
  double phi_start = 0.0, phi_end = 0.0;
  double duration = 0.0; // t_c
  std::size_t steps = 0;
  double dt = 0.0;             // t_c
  double drag = 0.0;           // 1/t_c
  std::size_t list_builds = 0; // neighbour-list rebuilds, the stage's other cost
};

} // namespace

// The rigidity onset read from a dynamic trace. Below phi_J the disks still
// collide, and those collisions carry an elastic pressure of their own, so each
// law's threshold sits about ten times above that gas, yet low on the jammed
// branch (the numbers are beside each law's dem_pressure_threshold). Faster runs
// carry a hotter gas; run_dem warns when it reaches the threshold.
double dem_default_pressure_threshold(const ContactLaw& law) {
  return contact_law_info(law).dem_pressure_threshold;
}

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
  // The integrator flushes subnormal numbers to zero (denormals_as_zero.hpp), so a positive
  // setting below the smallest normal double would silently act as 0 ("off", "the default").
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

RunResult run_dem(const RunRequest& request, const DemSettings& settings) {
  check_dem_settings(request, settings);
  const ContactLaw& law = request.contact;
  ProtocolRun run(request, "dem");
  auto say = [&](const std::string& line) { run.say(line); };
  Packing& packing = run.packing;
  const std::size_t n = packing.size();
  const double skin = run.skin;

  const DemTimescales ts = dem_timescales(law, packing, settings.reference_strain);
  const double tc = ts.t_c;
  const double dt = ts.t_c_min / settings.steps_per_collision;
  const double psi = calibrated_psi(law, settings.restitution);
  const bool overdamped = settings.damping == DampingRegime::Overdamped;
  const double background =
      settings.background_damping > 0.0 ? settings.background_damping : (overdamped ? 1.0 : 0.0);
  const double relax_drag = overdamped ? background : std::max(background, settings.relax_damping);

  std::vector<double> vel = random_velocities(n, settings.v0 / tc, request.seed);
  // Zero total momentum, so the box's frame is the centre-of-mass frame and no
  // uniform drift (which contacts cannot damp) survives into the branches.
  {
    double px = 0.0, py = 0.0, m = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double mi = 4.0 * packing.radius[i] * packing.radius[i];
      px += mi * vel[2 * i];
      py += mi * vel[2 * i + 1];
      m += mi;
    }
    for (std::size_t i = 0; i < n; ++i) {
      vel[2 * i] -= px / m;
      vel[2 * i + 1] -= py / m;
    }
  }

  LocatorOptions loc = request.locator;
  loc.criterion = RigidityCriterion::Pressure;
  loc.pressure_threshold = settings.pressure_threshold > 0.0 ? settings.pressure_threshold
                                                             : dem_default_pressure_threshold(law);
  loc.persistence = static_cast<std::size_t>(settings.persistence);

  const double area = packing.disk_area();
  const double l_init = packing.box;
  const double l0 = box_for_phi(area, request.phi0);
  const double l_max = box_for_phi(area, request.phi_max);

  DemSystem sys(std::move(packing), std::move(vel), law, psi, skin);
  std::vector<StageRecord> stages;
  bool relaxed = true;

  auto observe = [&] {
    return observe_state(sys.packing(), sys.neighbours(), law, request.network,
                         sys.kinetic_energy());
  };
  auto begin_stage = [&](const char* name, double drag) {
    StageRecord s;
    s.name = name;
    s.phi_start = sys.phi();
    s.drag = drag;
    s.list_builds = sys.neighbours().builds();
    sys.set_stage(name);
    sys.set_drag(drag / tc);
    stages.push_back(s);
    say(fmt::format("dem: stage {} from phi = {:.4f}", name, s.phi_start));
  };
  auto end_stage = [&](std::size_t steps, double t_begin) {
    StageRecord& s = stages.back();
    s.phi_end = sys.phi();
    s.steps = steps;
    s.duration = (sys.time() - t_begin) / tc;
    s.dt = sys.dt() / tc;
    s.list_builds = sys.neighbours().builds() - s.list_builds;
  };
  // A cosine ramp in whole steps of at most dt, so it ends on its end point.
  auto ramp_steps = [&](CosineRamp& ramp) {
    ramp.t0 = sys.time();
    const auto steps = static_cast<std::size_t>(std::ceil(ramp.duration / dt - 1e-9));
    sys.set_dt(ramp.duration / static_cast<double>(steps));
    return steps;
  };

  // (I) Random start to phi0. The overlap guard waits for stage II: the random
  // start overlaps arbitrarily, and the energy it releases is what randomises it.
  {
    begin_stage("I", background);
    sys.set_overlap_guard(0.0);
    // The gas of stage I moves its disks many skins between steps' worth of list
    // checks (a rebuild every 5 steps at delta 0.15, a third of a whole run's
    // time); a wider skin only adds pairs out of contact, which add exact zeros,
    // so the run is the same to the bit. Capped so the grid still fits the box.
    // Four skins, not more: stage I took 1.3 / 1.9 s (delta 0.15 X_S 0.1 / delta
    // 0.1 X_S 0.5, N 1000) against 1.5-1.6 / 3.5 s with eight, whose extra pairs
    // cost more in the force loop than the builds they save; two took 3.1 / 2.9 s.
    double r_max = 0.0;
    for (double r : sys.packing().radius)
      r_max = std::max(r_max, r);
    sys.set_skin(std::max(skin, std::min({4.0 * skin, r_max, 0.45 * l0 - 2.0 * r_max})));
    CosineRamp ramp = ramp_at_peak_rate(l_init, l0, l0, settings.compaction_rate / tc, 0.0);
    const double t_begin = sys.time();
    const std::size_t steps = ramp_steps(ramp);
    sys.advance(steps, ramp, [] { return false; });
    end_stage(steps, t_begin);
  }
  sys.set_overlap_guard(settings.overlap_guard);
  sys.set_skin(skin);

  // (II) Relaxation at phi0 until the kinetic energy per disk is below the threshold.
  {
    begin_stage("II", relax_drag);
    sys.set_dt(dt);
    const double t_begin = sys.time();
    const double limit = settings.relax_kinetic_threshold * static_cast<double>(n);
    const auto max_steps = static_cast<std::size_t>(std::ceil(settings.relax_max_time * tc / dt));
    std::size_t steps = 0;
    if (!(sys.kinetic_energy() < limit))
      steps = sys.advance(max_steps, FixedBox{l0}, [&] { return sys.kinetic_energy() < limit; });
    relaxed = sys.kinetic_energy() < limit;
    end_stage(steps, t_begin);
  }

  // (III) and (IV): cosine ramps sampled every sample_dphi.
  // `settled` says when a branch may end before its ramp does.
  auto branch = [&](const char* stage, RecordedBranch& rec, double l_from, double l_to, double rate,
                    auto&& settled) {
    begin_stage(stage, background);
    CosineRamp ramp = ramp_at_peak_rate(l_from, l_to, l0, rate / tc, 0.0);
    const double t_begin = sys.time();
    const std::size_t steps = ramp_steps(ramp);
    const double phi_from = sys.phi();
    const double sign = l_to < l_from ? 1.0 : -1.0; // +1: phi grows
    const double dphi = settings.sample_dphi;
    std::size_t next = 1;
    double next_report = 0.05;
    if (rec.trace.states.empty())
      rec.add(observe(), sys.packing(), sys.kinetic_energy());
    std::size_t done = 0;
    const std::size_t taken = sys.advance(steps, ramp, [&] {
      ++done;
      const double phi = sys.phi();
      const double progressed = sign * (phi - phi_from);
      if (progressed >= static_cast<double>(next) * dphi * (1.0 - 1e-12) || done == steps) {
        rec.add(observe(), sys.packing(), sys.kinetic_energy());
        while (static_cast<double>(next) * dphi * (1.0 - 1e-12) <= progressed)
          ++next;
        if (settled(rec.trace, phi))
          return true;
      }
      if (progressed >= next_report) {
        next_report += 0.05;
        const StateObservables& s = rec.trace.states.back();
        say(fmt::format("dem: stage {} phi = {:.4f}, P = {:.3e}, KE/N = {:.3e}, n_L = {:.3f}",
                        stage, s.phi, s.pressure, s.kinetic_per_particle, s.n_large));
      }
      return false;
    });
    end_stage(taken, t_begin);
  };
  const auto never = [](const Trace&, double) { return false; };
  const auto j1_settled = [&](const Trace& trace, double phi) {
    if (settings.decompression_margin <= 0.0)
      return false;
    const std::optional<double> j1 = settled_phi_j1(trace, loc);
    return j1 && phi <= *j1 - settings.decompression_margin;
  };

  // Stage III's configurations are not needed: the transitions are read on IV.
  std::vector<RecordedBranch> branches;
  branches.reserve(2);
  branches.push_back(RecordedBranch::trace_only("compression"));
  branch("III", branches[0], l0, l_max, settings.rate, never);
  branches.emplace_back("decompression", loc);
  RecordedBranch& decompression = branches[1];
  decompression.add(branches[0].trace.states.back(), sys.packing(), sys.kinetic_energy());
  branch("IV", decompression, l_max, l0, settings.rate / settings.decompression_ratio, j1_settled);

  RunResult& out = run.result();
  run.locate(decompression.trace, loc);
  // Below phi_J1 the disks still collide, and those collisions carry an elastic
  // pressure of their own, which grows with the kinetic energy the run leaves in
  // them (faster rates, weaker damping). phi_J1 is read where the rigid cluster
  // dissolves, so this gas does not move it; but the pressure only confirms the
  // cluster where it stands clear of the gas. The gas level is the median
  // pressure over [phi_J1 - 0.012, phi_J1 - 0.002], clear of the decay of the
  // last contacts; it is recorded, and a warning says when the pressure at phi_J1
  // is within a factor 3 of it.
  double gas_pressure = 0.0;
  if (out.transitions.count > 0) {
    std::vector<double> gas;
    for (const StateObservables& st : decompression.trace.states)
      if (st.phi <= out.transitions.phi_j1 - gas_window_top &&
          st.phi >= out.transitions.phi_j1 - gas_window_bottom)
        gas.push_back(st.pressure);
    if (!gas.empty()) {
      std::nth_element(gas.begin(), gas.begin() + gas.size() / 2, gas.end());
      gas_pressure = gas[gas.size() / 2];
    }
    const double p_j1 = decompression.trace.states[out.transitions.index_j1].pressure;
    if (!(p_j1 > 3.0 * gas_pressure))
      out.warnings.push_back(fmt::format(
          "the pressure at phi_J1 ({:.3g}) is within a factor 3 of the colliding gas just "
          "below it ({:.3g}): the mechanical signal does not confirm the rigid cluster; use a "
          "lower rate or the overdamped regime",
          p_j1, gas_pressure));
  }
  Packing placed = sys.packing();
  run.capture(branches, {1, 1}, [&](const RecordedBranch& b, std::size_t index) -> const Packing* {
    if (!b.kept(index))
      return nullptr;
    placed.pos = b.positions[index];
    placed.box = b.boxes[index];
    placed.wrap();
    return &placed;
  });

  run.record_header();
  Parameters& p = out.parameters;
  const ContactLawInfo law_info = contact_law_info(law);
  record_request_parameters(p, request);
  p.set("units", std::string("d_L = 1, m_L = 1, law constant = 1; times in t_c"));
  p.set("rate", settings.rate);
  p.set("decompression_rate", settings.rate / settings.decompression_ratio);
  p.set("decompression_ratio", settings.decompression_ratio);
  p.set("compaction_rate", settings.compaction_rate);
  p.set("rate_definition", std::string("peak |dL/dt| / L(phi0) times t_c, cosine ramps"));
  p.set("restitution", settings.restitution);
  p.set("damping", std::string(damping_regime_names.name(settings.damping)));
  p.set("damping_psi", psi);
  p.set("damping_psi_closed_form", closed_form_psi(law, settings.restitution));
  p.set("background_damping", background);
  p.set("relax_damping", settings.relax_damping);
  p.set("steps_per_collision", static_cast<std::int64_t>(settings.steps_per_collision));
  p.set("t_c", tc);
  p.set("t_c_unit", law_info.time_unit);
  p.set("t_c_min", ts.t_c_min / tc);
  p.set("t_c_min_pair", std::string(ts.fastest));
  p.set("dt", dt / tc);
  p.set("reference_strain", settings.reference_strain);
  p.set("v0", settings.v0);
  p.set("relax_kinetic_threshold", settings.relax_kinetic_threshold);
  p.set("relax_max_time", settings.relax_max_time);
  p.set("sample_dphi", settings.sample_dphi);
  p.set("decompression_margin", settings.decompression_margin);
  p.set("overlap_guard", settings.overlap_guard);
  p.set("skin", skin);
  p.set("rigidity_criterion", std::string("pressure"));
  p.set("pressure_threshold", loc.pressure_threshold);
  // The DEM's own persistence replaces the request's.
  p.set("persistence", static_cast<std::int64_t>(loc.persistence));
  p.set("gas_pressure_below_j1", gas_pressure);
  for (const StageRecord& s : stages) {
    const std::string k = std::string("stage_") + s.name + "_";
    p.set(k + "phi_start", s.phi_start);
    p.set(k + "phi_end", s.phi_end);
    p.set(k + "duration", s.duration);
    p.set(k + "steps", static_cast<std::int64_t>(s.steps));
    p.set(k + "dt", s.dt);
    p.set(k + "background_damping", s.drag);
    p.set(k + "list_builds", static_cast<std::int64_t>(s.list_builds));
  }
  p.set("steps", static_cast<std::int64_t>(sys.steps()));
  p.set("neighbour_rebuilds", static_cast<std::int64_t>(sys.neighbours().builds()));
  p.set("relaxed", relaxed);

  out.steps = sys.steps();
  out.force_evaluations = sys.steps() + 1;
  out.converged = relaxed;
  if (!relaxed)
    out.warnings.push_back(fmt::format(
        "stage II did not bring the kinetic energy per disk below {:.3g} within {:.3g} t_c",
        settings.relax_kinetic_threshold, settings.relax_max_time));
  return run.finish(branches);
}

} // namespace bijam
