// Cost of the quench protocol (O'Hern et al. 2003) at N = 1000 for the three mixtures
// the issue quotes LAMMPS's FIRE on (7.2, 19.3 and 12.0 s per seed on this kind of
// machine): CPU seconds per seed for phi_J1 alone (the literature's protocol) and with
// the second-transition search above it.
//
//   bench_quench [N] [seeds] [hertz|harmonic]
#include "fire/fire_backend.hpp"
#include "packing/composition.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

using namespace bijam;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000;
  const std::uint64_t seeds = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 3;
  const std::string contact = argc > 3 ? argv[3] : "hertz";
  struct Case {
    const char* name;
    Composition c;
    double lammps_s; // the LAMMPS FIRE time per seed, same protocol
  };
  const Case cases[] = {
      {"50:50 delta=1/1.4", composition_from_fn(1.0 / 1.4, 0.5, n), 7.2},
      {"delta=0.15 X_S=0.1", composition_from_xs(0.15, 0.1, n), 19.3},
      {"delta=0.5 X_S=0.5", composition_from_xs(0.5, 0.5, n), 12.0},
  };
  std::printf("quench protocol, N = %zu, %s, seeds 1-%llu; CPU seconds per seed (this "
              "process's CPU time, the figure to compare on a shared machine)\n",
              n, contact.c_str(), static_cast<unsigned long long>(seeds));
  std::printf("%-20s %10s %10s %8s %12s %10s %10s %10s\n", "case", "phi_J1", "J1_cpu_s", "mins",
              "force_evals", "J1+J2_s", "LAMMPS_s", "speedup");
  for (const Case& k : cases) {
    double j1_cpu = 0.0, both_cpu = 0.0, phi = 0.0;
    std::size_t mins = 0, evals = 0;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      RunRequest r;
      r.composition = k.c;
      r.seed = seed;
      r.contact = contact_law_from_name(contact);
      FireSettings s;
      s.protocol = FireProtocol::Quench;
      s.quench_second_transition = false;
      std::clock_t c0 = std::clock();
      const RunResult j1 = run_fire(r, s);
      j1_cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      phi += j1.transitions.phi_j1;
      mins += j1.minimisations;
      evals += j1.force_evaluations;
      s.quench_second_transition = true;
      c0 = std::clock();
      (void)run_fire(r, s);
      both_cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    }
    const double per = j1_cpu / static_cast<double>(seeds);
    std::printf("%-20s %10.6f %10.3f %8.1f %12.0f %10.3f %10.1f %9.1fx\n", k.name,
                phi / static_cast<double>(seeds), per, double(mins) / double(seeds),
                double(evals) / double(seeds), both_cpu / static_cast<double>(seeds), k.lammps_s,
                k.lammps_s / per);
    std::fflush(stdout);
  }
}
