// How the cost of the two inner loops grows with N: CPU time per particle-step of
// a FIRE minimisation and of a DEM stretch (Hertz, 50:50 mixture, delta = 1/1.4,
// at phi = 0.86, above jamming), and the peak memory per disk.
//
//   bench_cost_growth N [steps]
//
// One N per process, so that the peak resident size (getrusage) belongs to that N:
// bench/cost_growth.sh runs N = 10^3, 10^4, 10^5 and prints the table. The memory
// per disk is (peak - the peak before the packing was made) / N.
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "fire/fire2.hpp"
#include "packing/composition.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sys/resource.h>

using namespace bijam;

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss); // KiB on Linux
}

} // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000;
  const std::size_t steps = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1000;
  if (n < 2 || steps < 1) {
    std::fprintf(stderr, "usage: bench_cost_growth N [steps], N >= 2, steps >= 1\n");
    return 2;
  }
  const double peak_before = peak_kib();
  const ContactLaw law = Hertz{};
  Packing p = random_packing(composition_from_fn(1.0 / 1.4, 0.5, n), 0.86, 3);
  const double skin = default_skin(p);

  // A random placement at phi = 0.86 has overlaps of any size: a loose descent
  // first, so that both loops then work on a packing like the protocols' own.
  Fire2Minimiser fire;
  MinimiserSettings loose;
  loose.force_tolerance = 1e-4;
  loose.max_iterations = 20000;
  {
    EnergyLandscape prep(p, law, skin);
    fire.minimise(prep, loose);
  }

  // FIRE: a fixed number of iterations (the tolerance cannot be met in them).
  Packing fire_packing = p;
  EnergyLandscape landscape(fire_packing, law, skin);
  MinimiserSettings fixed;
  fixed.force_tolerance = 1e-300;
  fixed.max_iterations = steps;
  const double f0 = cpu_seconds();
  const MinimiserReport report = fire.minimise(landscape, fixed);
  const double fire_cpu = cpu_seconds() - f0;

  // DEM: steps at fixed box with the paper's damping and dt = t_c / 50.
  const DemTimescales ts = dem_timescales(law, p, 0.1);
  DemSystem sys(p, random_velocities(p.size(), 1e-4, 11), law, calibrated_psi(law, 0.9), skin);
  sys.set_dt(ts.t_c_min / 50.0);
  const FixedBox box{sys.packing().box};
  const double d0 = cpu_seconds();
  sys.advance(steps, box, [] { return false; });
  const double dem_cpu = cpu_seconds() - d0;

  const double work = static_cast<double>(n) * static_cast<double>(steps);
  const double per_disk = (peak_kib() - peak_before) * 1024.0 / static_cast<double>(n);
  std::printf("%8s %8s %12s %12s %14s %10s %10s\n", "N", "steps", "fire_ns/p-st", "dem_ns/p-st",
              "fire_evals", "pairs/N", "B/disk");
  std::printf("%8zu %8zu %12.2f %12.2f %14zu %10.2f %10.0f\n", n, steps,
              1e9 * fire_cpu / (static_cast<double>(n) * static_cast<double>(report.force_evaluations)),
              1e9 * dem_cpu / work, report.force_evaluations,
              static_cast<double>(sys.neighbours().pairs().size()) / static_cast<double>(n),
              per_disk);
  return 0;
}
