#include "fire/fire_backend.hpp"

#include "fire/fire_protocols.hpp"
#include "fire/response_curve.hpp"
#include "packing/error.hpp"
#include "protocol/protocol_run.hpp"

#include <cstdint>
#include <fmt/format.h>

// run_fire: the stages every FIRE protocol shares, around the protocol's own branches.
namespace bijam {

namespace {

// What a C++ caller's settings must satisfy for the run to be finite (the command line's
// option ranges, fire/fire_option_ranges.hpp, are narrower).
void check_settings(const RunRequest& r, const FireSettings& s) {
  check_phi_order(r);
  if (!(s.phi_step > 0.0 && s.phi_step <= r.phi_max - r.phi0))
    throw InputError(
        fmt::format("phi step = {} must be positive and at most phi_max - phi0", s.phi_step));
  if (!(s.j1_resolution > 0.0) || !(s.j2_resolution > 0.0))
    throw InputError("the phi_J1 and phi_J2 resolutions must be positive");
  if (!(s.quench_step > 0.0 && s.quench_step < 1.0) || s.quench_max_steps < 1)
    throw InputError(fmt::format("quench step = {} must lie in (0, 1) and the quench may take at "
                                 "least one step",
                                 s.quench_step));
  if (s.above_points > 0 &&
      !(s.above_min > 0.0 && s.above_min <= s.above_max && s.above_max <= 0.2))
    throw InputError(fmt::format("dphi range above the transitions [{}, {}] must satisfy 0 < min "
                                 "<= max <= 0.2",
                                 s.above_min, s.above_max));
  if (!(s.minimisation.force_tolerance > 0.0))
    throw InputError(
        fmt::format("force tolerance = {} must be positive", s.minimisation.force_tolerance));
  if (!(s.minimisation.relative_force_tolerance >= 0.0 &&
        s.minimisation.relative_force_tolerance < 1.0))
    throw InputError(fmt::format("relative force tolerance = {} must lie in [0, 1)",
                                 s.minimisation.relative_force_tolerance));
}

void record_parameters(ProtocolRun& run, const FireSettings& s, const FireProtocolEntry& protocol) {
  const RunRequest& r = run.request();
  run.record_header({{"protocol", s.protocol.name}});
  Parameters& p = run.result().parameters;
  p.set("minimiser", s.minimiser);
  p.set("decompression_minimiser",
        s.decompression_minimiser.empty() ? s.minimiser : s.decompression_minimiser);
  record_request_parameters(p, r);
  p.set("phi_step", s.phi_step);
  p.set("j1_resolution", s.j1_resolution);
  p.set("j2_resolution", s.j2_resolution);
  if (protocol.record_parameters)
    protocol.record_parameters(p, s);
  p.set("above_points", static_cast<std::int64_t>(s.above_points));
  if (s.above_points > 0) {
    p.set("above_min", s.above_min);
    p.set("above_max", s.above_max);
  }
  p.set("force_tolerance", s.minimisation.force_tolerance);
  p.set("relative_force_tolerance", s.minimisation.relative_force_tolerance);
  p.set("energy_floor_per_particle",
        unjammed_energy_floor(s.minimisation, r.locator.energy_threshold));
  p.set("max_iterations", static_cast<std::int64_t>(s.minimisation.max_iterations));
  p.set("skin", run.skin);
  p.set("rigidity_criterion", std::string("energy"));
  p.set("energy_threshold", r.locator.energy_threshold);
}

// FIRE reads rigidity from the minimised energy, whatever the request's criterion says.
LocatorOptions energy_locator(const RunRequest& request) {
  LocatorOptions locator = request.locator;
  locator.criterion = RigidityCriterion::Energy;
  return locator;
}

MinimiserSettings descent_settings(const FireSettings& settings, const LocatorOptions& locator) {
  MinimiserSettings minimisation = settings.minimisation;
  minimisation.energy_floor_per_particle =
      unjammed_energy_floor(settings.minimisation, locator.energy_threshold);
  return minimisation;
}

void say_unconverged(QuasiStaticDriver& driver, const ProtocolRun& run) {
  const double disks = static_cast<double>(run.packing.size());
  driver.on_unconverged = [&run, disks](double phi, const MinimiserReport& report) {
    run.say(fmt::format("fire: minimisation at phi = {:.6f} did not converge: {} (E/N = {:.3e}, "
                        "max |F| = {:.3e})",
                        phi, report.status, report.energy / disks, report.max_force));
  };
}

// The full states at the transitions, each restored from its branch.
void capture_transition_states(FireRun& fire) {
  fire.run.capture(fire.branches, fire.sites,
                   [&](const RecordedBranch& branch, std::size_t index) -> const Packing* {
                     fire.driver.restore(branch, index);
                     return &fire.packing();
                   });
}

// above_points fresh minimisations above each transition found (traces above_J1, above_J2
// and the small disks' above_J2_small).
std::vector<Trace> responses_above_transitions(FireRun& fire) {
  std::vector<Trace> responses;
  const FireSettings& s = fire.settings;
  if (s.above_points == 0)
    return responses;
  const Transitions& t = fire.result().transitions;
  const NetworkOptions& network = fire.request().network;
  const std::vector<double> dphis = log_spaced(s.above_min, s.above_max, s.above_points);
  fire.say(fmt::format("fire: {} minimisations above each transition", dphis.size()));
  if (t.count > 0)
    responses.push_back(response_above(fire.driver, fire.branches[fire.sites.branch_j1], t.index_j1,
                                       dphis, "above_J1", network));
  if (t.index_j2) {
    Trace small{"above_J2_small", {}};
    responses.push_back(response_above(fire.driver, fire.branches[fire.sites.branch_j2],
                                       *t.index_j2, dphis, "above_J2", network, &small));
    responses.push_back(std::move(small));
  }
  return responses;
}

RunResult finish_run(FireRun& fire, std::vector<Trace> responses) {
  const QuasiStaticDriver& driver = fire.driver;
  RunResult& out = fire.result();
  out.minimisations = driver.minimisations();
  out.force_evaluations = fire.driver.landscape().evaluations();
  out.converged = driver.unconverged() == 0;
  RunResult result = fire.run.finish(fire.branches, std::move(responses));
  // After finish()'s "never jammed", as before the skeleton.
  if (!result.converged)
    result.warnings.push_back(fmt::format("{} of {} minimisations did not converge",
                                          driver.unconverged(), driver.minimisations()));
  return result;
}

} // namespace

RunResult run_fire(const RunRequest& request, const FireSettings& settings) {
  check_settings(request, settings);
  auto minimiser = make_minimiser(settings.minimiser);
  auto decompression_minimiser = settings.decompression_minimiser.empty()
                                     ? nullptr
                                     : make_minimiser(settings.decompression_minimiser);
  const FireProtocolEntry& protocol = fire_protocols().find(settings.protocol.name);

  ProtocolRun run(request, "fire");
  run.result().minimiser = minimiser->name();
  record_parameters(run, settings, protocol);

  const LocatorOptions locator = energy_locator(request);
  QuasiStaticDriver driver(run.packing, request.contact, run.skin, std::move(minimiser),
                           descent_settings(settings, locator), request.network,
                           locator.energy_threshold);
  say_unconverged(driver, run);

  FireRun fire{run, driver, settings, locator, std::move(decompression_minimiser), {}, {}};
  protocol.run_branches(fire);
  capture_transition_states(fire);
  std::vector<Trace> responses = responses_above_transitions(fire);
  return finish_run(fire, std::move(responses));
}

} // namespace bijam
