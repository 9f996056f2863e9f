#include "backbone/transitions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace bijam {

bool is_mechanically_rigid(const StateObservables& s, const LocatorOptions& opt) {
  // Comparisons written so that a NaN observable reads as not rigid.
  switch (opt.criterion) {
  case RigidityCriterion::Energy:
    return s.energy_per_particle > opt.energy_threshold;
  case RigidityCriterion::Pressure:
    return s.pressure > opt.pressure_threshold;
  }
  return false;
}

bool is_rigid(const StateObservables& s, const LocatorOptions& opt) {
  // A backbone without large disks (a mixture without any) is judged by its small
  // ones; a backbone is never empty, whatever min_nl is.
  const double fraction = s.n_large_of_all > 0.0 ? s.n_large : s.n_small;
  return fraction > 0.0 && fraction >= opt.min_nl && is_mechanically_rigid(s, opt);
}

double small_fraction_for_threshold(const StateObservables& s, const LocatorOptions& opt) {
  return opt.ns_of_all ? s.n_small_of_all : s.n_small;
}

bool small_disks_joined(const StateObservables& s, const LocatorOptions& opt) {
  // NaN reads as "not reached", so a broken sample cannot make the small disks join.
  return small_fraction_for_threshold(s, opt) >= opt.ns_threshold;
}

std::array<bool, 2> transition_flags(const StateObservables& s, const LocatorOptions& opt) {
  return {is_rigid(s, opt), small_disks_joined(s, opt)};
}

namespace {

// The first position from which `persistence` consecutive states all fail
// `holds`, walking down order from the top; a failing run cut short by the end
// of the trace counts too, since nothing below it could contradict it.
// Returns order.size() if there is none.
template <class Holds>
std::size_t first_persistent_failure(const std::vector<std::size_t>& order, std::size_t persistence,
                                     Holds&& holds) {
  std::size_t run = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (holds(order[k])) {
      run = 0;
      continue;
    }
    if (++run == persistence)
      return k + 1 - persistence;
  }
  return run > 0 ? order.size() - run : order.size();
}

// The states with a packing fraction (the others cannot be placed on the branch),
// from the highest phi down; stable, so repeated phi keep their recorded order.
std::vector<std::size_t> from_top(const std::vector<StateObservables>& states) {
  std::vector<std::size_t> order;
  order.reserve(states.size());
  for (std::size_t k = 0; k < states.size(); ++k)
    if (std::isfinite(states[k].phi))
      order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return states[a].phi > states[b].phi; });
  return order;
}

} // namespace

std::optional<double> settled_phi_j1(const Trace& trace, const LocatorOptions& opt) {
  const auto& states = trace.states;
  const std::vector<std::size_t> order = from_top(states);
  const std::size_t persistence = std::max<std::size_t>(opt.persistence, 1);
  if (order.empty() || !is_rigid(states[order.front()], opt))
    return std::nullopt;
  std::size_t run = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (is_rigid(states[order[k]], opt)) {
      run = 0;
      continue;
    }
    if (++run == persistence)
      return states[order[k - persistence]].phi;
  }
  return std::nullopt;
}

Transitions locate_transitions(const Trace& trace, const LocatorOptions& opt) {
  const auto& states = trace.states;
  Transitions t;
  const std::vector<std::size_t> order = from_top(states);
  const std::size_t persistence = std::max<std::size_t>(opt.persistence, 1);

  const auto rigid = [&](std::size_t k) { return is_rigid(states[k], opt); };
  if (order.empty() || !rigid(order.front()))
    return t;

  // The state above the first persistent non-rigid run is rigid: otherwise the
  // run would have started one state earlier.
  const std::size_t end_rigid = first_persistent_failure(order, persistence, rigid);
  const std::size_t j1 = order[end_rigid - 1];
  t.count = 1;
  t.index_j1 = j1;
  t.phi_j1 = states[j1].phi;

  // n_S at phi_J1: the median over the window above it.
  {
    std::vector<double> window;
    for (std::size_t k : order) {
      const double phi = states[k].phi;
      if (phi >= t.phi_j1 && phi <= t.phi_j1 + opt.ns1_window)
        window.push_back(small_fraction_for_threshold(states[k], opt));
    }
    t.ns_j1_states = window.size();
    std::sort(window.begin(), window.end(),
              [](double a, double b) { return a < b || (std::isnan(b) && !std::isnan(a)); });
    const std::size_t m = window.size();
    t.ns_j1 = m % 2 == 1 ? window[m / 2] : 0.5 * (window[m / 2 - 1] + window[m / 2]);
  }

  const auto ns_reached = [&](std::size_t k) { return small_disks_joined(states[k], opt); };
  const std::size_t end_ns = first_persistent_failure(order, persistence, ns_reached);
  // n_S below n_S* at the top of the branch (always so without small disks), or
  // never falling below it: either way there is no separate joining of the small disks.
  if (end_ns == 0 || end_ns == order.size())
    return t;
  const std::size_t j2 = order[end_ns - 1];
  const double phi_j2 = states[j2].phi;
  // A second transition needs positive evidence at phi_J1, so NaN there rules it out.
  const double ns_j1 = t.ns_j1;
  const bool small_out_at_j1 = ns_j1 < opt.ns_threshold;
  const bool enough_joined = small_fraction_for_threshold(states[j2], opt) - ns_j1 >= opt.min_rise;
  if (small_out_at_j1 && enough_joined && phi_j2 >= t.phi_j1 + opt.min_gap) {
    t.count = 2;
    t.phi_j2 = phi_j2;
    t.index_j2 = j2;
  }
  return t;
}

} // namespace bijam
