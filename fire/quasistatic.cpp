#include "fire/quasistatic.hpp"

namespace bijam {

void RecordedBranch::add(const StateObservables& s, const Packing& p) {
  trace.states.push_back(s);
  positions.push_back(p.pos);
  boxes.push_back(p.box);
}

QuasiStaticDriver::QuasiStaticDriver(Packing& packing, const ContactLaw& law, double skin,
                                     std::unique_ptr<Minimiser> minimiser,
                                     MinimiserSettings settings, NetworkOptions network,
                                     double unjammed_energy)
    : packing_(&packing), landscape_(packing, law, skin), minimiser_(std::move(minimiser)),
      settings_(settings), network_(network), unjammed_energy_(unjammed_energy) {}

StateObservables QuasiStaticDriver::relax_at(double phi) {
  packing_->set_phi(phi);
  const MinimiserReport report = minimiser_->minimise(landscape_, settings_);
  ++minimisations_;
  if (!report.converged) {
    ++unconverged_;
    if (on_unconverged)
      on_unconverged(phi, report);
  }
  landscape_.neighbours().update(*packing_);
  const double n = static_cast<double>(packing_->size());
  StateObservables s;
  if (report.converged && report.energy / n <= unjammed_energy_) {
    // The minimiser stopped on an energy far below the rigidity threshold: the
    // state it was descending to has no overlaps at all, so the network is that
    // of the limit (empty), not the numerical residue of the last iterations.
    ContactNetwork empty;
    empty.z.assign(packing_->size(), 0);
    empty.cls.assign(packing_->size(), ParticleClass::Rattler);
    empty.in_backbone.assign(packing_->size(), false);
    s = observe_network(*packing_, empty, landscape_.law(), 0.0);
    std::vector<double> force;
    const ForceSummary all =
        elastic_forces(*packing_, landscape_.neighbours(), landscape_.law(), force);
    s.energy_per_particle = all.energy / n;
    s.pressure = virial_pressure(all, packing_->box);
  } else {
    s = observe_state(*packing_, landscape_.neighbours(), landscape_.law(), network_);
  }
  s.converged = report.converged;
  return s;
}

void QuasiStaticDriver::restore(const RecordedBranch& branch, std::size_t index) {
  packing_->pos = branch.positions[index];
  packing_->box = branch.boxes[index];
}

std::size_t QuasiStaticDriver::bisect(RecordedBranch& branch, std::size_t upper, double phi_lower,
                                      double resolution,
                                      const std::function<bool(const StateObservables&)>& holds) {
  std::size_t best = upper;
  double lo = phi_lower;
  while (branch.trace.states[best].phi - lo > resolution) {
    const double mid = 0.5 * (branch.trace.states[best].phi + lo);
    restore(branch, best);
    const StateObservables s = relax_at(mid);
    branch.add(s, *packing_);
    if (holds(s))
      best = branch.trace.states.size() - 1;
    else
      lo = mid;
  }
  return best;
}

} // namespace bijam
