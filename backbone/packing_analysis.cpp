#include "backbone/packing_analysis.hpp"

#include "packing/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bijam {

namespace {

RuleAnalysis rule_analysis(const FullState& s) {
  RuleAnalysis r;
  r.cls = s.cls;
  for (std::size_t k = 0; k < s.cls.size(); ++k) {
    SpeciesCount& c = s.cls[k] == ParticleClass::Backbone   ? r.backbone
                      : s.cls[k] == ParticleClass::Marginal ? r.marginal
                                                            : r.rattler;
    (s.packing.species[k] == Species::Large ? c.large : c.small) += 1;
  }
  r.z_backbone = s.observables.z_backbone;
  r.isostaticity = isostaticity(s);
  return r;
}

} // namespace

PackingAnalysis analyse_packing(const Packing& p, const ContactLaw& law, const NetworkOptions& opt,
                                double energy_threshold) {
  if (p.size() == 0)
    throw std::invalid_argument("analyse_packing: the packing holds no disks");
  PackingAnalysis a;
  NeighbourList list(default_skin(p));
  list.build(p);
  a.state = capture_state(p, list, law, opt);
  NetworkOptions other = opt;
  other.rule = opt.rule == BackboneRule::Pruned ? BackboneRule::Paper : BackboneRule::Pruned;
  const FullState other_state = capture_state(p, list, law, other);

  a.chosen = rule_analysis(a.state);
  a.chosen.rule = opt.rule;
  a.other = rule_analysis(other_state);
  a.other.rule = other.rule;
  a.chosen.fractions = backbone_fractions(a.state.observables, a.chosen.rule);
  a.other.fractions = backbone_fractions(a.state.observables, a.other.rule);

  double r_large = 0.0, r_small = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.species[k] == Species::Large) {
      ++a.disks.large;
      r_large = std::max(r_large, p.radius[k]);
    } else {
      ++a.disks.small;
      r_small = std::min(r_small, p.radius[k]);
    }
  }
  a.delta = a.disks.small == 0 || a.disks.large == 0 ? 1.0 : r_small / r_large;
  a.energy_threshold = energy_threshold;
  a.rigid = a.state.observables.energy_per_particle > energy_threshold;
  return a;
}

} // namespace bijam
