// The paper's protocol, `--protocol decompress`: from phi_init, one affine jump to phi0 and a
// minimisation, quasi-static steps up to phi_max and back down to phi0 minimising at each, then
// bisection of phi_J1 (energy threshold) and phi_J2 (n_S threshold) on the decompression
// branch, which is where the transitions are read. Visiting phi_max anneals the packing, so
// its phi_J lies above the quench's (fire/quench_protocol.cpp).
#include "fire/builtin_fire_protocols.hpp"
#include "fire/second_transition.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace bijam {

namespace {

// The steps of phi_step from phi0 that reach phi_max (the last one shortened to land on it).
int steps_to_phi_max(const RunRequest& request, double step) {
  return static_cast<int>(std::ceil((request.phi_max - request.phi0) / step - 1e-9));
}

// phi_init, then phi0 (where the branch starts), then up to phi_max.
RecordedBranch compress_to_phi_max(FireRun& fire, int steps) {
  const RunRequest& request = fire.request();
  QuasiStaticDriver& driver = fire.driver;
  driver.relax_at(request.phi_init);
  const StateObservables start_state = driver.relax_at(request.phi0);

  RecordedBranch compression("compression");
  compression.add(start_state, fire.packing());
  const double step = fire.settings.phi_step;
  for (int k = 1; k <= steps; ++k) {
    const double phi = std::min(request.phi0 + k * step, request.phi_max);
    compression.add(driver.relax_at(phi), fire.packing());
    if (k % 10 == 0 || k == steps)
      fire.say(fmt::format("fire: compression phi = {:.4f}, E/N = {:.3e}", phi,
                           compression.trace.states.back().energy_per_particle));
  }
  return compression;
}

// From the top of the compression back down to phi0, with the decompression minimiser.
RecordedBranch decompress_to_phi0(FireRun& fire, const RecordedBranch& compression, int steps) {
  QuasiStaticDriver& driver = fire.driver;
  if (fire.decompression_minimiser)
    driver.use_minimiser(std::move(fire.decompression_minimiser));
  RecordedBranch decompression("decompression");
  decompression.add(compression.trace.states.back(), fire.packing());
  for (int k = steps - 1; k >= 0; --k) {
    const double phi = fire.request().phi0 + k * fire.settings.phi_step;
    decompression.add(driver.relax_at(phi), fire.packing());
    if (k % 10 == 0)
      fire.say(fmt::format("fire: decompression phi = {:.4f}, E/N = {:.3e}", phi,
                           decompression.trace.states.back().energy_per_particle));
  }
  return decompression;
}

// Bisection between the lowest jammed state of the branch and the first unjammed one below
// it, to j1_resolution.
void bisect_phi_j1(FireRun& fire, RecordedBranch& decompression) {
  const Transitions coarse = locate_transitions(decompression.trace, fire.locator);
  if (coarse.count == 0)
    return;
  const std::size_t below = next_lower(decompression.trace, coarse.index_j1);
  if (below == coarse.index_j1)
    return;
  fire.say(fmt::format("fire: bisecting phi_J1 in [{:.5f}, {:.5f}]",
                       decompression.trace.states[below].phi, coarse.phi_j1));
  fire.driver.bisect(decompression, coarse.index_j1, decompression.trace.states[below].phi,
                     fire.settings.j1_resolution,
                     [&](const StateObservables& s) { return fire.rigid(s); });
}

void decompress_branches(FireRun& fire) {
  const int steps = steps_to_phi_max(fire.request(), fire.settings.phi_step);
  RecordedBranch compression = compress_to_phi_max(fire, steps);
  RecordedBranch decompression = decompress_to_phi0(fire, compression, steps);
  bisect_phi_j1(fire, decompression);
  // phi_J2, where n_S crosses n_S* above phi_J1.
  if (fire.request().composition.n_small > 0)
    refine_second_transition(fire.driver, decompression, fire.locator, fire.settings.j2_resolution,
                             [&](const std::string& line) { fire.say(line); });

  fire.run.locate(decompression.trace, fire.locator);
  fire.branches.push_back(std::move(compression));
  fire.branches.push_back(std::move(decompression));
  fire.sites = {1, 1};
}

} // namespace

namespace detail {

NamedFireProtocol decompress_protocol() {
  return {fire_protocol_name(FireProtocol::Decompress), {&decompress_branches, {}}};
}

} // namespace detail

} // namespace bijam
