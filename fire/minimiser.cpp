#include "fire/minimiser.hpp"

#include "fire/builtin_minimisers.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <mutex>

namespace bijam {

namespace {

struct Registry {
  Registry() {
    for (auto* group : {&detail::fire2_minimisers, &detail::nlopt_minimisers})
      for (auto& [name, factory] : (*group)())
        factories.emplace(std::move(name), std::move(factory));
  }
  std::mutex mutex;
  std::map<std::string, MinimiserFactory, std::less<>> factories;
};

// Built on first use, so a lookup from any static initialiser or thread finds
// the built-in minimisers already there.
Registry& registry() {
  static Registry r;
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
  if (name.empty() || !factory)
    return false;
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return r.factories.emplace(name, std::move(factory)).second;
}

std::unique_ptr<Minimiser> make_minimiser(std::string_view name) {
  Registry& r = registry();
  MinimiserFactory factory;
  {
    std::lock_guard lock(r.mutex);
    const auto it = r.factories.find(name);
    if (it != r.factories.end())
      factory = it->second;
  }
  if (!factory) {
    std::string allowed;
    for (const std::string& n : minimiser_names())
      allowed += (allowed.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("unknown minimiser '{}': allowed are {}", name, allowed));
  }
  return factory();
}

std::vector<std::string> minimiser_names() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  names.reserve(r.factories.size());
  for (const auto& entry : r.factories)
    names.push_back(entry.first);
  return names;
}

double max_particle_force(const std::vector<double>& force) {
  double max2 = 0.0;
  for (std::size_t k = 0; k + 1 < force.size(); k += 2)
    max2 = std::max(max2, force[k] * force[k] + force[k + 1] * force[k + 1]);
  return std::sqrt(max2);
}

} // namespace bijam
