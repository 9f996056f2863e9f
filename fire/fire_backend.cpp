#include "fire/fire_backend.hpp"

#include "fire/quasistatic.hpp"
#include "fire/quench_protocol.hpp"
#include "fire/response_curve.hpp"
#include "fire/second_transition.hpp"
#include "packing/error.hpp"
#include "protocol/protocol_run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace bijam {

namespace {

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

void record_parameters(ProtocolRun& run, const FireSettings& s) {
  const RunRequest& r = run.request();
  run.record_header({{"protocol", std::string(fire_protocol_name(s.protocol))}});
  Parameters& p = run.result().parameters;
  p.set("minimiser", s.minimiser);
  p.set("decompression_minimiser",
        s.decompression_minimiser.empty() ? s.minimiser : s.decompression_minimiser);
  record_request_parameters(p, r);
  p.set("phi_step", s.phi_step);
  p.set("j1_resolution", s.j1_resolution);
  p.set("j2_resolution", s.j2_resolution);
  if (s.protocol == FireProtocol::Quench) {
    p.set("quench_step", s.quench_step);
    p.set("quench_max_steps", static_cast<std::int64_t>(s.quench_max_steps));
    p.set("quench_second_transition", s.quench_second_transition);
  }
  p.set("above_points", static_cast<std::int64_t>(s.above_points));
  if (s.above_points > 0) {
    p.set("above_min", s.above_min);
    p.set("above_max", s.above_max);
  }
  p.set("force_tolerance", s.minimisation.force_tolerance);
  p.set("relative_force_tolerance", s.minimisation.relative_force_tolerance);
  p.set("energy_floor_per_particle",
        std::max(s.minimisation.energy_floor_per_particle,
                 unjammed_floor_fraction * r.locator.energy_threshold));
  p.set("max_iterations", static_cast<std::int64_t>(s.minimisation.max_iterations));
  p.set("skin", run.skin);
  p.set("rigidity_criterion", std::string("energy"));
  p.set("energy_threshold", r.locator.energy_threshold);
}

} // namespace

const char* fire_protocol_name(FireProtocol p) {
  return fire_protocol_names.name(p);
}

FireProtocol fire_protocol_from_name(const std::string& name) {
  return fire_protocol_names.parse(name, "protocol");
}

RunResult run_fire(const RunRequest& request, const FireSettings& settings) {
  check_settings(request, settings);
  const ContactLaw& law = request.contact;
  auto minimiser = make_minimiser(settings.minimiser);
  auto decompression_minimiser = settings.decompression_minimiser.empty()
                                     ? nullptr
                                     : make_minimiser(settings.decompression_minimiser);

  ProtocolRun run(request, "fire");
  Packing& packing = run.packing;
  const double skin = run.skin;
  RunResult& out = run.result();
  out.minimiser = minimiser->name();
  record_parameters(run, settings);

  LocatorOptions locator = request.locator;
  locator.criterion = RigidityCriterion::Energy;
  auto rigid = [&](const StateObservables& s) { return is_rigid(s, locator); };
  auto say = [&](const std::string& line) { run.say(line); };

  // A descent whose energy has fallen below the rigidity threshold ends below it
  // whatever it does next, so the state is unjammed and minimisation stops there:
  // near phi_J an unjammed packing creeps down towards zero energy for tens of
  // thousands of steps. Half the threshold leaves room for FIRE's small
  // non-monotonic excursions.
  MinimiserSettings minimisation = settings.minimisation;
  minimisation.energy_floor_per_particle = std::max(
      minimisation.energy_floor_per_particle, unjammed_floor_fraction * locator.energy_threshold);
  QuasiStaticDriver driver(packing, law, skin, std::move(minimiser), minimisation, request.network,
                           locator.energy_threshold);
  driver.on_unconverged = [&](double phi, const MinimiserReport& report) {
    say(fmt::format("fire: minimisation at phi = {:.6f} did not converge: {} (E/N = {:.3e}, "
                    "max |F| = {:.3e})",
                    phi, report.status, report.energy / static_cast<double>(packing.size()),
                    report.max_force));
  };
  // The branches the transitions were located on, as (branch, index into it).
  std::vector<RecordedBranch> branches;
  std::size_t branch_j1 = 0, branch_j2 = 0;
  if (settings.protocol == FireProtocol::Quench) {
    // Uniform random positions rescaled affinely are uniform random at phi0: the
    // infinite-temperature quench of O'Hern et al., minimised where it starts.
    RecordedBranch walk("quench");
    walk.add(driver.relax_at(request.phi0), packing);
    QuenchSteps qs;
    qs.first_step = settings.quench_step;
    qs.resolution = settings.j1_resolution;
    qs.phi_low = request.phi_init;
    qs.phi_high = request.phi_max;
    qs.max_steps = settings.quench_max_steps;
    say(fmt::format("fire: quench from phi = {:.4f}", request.phi0));
    const QuenchBracket bracket = quench_bracket(driver, walk, qs, rigid);
    say(fmt::format("fire: quench {}", bracket.stop_reason));
    branches.push_back(std::move(walk));
    if (bracket.bracketed) {
      out.transitions.count = 1;
      out.transitions.phi_j1 = bracket.phi_j();
      out.transitions.index_j1 = *bracket.index_jammed;
    } else {
      out.warnings.push_back("the quench did not bracket phi_J: " + bracket.stop_reason);
    }
    if (bracket.bracketed && settings.quench_second_transition) {
      // The second transition: quasi-static compression of the J1 state to phi_max,
      // then the decompression protocol's n_S rule and bisection on that branch.
      RecordedBranch up("compression");
      driver.restore(branches[0], out.transitions.index_j1);
      up.add(branches[0].trace.states[out.transitions.index_j1], packing);
      const double phi_j1_state = branches[0].trace.states[out.transitions.index_j1].phi;
      for (int k = 1;; ++k) {
        const double phi = std::min(phi_j1_state + k * settings.phi_step, request.phi_max);
        up.add(driver.relax_at(phi), packing);
        if (phi >= request.phi_max)
          break;
      }
      if (request.composition.n_small > 0)
        refine_second_transition(driver, up, locator, settings.j2_resolution, say);
      const Transitions upper = locate_transitions(up.trace, locator);
      if (upper.index_j2) {
        out.transitions.count = 2;
        out.transitions.phi_j2 = upper.phi_j2;
        out.transitions.index_j2 = upper.index_j2;
        branch_j2 = 1;
      }
      branches.push_back(std::move(up));
    }
  } else {
    driver.relax_at(request.phi_init);
    const StateObservables start_state = driver.relax_at(request.phi0);

    RecordedBranch compression("compression");
    compression.add(start_state, packing);
    const double step = settings.phi_step;
    const auto steps = static_cast<int>(std::ceil((request.phi_max - request.phi0) / step - 1e-9));
    for (int k = 1; k <= steps; ++k) {
      const double phi = std::min(request.phi0 + k * step, request.phi_max);
      compression.add(driver.relax_at(phi), packing);
      if (k % 10 == 0 || k == steps)
        say(fmt::format("fire: compression phi = {:.4f}, E/N = {:.3e}", phi,
                        compression.trace.states.back().energy_per_particle));
    }

    if (decompression_minimiser)
      driver.use_minimiser(std::move(decompression_minimiser));
    RecordedBranch decompression("decompression");
    decompression.add(compression.trace.states.back(), packing);
    for (int k = steps - 1; k >= 0; --k) {
      const double phi = request.phi0 + k * step;
      decompression.add(driver.relax_at(phi), packing);
      if (k % 10 == 0)
        say(fmt::format("fire: decompression phi = {:.4f}, E/N = {:.3e}", phi,
                        decompression.trace.states.back().energy_per_particle));
    }

    // Refine phi_J1: bisection between the lowest jammed state of the branch and
    // the first unjammed one below it.
    const Transitions coarse = locate_transitions(decompression.trace, locator);
    if (coarse.count > 0) {
      const std::size_t below = next_lower(decompression.trace, coarse.index_j1);
      if (below != coarse.index_j1) {
        say(fmt::format("fire: bisecting phi_J1 in [{:.5f}, {:.5f}]",
                        decompression.trace.states[below].phi, coarse.phi_j1));
        driver.bisect(decompression, coarse.index_j1, decompression.trace.states[below].phi,
                      settings.j1_resolution, rigid);
      }
    }
    // Refine phi_J2 where n_S crosses n_S* above phi_J1.
    if (request.composition.n_small > 0)
      refine_second_transition(driver, decompression, locator, settings.j2_resolution, say);

    run.locate(decompression.trace, locator);
    branches.push_back(std::move(compression));
    branches.push_back(std::move(decompression));
    branch_j1 = branch_j2 = 1;
  }

  run.capture(branches, {branch_j1, branch_j2},
              [&](const RecordedBranch& branch, std::size_t index) -> const Packing* {
                driver.restore(branch, index);
                return &packing;
              });

  std::vector<Trace> responses;
  if (settings.above_points > 0) {
    const std::vector<double> dphis =
        log_spaced(settings.above_min, settings.above_max, settings.above_points);
    say(fmt::format("fire: {} minimisations above each transition", dphis.size()));
    if (out.transitions.count > 0)
      responses.push_back(response_above(driver, branches[branch_j1], out.transitions.index_j1,
                                         dphis, "above_J1", request.network));
    if (out.transitions.index_j2) {
      Trace small{"above_J2_small", {}};
      responses.push_back(response_above(driver, branches[branch_j2], *out.transitions.index_j2,
                                         dphis, "above_J2", request.network, &small));
      responses.push_back(std::move(small));
    }
  }
  out.minimisations = driver.minimisations();
  out.force_evaluations = driver.landscape().evaluations();
  out.converged = driver.unconverged() == 0;
  RunResult result = run.finish(branches, std::move(responses));
  // After finish()'s "never jammed", as before the skeleton.
  if (!result.converged)
    result.warnings.push_back(fmt::format("{} of {} minimisations did not converge",
                                          driver.unconverged(), driver.minimisations()));
  return result;
}

} // namespace bijam
