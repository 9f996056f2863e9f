#include "packing/energy_landscape.hpp"

namespace bijam {

EnergyLandscape::EnergyLandscape(Packing& packing, ContactLaw law, double skin)
    : packing_(&packing), law_(law), list_(skin) {}

ForceSummary EnergyLandscape::evaluate(std::vector<double>& force) {
  list_.update(*packing_);
  ++evaluations_;
  return elastic_forces(*packing_, list_, law_, force);
}

} // namespace bijam
