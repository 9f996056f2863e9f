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
  // Converged when the largest net force on any disk, |F_i|, is below this
  // (units: k d_L for harmonic, E* d_L^2 for Hertz).
  // 1e-11 decides rigidity with a wide margin: a state at the 1e-16 energy
  // threshold carries contact forces of order 1e-8 (harmonic) to 1e-10 (Hertz).
  double force_tolerance = 1e-11;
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

// Minimisers register themselves under a name, so adding one touches nothing else.
using MinimiserFactory = std::function<std::unique_ptr<Minimiser>()>;
bool register_minimiser(const std::string& name, MinimiserFactory factory);
// Throws InputError naming the allowed minimisers for an unknown name.
std::unique_ptr<Minimiser> make_minimiser(std::string_view name);
std::vector<std::string> minimiser_names();

// max_i |F_i| of an interleaved force vector.
double max_particle_force(const std::vector<double>& force);

} // namespace bijam
