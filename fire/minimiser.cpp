#include "fire/minimiser.hpp"

#include "fire/builtin_minimisers.hpp"

#include <algorithm>
#include <cmath>

namespace bijam {

namespace {

// Built on first use, so a lookup from any static initialiser or thread finds the built-in
// minimisers already there.
NamedRegistry<MinimiserFactory>& registry() {
  static NamedRegistry<MinimiserFactory> r("minimiser", [] {
    std::vector<detail::NamedFactory> all;
    for (auto group : detail::builtin_minimiser_groups)
      for (detail::NamedFactory& named : group())
        all.push_back(std::move(named));
    return all;
  });
  return r;
}

} // namespace

double force_tolerance_at(const MinimiserSettings& s, const ForceSummary& forces) {
  double tolerance = s.force_tolerance;
  if (s.relative_force_tolerance > 0.0)
    tolerance = forces.contacts > 0 ? s.relative_force_tolerance * forces.virial /
                                          static_cast<double>(forces.contacts)
                                    : 0.0; // no contact: only the energy floor ends it
  return std::max(tolerance, s.force_tolerance_floor);
}

bool register_minimiser(const std::string& name, MinimiserFactory factory) {
  return factory && registry().add(name, std::move(factory));
}

std::unique_ptr<Minimiser> make_minimiser(std::string_view name) {
  return registry().find(name)();
}

std::vector<std::string> minimiser_names() {
  return registry().names();
}

double max_particle_force(const std::vector<double>& force) {
  double max2 = 0.0;
  for (std::size_t k = 0; k + 1 < force.size(); k += 2)
    max2 = std::max(max2, force[k] * force[k] + force[k + 1] * force[k + 1]);
  return std::sqrt(max2);
}

} // namespace bijam
