#include "backbone/reanalysis.hpp"

#include "backbone/state.hpp"
#include "packing/contact_law.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "packing/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace {

const ParameterValue& required(const Parameters& p, const std::string& key) {
  const ParameterValue* v = p.find(key);
  if (!v)
    throw InputError(
        fmt::format("the run's parameters lack '{}': cannot rebuild its analysis", key));
  return *v;
}

double number_of(const Parameters& p, const std::string& key) {
  const ParameterValue& v = required(p, key);
  if (const auto* d = std::get_if<double>(&v))
    return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v))
    return static_cast<double>(*i);
  throw InputError(fmt::format("the run's parameter '{}' is not a number", key));
}

std::string text_of(const Parameters& p, const std::string& key) {
  const ParameterValue& v = required(p, key);
  if (const auto* s = std::get_if<std::string>(&v))
    return *s;
  throw InputError(fmt::format("the run's parameter '{}' is not text", key));
}

BackboneRule rule_of(const Parameters& p) {
  return backbone_rule_names.parse(text_of(p, "backbone_rule"), "backbone_rule of the run");
}

const char* rule_name(BackboneRule r) {
  return backbone_rule_names.name(r);
}

// Files of schema 1 hold the fractions of their own rule only: those are the
// per-rule fields of that rule.
void fill_own_rule(StateObservables& s, BackboneRule own) {
  double* f[4];
  if (own == BackboneRule::Pruned) {
    f[0] = &s.pruned_n_large, f[1] = &s.pruned_n_small;
    f[2] = &s.pruned_n_large_of_all, f[3] = &s.pruned_n_small_of_all;
  } else {
    f[0] = &s.z4_n_large, f[1] = &s.z4_n_small;
    f[2] = &s.z4_n_large_of_all, f[3] = &s.z4_n_small_of_all;
  }
  if (std::isnan(*f[0]) && std::isnan(*f[1])) {
    *f[0] = s.n_large, *f[1] = s.n_small;
    *f[2] = s.n_large_of_all, *f[3] = s.n_small_of_all;
  }
}

// The fields that follow the run's rule, made to follow `rule`; the backbone's
// coordination and the rattler count cannot be rebuilt from fractions.
void follow_rule(StateObservables& s, BackboneRule rule, bool changed) {
  const BackboneFractions f = backbone_fractions(s, rule);
  s.n_large = f.n_large;
  s.n_small = f.n_small;
  s.n_large_of_all = f.n_large_of_all;
  s.n_small_of_all = f.n_small_of_all;
  if (changed) {
    s.z_backbone = std::numeric_limits<double>::quiet_NaN();
    s.rattler_fraction = std::numeric_limits<double>::quiet_NaN();
  }
}

} // namespace

LocatorOptions locator_from_parameters(const Parameters& p) {
  LocatorOptions opt;
  const std::string criterion = text_of(p, "rigidity_criterion");
  if (criterion == "energy") {
    opt.criterion = RigidityCriterion::Energy;
    opt.energy_threshold = number_of(p, "energy_threshold");
  } else if (criterion == "pressure") {
    opt.criterion = RigidityCriterion::Pressure;
    opt.pressure_threshold = number_of(p, "pressure_threshold");
  } else {
    throw InputError(
        fmt::format("the run's rigidity_criterion '{}' is neither energy nor pressure", criterion));
  }
  opt.ns_threshold = number_of(p, "ns_threshold");
  opt.ns_of_all =
      ns_normalisation_names.parse(text_of(p, "ns_normalisation"), "ns_normalisation of the run");
  opt.min_gap = number_of(p, "j2_min_gap");
  opt.min_rise = number_of(p, "j2_min_rise");
  // Runs made before the window existed compared n_S of the J1 state alone.
  opt.ns1_window = p.find("ns1_window") ? number_of(p, "ns1_window") : 0.0;
  // Runs made before the backbone size rule take today's default.
  if (p.find("min_nl"))
    opt.min_nl = number_of(p, "min_nl");
  const double persistence = number_of(p, "persistence");
  if (!(persistence >= 1.0))
    throw InputError(fmt::format("the run's persistence {} is below 1", persistence));
  opt.persistence = static_cast<std::size_t>(persistence);
  return opt;
}

NetworkOptions network_from_parameters(const Parameters& p) {
  NetworkOptions net;
  net.rule = rule_of(p);
  net.contact_energy_floor = number_of(p, "contact_energy_floor");
  return net;
}

// A run of spheres counts n_S of all spheres: the note says which.
std::string reanalysis_note(BackboneRule rule, const LocatorOptions& opt, int dimension) {
  return fmt::format("transitions re-located on the stored trace states (backbone {}, n_S {}, "
                     "n_S* = {}, min gap {}, min rise {}, n_S1 window {}, least n_L {}): "
                     "phi_J1 and phi_J2 have "
                     "the resolution of the stored points, no new bisection or simulation",
                     rule_name(rule),
                     opt.ns_of_all ? fmt::format("of all {}", particle_noun(dimension))
                                   : std::string("per species"),
                     opt.ns_threshold, opt.min_gap, opt.min_rise, opt.ns1_window, opt.min_nl);
}

RunResult reanalyse_run(const RunResult& run, const ReanalysisChoice& choice) {
  const LocatorOptions old_loc = locator_from_parameters(run.parameters);
  const NetworkOptions old_net = network_from_parameters(run.parameters);
  LocatorOptions loc = old_loc;
  const BackboneRule rule = choice.rule.value_or(old_net.rule);
  if (choice.ns_of_all)
    loc.ns_of_all = *choice.ns_of_all;
  if (choice.ns_threshold)
    loc.ns_threshold = *choice.ns_threshold;
  if (choice.min_gap)
    loc.min_gap = *choice.min_gap;
  if (choice.min_rise)
    loc.min_rise = *choice.min_rise;
  if (choice.ns1_window)
    loc.ns1_window = *choice.ns1_window;
  if (choice.min_nl)
    loc.min_nl = *choice.min_nl;
  const bool rule_changed = rule != old_net.rule;

  RunResult out = run;
  for (Trace& t : out.traces)
    for (StateObservables& s : t.states) {
      fill_own_rule(s, old_net.rule);
      const BackboneFractions f = backbone_fractions(s, rule);
      if (std::isnan(f.n_large) && std::isnan(f.n_small))
        throw InputError(fmt::format(
            "the traces hold no fractions under the {} backbone (a file of schema 1 stores its "
            "own rule, {}, only): re-run it, or re-analyse under --backbone {}",
            rule_name(rule), rule_name(old_net.rule), rule_name(old_net.rule)));
      follow_rule(s, rule, rule_changed);
    }
  const Trace* branch = out.trace("decompression");
  if (!branch)
    throw InputError("the run holds no decompression trace to locate transitions on");
  const Transitions old_t = run.transitions;
  out.transitions = locate_transitions(*branch, loc);

  NetworkOptions net = old_net;
  net.rule = rule;
  const ContactLaw law = contact_law_from_name(run.contact);
  auto rebuilt = [&](const std::optional<FullState>& stored, bool same_state) {
    std::optional<FullState> s;
    if (!stored || !same_state)
      return s;
    Packing p = stored->packing;
    const double skin =
        run.parameters.find("skin") ? number_of(run.parameters, "skin") : default_skin(p);
    NeighbourList list(skin);
    list.build(p);
    const double kinetic = stored->observables.kinetic_per_particle * static_cast<double>(p.size());
    s = capture_state(p, list, law, net, kinetic);
    s->observables.converged = stored->observables.converged;
    return s;
  };
  const Transitions& t = out.transitions;
  out.state_j1 =
      rebuilt(run.state_j1, t.count >= 1 && old_t.count >= 1 && t.index_j1 == old_t.index_j1);
  out.state_j2 =
      rebuilt(run.state_j2, t.index_j2 && old_t.index_j2 && *t.index_j2 == *old_t.index_j2);

  Parameters& p = out.parameters;
  p.set("backbone_rule", std::string(rule_name(rule)));
  p.set("ns_threshold", loc.ns_threshold);
  p.set("ns_normalisation", std::string(ns_normalisation_names.name(loc.ns_of_all)));
  p.set("j2_min_gap", loc.min_gap);
  p.set("j2_min_rise", loc.min_rise);
  p.set("ns1_window", loc.ns1_window);
  p.set("min_nl", loc.min_nl);
  p.set("reanalysed", true);
  p.set("reanalysis", reanalysis_note(rule, loc, run.composition.dimension));

  std::erase_if(out.warnings, [](const std::string& w) {
    return w == "the packing never jammed on the decompression branch" ||
           w.starts_with("transitions re-located on the stored trace states");
  });
  out.warnings.push_back(reanalysis_note(rule, loc, run.composition.dimension));
  if (t.count == 0)
    out.warnings.push_back("the packing never jammed on the decompression branch");
  // A DEM branch ends a margin below the phi_J1 of the run's own definitions; under
  // others the rigid stretch can reach the branch's end, which is then no transition.
  if (t.count >= 1) {
    double lowest = branch->states[t.index_j1].phi;
    for (const StateObservables& s : branch->states)
      lowest = std::isfinite(s.phi) ? std::min(lowest, s.phi) : lowest;
    if (branch->states[t.index_j1].phi <= lowest)
      out.warnings.push_back(fmt::format(
          "phi_J1 = {:.6f} is the lowest state the branch recorded: the packing is still rigid "
          "there under these definitions, so the first transition lies lower; re-run it (DEM: "
          "--decompression-margin 0 records the branch down to phi0)",
          t.phi_j1));
  }
  return out;
}

} // namespace bijam
