// docs/cpp-api.md's example: one packing run from C++, what
//   bijam run --backend fire --delta 0.1 --xs 0.05 -N 200 --seed 1
// runs (tests/consumer/check.cmake checks that both give the same phi_J1, to the bit).
#include <bijam/backends/run_packing.hpp>
#include <bijam/packing/composition.hpp>
#include <bijam/packing/error.hpp>

#include <cstdio>

int main() {
  try {
    bijam::RunRequest request; // everything not set here: `bijam run`'s defaults
    request.composition = bijam::composition_from_xs(0.1, 0.05, 200); // delta, X_S, N
    request.seed = 1;
    bijam::FireSettings fire; // `bijam run --backend fire`'s defaults
    const bijam::RunResult r = bijam::run_packing(request, fire);

    const bijam::Transitions& t = r.transitions;
    std::printf("N_L = %zu, N_S = %zu\n", r.composition.n_large, r.composition.n_small);
    std::printf("transitions: %d\n", t.count);
    // 17 digits: enough to tell any two doubles apart.
    if (t.count >= 1)
      std::printf("phi_J1 = %.17g\n", t.phi_j1);
    if (t.phi_j2)
      std::printf("phi_J2 = %.17g\n", *t.phi_j2);
    std::printf("converged: %s\n", r.converged ? "yes" : "no");
    return r.converged ? 0 : 3;
  } catch (const bijam::InputError& e) { // settings a backend cannot run
    std::fprintf(stderr, "run_one: %s\n", e.what());
    return 2;
  }
}
