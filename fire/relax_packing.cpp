#include "fire/relax_packing.hpp"

#include "fire/fire_settings.hpp"
#include "fire/quasistatic.hpp"
#include "packing/neighbour_list.hpp"

namespace bijam {

RelaxReport relax_packing(Packing& p, const ContactLaw& law, const std::string& minimiser,
                          double energy_threshold) {
  // The FIRE backend's own settings (fire/fire_settings.hpp), so that a relaxed
  // packing is what a run's branch state would be at that phi.
  MinimiserSettings settings = FireSettings{}.minimisation;
  settings.energy_floor_per_particle = unjammed_energy_floor(settings, energy_threshold);
  QuasiStaticDriver driver(p, law, default_skin(p), make_minimiser(minimiser), settings,
                           NetworkOptions{}, energy_threshold);
  const StateObservables s = driver.relax_at(p.phi());
  RelaxReport r;
  r.converged = driver.unconverged() == 0;
  r.force_evaluations = driver.landscape().evaluations();
  r.energy_per_particle = s.energy_per_particle;
  return r;
}

} // namespace bijam
