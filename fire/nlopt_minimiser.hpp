#pragma once

#include "fire/minimiser.hpp"

#include <cstddef>
#include <string>

namespace bijam {

// NLopt's gradient methods for large unconstrained problems (all from Luksan's
// library, which NLopt bundles).
enum class NloptMethod {
  Lbfgs,           // NLOPT_LD_LBFGS: limited-memory BFGS
  TruncatedNewton, // NLOPT_LD_TNEWTON_PRECOND_RESTART: preconditioned truncated Newton
  Var2,            // NLOPT_LD_VAR2: shifted limited-memory variable metric, rank 2
  Var1,            // NLOPT_LD_VAR1: shifted limited-memory variable metric, rank 1
};

struct NloptOptions {
  unsigned vector_storage = 10; // remembered gradients (LBFGS memory)
  // NLopt stops on its own when it can no longer decrease the energy within
  // roundoff, often while forces are still above tolerance; each stop is
  // followed by a fresh start from the best point, at most this many times.
  std::size_t max_restarts = 30;
  // Gives up after this many consecutive starts that did not halve the force.
  std::size_t max_stalled_restarts = 3;
};

// Minimises the energy with gradient -F. NLopt has no force criterion, so its own
// tolerances are switched off and the objective stops it once MinimiserSettings
// hold; the packing is left at the best point seen (the converged one if any).
class NloptMinimiser : public Minimiser {
public:
  explicit NloptMinimiser(NloptMethod method, const NloptOptions& options = {});

  std::string name() const override;
  MinimiserReport minimise(EnergyLandscape& landscape, const MinimiserSettings& s) override;

private:
  NloptMethod method_;
  NloptOptions options_;
};

} // namespace bijam
