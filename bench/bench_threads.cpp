// Threads inside one run: wall time per particle-step of a FIRE minimisation and of a DEM
// stretch (Hertz, 50:50 mixture, delta = 1/1.4, at phi = 0.86, above jamming) on T threads,
// with the peak memory per disk, and a checksum of the final positions (the same for every T).
//
//   bench_threads N [steps] [threads] [repeats = 3]
//
// One N and one T per process, so that the peak resident size belongs to them; the stretch is
// timed `repeats` times from the same state and the fastest kept. The state is a random
// placement relaxed by a loose FIRE descent (tolerance 1e-4, at most 20000 steps, 5000 from
// N = 10^6 on), done once per N and kept in ${TMPDIR:-/tmp}/bijam-bench-threads-N.bin for the
// other processes of that N. bench/threads.sh runs T = 1
// and T = 2 alternately for N = 10^4, 10^5, 10^6 and prints the speed-ups.
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "fire/fire2.hpp"
#include "packing/composition.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/loop_threads.hpp"
#include "packing/neighbour_list.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/resource.h>

using namespace bijam;

namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double peak_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss); // KiB on Linux
}

// The bits of the positions, folded: equal checksums for T = 1 and T = 2 say the run is too.
std::uint64_t checksum(const std::vector<double>& x) {
  std::uint64_t h = 1469598103934665603ull;
  for (double v : x)
    h = (h ^ std::bit_cast<std::uint64_t>(v)) * 1099511628211ull;
  return h;
}

} // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
  const std::size_t steps = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 200;
  const std::size_t threads = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1;
  const std::size_t repeats = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 3;
  if (n < 2 || steps < 1 || threads < 1 || threads > max_loop_threads || repeats < 1) {
    std::fprintf(stderr, "usage: bench_threads N [steps] [threads] [repeats], N >= 2, "
                         "steps >= 1, 1 <= threads <= 64, repeats >= 1\n");
    return 2;
  }
  const LoopThreads scope(threads);
  const double peak_before = peak_kib();
  const ContactLaw law = Hertz{};
  Packing p = random_packing(composition_from_fn(1.0 / 1.4, 0.5, n), 0.86, 3);
  const double skin = default_skin(p);

  // A random placement at phi = 0.86 has overlaps of any size and relaxes fast, rebuilding the
  // lists all the time: a loose descent first, so that both loops then work on a packing like
  // the protocols' own.
  Fire2Minimiser fire;
  const char* tmp = std::getenv("TMPDIR");
  const std::string cache = std::string(tmp && *tmp ? tmp : "/tmp") + "/bijam-bench-threads-" +
                            std::to_string(n) + ".bin";
  const std::streamsize bytes = static_cast<std::streamsize>(p.pos.size() * sizeof(double));
  std::ifstream cached(cache, std::ios::binary);
  if (!(cached && cached.read(reinterpret_cast<char*>(p.pos.data()), bytes) &&
        cached.gcount() == bytes)) {
    p = random_packing(composition_from_fn(1.0 / 1.4, 0.5, n), 0.86, 3); // a short file's rest
    MinimiserSettings loose;
    loose.force_tolerance = 1e-4;
    loose.max_iterations = n >= 1000000 ? 5000 : 20000;
    EnergyLandscape prep(p, law, skin);
    fire.minimise(prep, loose);
    const std::string part = cache + ".tmp";
    std::ofstream out(part, std::ios::binary);
    out.write(reinterpret_cast<const char*>(p.pos.data()), bytes);
    out.close();
    if (out)
      std::rename(part.c_str(), cache.c_str());
  }

  double fire_wall = 1e300, dem_wall = 1e300;
  std::size_t fire_evals = 0, pairs = 0, fire_builds = 0, dem_builds = 0;
  std::uint64_t fire_sum = 0, dem_sum = 0;
  for (std::size_t r = 0; r < repeats; ++r) {
    {
      Packing fire_packing = p;
      EnergyLandscape landscape(fire_packing, law, skin);
      MinimiserSettings fixed;
      fixed.force_tolerance = 1e-300;
      fixed.max_iterations = steps;
      landscape.neighbours().build(fire_packing);
      const std::size_t builds0 = landscape.neighbours().builds();
      const double f0 = wall_seconds();
      const MinimiserReport report = fire.minimise(landscape, fixed);
      fire_wall = std::min(fire_wall, wall_seconds() - f0);
      fire_evals = report.force_evaluations;
      fire_sum = checksum(fire_packing.pos);
      fire_builds = landscape.neighbours().builds() - builds0;
    }
    const DemTimescales ts = dem_timescales(law, p, 0.1);
    DemSystem sys(p, random_velocities(p.size(), 1e-4, 11), law, calibrated_psi(law, 0.9), skin);
    sys.set_dt(ts.t_c_min / 50.0);
    const FixedBox box{sys.packing().box};
    const std::size_t builds0 = sys.neighbours().builds();
    const double d0 = wall_seconds();
    sys.advance(steps, box, [] { return false; });
    dem_wall = std::min(dem_wall, wall_seconds() - d0);
    pairs = sys.neighbours().pairs().size();
    dem_sum = checksum(sys.packing().pos);
    dem_builds = sys.neighbours().builds() - builds0;
  }

  const double per_disk = (peak_kib() - peak_before) * 1024.0 / static_cast<double>(n);
  std::printf("%8s %6s %3s %12s %12s %10s %8s %18s %18s %10s\n", "N", "steps", "T", "fire_ns/p-st",
              "dem_ns/p-st", "pairs/N", "B/disk", "fire_checksum", "dem_checksum", "builds f/d");
  std::printf("%8zu %6zu %3zu %12.2f %12.2f %10.2f %8.0f %18llx %18llx %6zu/%zu\n", n, steps,
              threads, 1e9 * fire_wall / (static_cast<double>(n) * static_cast<double>(fire_evals)),
              1e9 * dem_wall / (static_cast<double>(n) * static_cast<double>(steps)),
              static_cast<double>(pairs) / static_cast<double>(n), per_disk,
              static_cast<unsigned long long>(fire_sum), static_cast<unsigned long long>(dem_sum),
              fire_builds, dem_builds);
  return 0;
}
