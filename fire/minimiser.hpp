#pragma once

#include "packing/energy_landscape.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bijam {

struct MinimiserSettings {
  // Converged when the largest net force on any disk, max_i |F_i|, is below
  // relative_force_tolerance times the typical contact force of the state (its
  // virial per contact, W / N_c in units of d_L: the mean contact force weighted
  // by contact length), or, with relative_force_tolerance = 0, below the
  // absolute force_tolerance (units: k d_L for harmonic, E* d_L^2 for Hertz).
  // An absolute tolerance is 1e-9 of the contact forces far above jamming and
  // only 1e-3 of them at the 1e-16 energy threshold, where the J1 state's
  // contact count is decided; a relative one asks the same of every state.
  double force_tolerance = 1e-11;
  double relative_force_tolerance = 0.0;
  // No tolerance is taken below this (the driver sets it to the round-off floor).
  double force_tolerance_floor = 0.0;
  // Also converged when the energy per disk is below this: the state is then
  // unjammed by many orders of magnitude and further descent changes nothing.
  double energy_floor_per_particle = 1e-30;
  std::size_t max_iterations = 2'000'000;
};

struct MinimiserReport {
  bool converged = false;
  std::size_t iterations = 0;
  std::size_t force_evaluations = 0;
  double energy = 0.0;    // total, at the returned positions
  double max_force = 0.0; // max_i |F_i| at the returned positions
  std::string status;     // why it stopped, in words
};

// Descends the landscape from landscape.packing().pos, leaving the minimum there.
class Minimiser {
public:
  virtual ~Minimiser() = default;
  virtual std::string name() const = 0;
  virtual MinimiserReport minimise(EnergyLandscape& landscape, const MinimiserSettings& s) = 0;
};

// Minimisers are found by name in one registry (packing/named_registry.hpp): a built-in one
// is its own file and one line in fire/builtin_minimisers.hpp, and register_minimiser adds
// one at run time (false for an empty name or factory, or a taken name).
using MinimiserFactory = std::function<std::unique_ptr<Minimiser>()>;
bool register_minimiser(const std::string& name, MinimiserFactory factory);
// Throws InputError "unknown minimiser 'x': allowed are a, b or c" for an unknown name.
std::unique_ptr<Minimiser> make_minimiser(std::string_view name);
// The built-in ones first, then those registered, in registration order.
std::vector<std::string> minimiser_names();

// The max_i |F_i| below which a state with these force totals is converged (the stopping
// rule, fire/stopping_rule.hpp, applies it).
double force_tolerance_at(const MinimiserSettings& s, const ForceSummary& forces);

// max_i |F_i| of an interleaved force vector.
double max_particle_force(const std::vector<double>& force);

} // namespace bijam
