#include "packing/pair_forces.hpp"

namespace bijam {

ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                            std::vector<double>& force) {
  return std::visit([&](const auto& l) { return elastic_forces(p, list, l, force); }, law);
}

} // namespace bijam
