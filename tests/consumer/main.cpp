// A program of another project: bijam's composition rule from the installed headers
// and libraries. Prints N_L, N_S for delta = 0.5, X_S = 0.2, N = 100.
#include <bijam/packing/composition.hpp>
#include <bijam/packing/version.hpp>

#include <cstdio>

int main() {
  const bijam::Composition c = bijam::composition_from_xs(0.5, 0.2, 100);
  std::printf("bijam %s: N_L = %zu, N_S = %zu\n", bijam::version, c.n_large, c.n_small);
  return 0;
}
