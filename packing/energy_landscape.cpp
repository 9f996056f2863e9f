#include "packing/energy_landscape.hpp"

namespace bijam {

EnergyLandscape::EnergyLandscape(Packing& packing, ContactLaw law, double skin)
    : packing_(&packing), law_(law), list_(skin) {}

ForceSummary EnergyLandscape::evaluate(std::vector<double>& force) {
  list_.update(*packing_);
  return forces(force);
}

ForceSummary EnergyLandscape::evaluate(std::vector<double>& force, double moved) {
  list_.update(*packing_, moved / packing_->box);
  return forces(force);
}

ForceSummary EnergyLandscape::forces(std::vector<double>& force) {
  ++evaluations_;
  return std::visit(
      [&](const auto& law) { return elastic_forces_into(*packing_, list_, law, force, scratch_); },
      law_);
}

} // namespace bijam
