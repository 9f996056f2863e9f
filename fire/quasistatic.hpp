#pragma once

#include "backbone/contact_network.hpp"
#include "backbone/state.hpp"
#include "backbone/trace.hpp"
#include "backbone/transitions.hpp"
#include "fire/minimiser.hpp"
#include "packing/energy_landscape.hpp"
#include "protocol/recorded_branch.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace bijam {

// Affine steps in phi, each followed by an energy minimisation, on one packing.
// Its branches keep every configuration (RecordedBranch(name)), so a bisection
// can restart from the nearest jammed state.
class QuasiStaticDriver {
public:
  QuasiStaticDriver(Packing& packing, const ContactLaw& law, double skin,
                    std::unique_ptr<Minimiser> minimiser, MinimiserSettings settings,
                    NetworkOptions network, double unjammed_energy);

  // Rescales the box affinely to phi, minimises and measures the state.
  StateObservables relax_at(double phi);

  // Refines a bracket on a branch of decreasing phi: `upper` is a state of the
  // branch that satisfies `holds`, phi_lower < its phi a value that does not.
  // Each trial decompresses from the lowest phi known to satisfy `holds`, as a
  // continued decompression would, and is appended to the branch. Returns the
  // index (in the branch) of the lowest state found that satisfies `holds`.
  std::size_t bisect(RecordedBranch& branch, std::size_t upper, double phi_lower, double resolution,
                     const std::function<bool(const StateObservables&)>& holds);

  void restore(const RecordedBranch& branch, std::size_t index);
  // Swaps the minimiser, returning the previous one.
  std::unique_ptr<Minimiser> use_minimiser(std::unique_ptr<Minimiser> m) {
    std::swap(m, minimiser_);
    return m;
  }

  Packing& packing() { return *packing_; }
  EnergyLandscape& landscape() { return landscape_; }
  std::size_t minimisations() const { return minimisations_; }
  std::size_t unconverged() const { return unconverged_; }

  // Told about every minimisation that stops short of its criterion.
  std::function<void(double phi, const MinimiserReport&)> on_unconverged;

private:
  Packing* packing_;
  EnergyLandscape landscape_;
  std::unique_ptr<Minimiser> minimiser_;
  MinimiserSettings settings_;
  NetworkOptions network_;
  // A converged state at or below this energy per disk is unjammed; it is reported
  // with the empty network of the overlap-free state the minimiser converges to.
  double unjammed_energy_;
  std::size_t minimisations_ = 0;
  std::size_t unconverged_ = 0;
};

} // namespace bijam
