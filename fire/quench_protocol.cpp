#include "fire/quench_protocol.hpp"

#include "fire/builtin_fire_protocols.hpp"
#include "fire/second_transition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>

namespace bijam {

double QuenchBracket::phi_j() const {
  return bracketed ? 0.5 * (phi_jammed + phi_unjammed) : std::numeric_limits<double>::quiet_NaN();
}

QuenchBracket quench_bracket(QuasiStaticDriver& driver, RecordedBranch& walk,
                             const QuenchSteps& steps,
                             const std::function<bool(const StateObservables&)>& jammed) {
  QuenchBracket b;
  const auto note = [&](std::size_t index) {
    const StateObservables& s = walk.trace.states[index];
    if (jammed(s)) {
      b.phi_jammed = s.phi;
      b.index_jammed = index;
      return true;
    }
    b.phi_unjammed = s.phi;
    return false;
  };
  bool is_jammed = note(walk.trace.states.size() - 1);
  double step = steps.first_step;
  double phi = walk.trace.states.back().phi;
  while (true) {
    // Both seen, and only a switch can have brought them this close.
    if (std::isfinite(b.phi_jammed) && std::isfinite(b.phi_unjammed) &&
        std::abs(b.phi_jammed - b.phi_unjammed) < steps.resolution) {
      b.bracketed = true;
      b.stop_reason = fmt::format("bracketed to {:.3g} after {} switches",
                                  std::abs(b.phi_jammed - b.phi_unjammed), b.switches);
      return b;
    }
    if (b.steps >= steps.max_steps) {
      b.stop_reason = fmt::format("no bracket after {} minimisations", b.steps);
      return b;
    }
    const double next = is_jammed ? phi - step : phi + step;
    if (!(next > steps.phi_low && next < steps.phi_high)) {
      b.stop_reason =
          is_jammed ? fmt::format("still jammed at phi = {:.6f}, the lowest allowed", phi)
                    : fmt::format("never jammed up to phi = {:.6f}, the highest allowed", phi);
      return b;
    }
    walk.add(driver.relax_at(next), driver.packing());
    ++b.steps;
    phi = next;
    const bool now = note(walk.trace.states.size() - 1);
    if (now != is_jammed) {
      ++b.switches;
      step *= 0.5;
    }
    is_jammed = now;
  }
}

namespace {

// The second transition: quasi-static compression of the J1 state (at index_j1 of the walk,
// branches[0]) to phi_max, then the decompression protocol's n_S rule and bisection on that
// branch.
void compress_j1_state(FireRun& fire) {
  const RunRequest& request = fire.request();
  QuasiStaticDriver& driver = fire.driver;
  Transitions& found = fire.result().transitions;
  RecordedBranch up("compression");
  driver.restore(fire.branches[0], found.index_j1);
  up.add(fire.branches[0].trace.states[found.index_j1], fire.packing());
  const double phi_j1_state = fire.branches[0].trace.states[found.index_j1].phi;
  for (int k = 1;; ++k) {
    const double phi = std::min(phi_j1_state + k * fire.settings.phi_step, request.phi_max);
    up.add(driver.relax_at(phi), fire.packing());
    if (phi >= request.phi_max)
      break;
  }
  if (request.composition.n_small > 0)
    refine_second_transition(driver, up, fire.locator, fire.settings.j2_resolution,
                             [&](const std::string& line) { fire.say(line); });
  const Transitions upper = locate_transitions(up.trace, fire.locator);
  if (upper.index_j2) {
    found.count = 2;
    found.phi_j2 = upper.phi_j2;
    found.index_j2 = upper.index_j2;
    fire.sites.branch_j2 = 1;
  }
  fire.branches.push_back(std::move(up));
}

void quench_branches(FireRun& fire) {
  const RunRequest& request = fire.request();
  const FireSettings& s = fire.settings;
  // Uniform random positions rescaled affinely are uniform random at phi0: the
  // infinite-temperature quench of O'Hern et al., minimised where it starts.
  RecordedBranch walk("quench");
  walk.add(fire.driver.relax_at(request.phi0), fire.packing());
  QuenchSteps qs;
  qs.first_step = s.quench_step;
  qs.resolution = s.j1_resolution;
  qs.phi_low = request.phi_init;
  qs.phi_high = request.phi_max;
  qs.max_steps = s.quench_max_steps;
  fire.say(fmt::format("fire: quench from phi = {:.4f}", request.phi0));
  const QuenchBracket bracket = quench_bracket(
      fire.driver, walk, qs, [&](const StateObservables& state) { return fire.rigid(state); });
  fire.say(fmt::format("fire: quench {}", bracket.stop_reason));
  fire.branches.push_back(std::move(walk));
  RunResult& out = fire.result();
  if (bracket.bracketed) {
    out.transitions.count = 1;
    out.transitions.phi_j1 = bracket.phi_j();
    out.transitions.index_j1 = *bracket.index_jammed;
  } else {
    out.warnings.push_back("the quench did not bracket phi_J: " + bracket.stop_reason);
  }
  if (bracket.bracketed && s.quench_second_transition)
    compress_j1_state(fire);
}

void record_quench_parameters(Parameters& p, const FireSettings& s) {
  p.set("quench_step", s.quench_step);
  p.set("quench_max_steps", static_cast<std::int64_t>(s.quench_max_steps));
  p.set("quench_second_transition", s.quench_second_transition);
}

} // namespace

namespace detail {

NamedFireProtocol quench_protocol() {
  return {fire_protocol_name(FireProtocol::Quench), {&quench_branches, &record_quench_parameters}};
}

} // namespace detail

} // namespace bijam
