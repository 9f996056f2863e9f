// How the cost of the two inner loops grows with N: CPU time per particle-step of
// a FIRE minimisation and of a DEM stretch (Hertz, 50:50 mixture, delta = 1/1.4,
// at phi = 0.86, above jamming), and the peak memory per disk.
//
//   bench_cost_growth N [steps] [repeats = 5] [hilbert|random]
//
// "random" relabels the disks in a random order first (what random_packing gave
// before it ordered them along a Hilbert curve), to measure what the order buys.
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
#include "packing/space_filling_order.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numeric>
#include <random>
#include <string>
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
  const std::size_t repeats = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 5;
  const std::string order = argc > 4 ? argv[4] : "hilbert";
  if (n < 2 || steps < 1 || repeats < 1 || (order != "hilbert" && order != "random")) {
    std::fprintf(stderr, "usage: bench_cost_growth N [steps] [repeats] [hilbert|random], N >= 2, "
                         "steps >= 1, repeats >= 1\n");
    return 2;
  }
  const double peak_before = peak_kib();
  const ContactLaw law = Hertz{};
  Packing p = random_packing(composition_from_fn(1.0 / 1.4, 0.5, n), 0.86, 3);
  const double skin = default_skin(p);
  if (order == "random") {
    std::vector<std::uint32_t> shuffled(p.size());
    std::iota(shuffled.begin(), shuffled.end(), 0u);
    std::mt19937_64 rng(7);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    relabel_disks(p, shuffled);
  }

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

  // Each stretch runs `repeats` times from the same state and the fastest counts:
  // on a shared machine the other jobs only ever add time, and a short stretch
  // (N = 10^3) is otherwise at their mercy.
  double fire_cpu = 1e300, dem_cpu = 1e300;
  std::size_t fire_evals = 0, fire_builds = 0, dem_builds = 0, pairs = 0;
  for (std::size_t r = 0; r < repeats; ++r) {
    // FIRE: a fixed number of iterations (the tolerance cannot be met in them).
    // Its state is gone before the DEM's is made, as in a run of either backend,
    // so the peak is that of the larger of the two, not of both at once.
    {
      Packing fire_packing = p;
      EnergyLandscape landscape(fire_packing, law, skin);
      MinimiserSettings fixed;
      fixed.force_tolerance = 1e-300;
      fixed.max_iterations = steps;
      landscape.neighbours().build(fire_packing);
      const std::size_t fire_builds0 = landscape.neighbours().builds();
      const double f0 = cpu_seconds();
      const MinimiserReport report = fire.minimise(landscape, fixed);
      fire_cpu = std::min(fire_cpu, cpu_seconds() - f0);
      fire_evals = report.force_evaluations;
      // List rebuilds inside the timed steps: a packing that still relaxes fast
      // rebuilds often, which is a cost of that state, not of N.
      fire_builds = landscape.neighbours().builds() - fire_builds0;
    }

    // DEM: steps at fixed box with the paper's damping and dt = t_c / 50.
    const DemTimescales ts = dem_timescales(law, p, 0.1);
    DemSystem sys(p, random_velocities(p.size(), 1e-4, 11), law, calibrated_psi(law, 0.9), skin);
    sys.set_dt(ts.t_c_min / 50.0);
    const FixedBox box{sys.packing().box};
    const std::size_t dem_builds0 = sys.neighbours().builds();
    const double d0 = cpu_seconds();
    sys.advance(steps, box, [] { return false; });
    dem_cpu = std::min(dem_cpu, cpu_seconds() - d0);
    dem_builds = sys.neighbours().builds() - dem_builds0;
    pairs = sys.neighbours().pairs().size();
  }

  const double work = static_cast<double>(n) * static_cast<double>(steps);
  const double per_disk = (peak_kib() - peak_before) * 1024.0 / static_cast<double>(n);
  std::printf("%8s %8s %12s %12s %14s %10s %10s %12s\n", "N", "steps", "fire_ns/p-st",
              "dem_ns/p-st", "fire_evals", "pairs/N", "B/disk", "builds f/d");
  std::printf("%8zu %8zu %12.2f %12.2f %14zu %10.2f %10.0f %6zu/%zu\n", n, steps,
              1e9 * fire_cpu / (static_cast<double>(n) * static_cast<double>(fire_evals)),
              1e9 * dem_cpu / work, fire_evals, static_cast<double>(pairs) / static_cast<double>(n),
              per_disk, fire_builds, dem_builds);
  return 0;
}
