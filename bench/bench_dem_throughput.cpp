// Throughput of the DEM step (particle-steps per wall second, one core) on dense
// Hertzian packings at phi ~ 0.85 with Verlet lists, as the issue specifies:
// N = 5000, delta = 0.9 and 0.1 at X_S = 0.5, and the 50:50 mixture (delta = 1/1.4).
// With --dimension 3, spheres at phi = 0.70 (above every 3D phi_J of these mixtures, as
// 0.85 is above the disks'): delta 0.9 X_S 0.5, delta 0.4 X_S 0.3 (in the 3D corner grid;
// delta 0.1 X_S 0.5 would leave 5 large spheres in 5000) and the 50:50 mixture.
//
//   bench_dem_throughput [N] [steps] [--dimension 2|3] [--write-lammps PREFIX]
//
// With --write-lammps, each prepared configuration is also written as PREFIX_<case>.data
// (LAMMPS atom_style sphere) with PREFIX_<case>.vel holding the dt, skin and step count,
// for bench/lammps_compare.sh.
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>
#include <numbers>
#include <string>

using namespace bijam;

namespace {

struct Case {
  const char* name;
  Composition composition;
};

// A dense packing at phi without the arbitrary overlaps of a random placement:
// random at a low phi, then compressed to phi under strong drag and relaxed.
DemSystem prepare(const Composition& c, double phi, std::uint64_t seed, double& dt) {
  const ContactLaw law = Hertz{};
  Packing p = random_packing(c, 0.5, seed);
  const double skin = default_skin(p);
  const DemTimescales ts = dem_timescales(law, p, 0.1);
  dt = ts.t_c_min / 50.0;
  DemSystem sys(p, std::vector<double>(p.coordinates(), 0.0), law, calibrated_psi(law, 0.9), skin);
  sys.set_dt(dt);
  sys.set_drag(2.0 / ts.t_c);
  const double l0 = sys.packing().box;
  const double l1 = box_for_phi(sys.packing().particle_volume(), phi, p.dimension);
  struct Ramp {
    double l0, l1, t1;
    double box(double t) const { return t >= t1 ? l1 : l0 + (l1 - l0) * t / t1; }
    double strain_rate(double t) const { return t >= t1 ? 0.0 : (l1 - l0) / t1 / box(t); }
  } ramp{l0, l1, 300.0 * ts.t_c};
  sys.advance(static_cast<std::size_t>(400.0 * ts.t_c / dt), ramp, [] { return false; });
  sys.set_drag(0.0);
  return sys;
}

void write_lammps(const std::string& prefix, const char* name, const DemSystem& sys, double dt,
                  std::size_t steps) {
  const Packing& p = sys.packing();
  const std::string data = fmt::format("{}_{}.data", prefix, name);
  std::FILE* f = std::fopen(data.c_str(), "w");
  if (!f) {
    std::perror(data.c_str());
    std::exit(1);
  }
  const int d = p.dimension;
  // Masses follow bijam (m = (2r)^d, m_L = 1). This LAMMPS (2021) computes a disk's mass as a
  // sphere's, 4/3 pi r^3 rho, also in 2D, so rho = 3 / (pi r) per disk and 6 / pi for spheres.
  std::fprintf(f, "bijam configuration %s\n\n%zu atoms\n1 atom types\n\n", name, p.size());
  if (d == 3)
    std::fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms # sphere\n\n",
                 p.box, p.box, p.box);
  else
    std::fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n",
                 p.box, p.box);
  const auto wrapped = [&](std::size_t i, int k) {
    const double x = p.pos[static_cast<std::size_t>(d) * i + static_cast<std::size_t>(k)];
    return x - p.box * std::floor(x / p.box);
  };
  const auto component = [&](const std::vector<double>& v, std::size_t i, int k) {
    return k < d ? v[static_cast<std::size_t>(d) * i + static_cast<std::size_t>(k)] : 0.0;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double density = d == 3 ? 6.0 / std::numbers::pi : 3.0 / (std::numbers::pi * p.radius[i]);
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2.0 * p.radius[i], density,
                 wrapped(i, 0), wrapped(i, 1), d == 3 ? wrapped(i, 2) : 0.0);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%zu %.17g %.17g %.17g 0 0 0\n", i + 1, component(sys.velocities(), i, 0),
                 component(sys.velocities(), i, 1), component(sys.velocities(), i, 2));
  std::fclose(f);
  const std::string info = fmt::format("{}_{}.vars", prefix, name);
  f = std::fopen(info.c_str(), "w");
  // The elastic virial pressure, to check that LAMMPS sees the same forces.
  std::fprintf(f, "dt %.17g\nskin %.17g\nsteps %zu\nN %zu\nvirial_pressure %.17g\n", dt,
               sys.neighbours().skin(), steps, p.size(),
               sys.totals().virial / (static_cast<double>(d) * p.box_volume()));
  std::fclose(f);
}

// On a shared machine the wall clock also counts the time spent descheduled; the
// thread's CPU time does not, and LAMMPS's "% CPU use" gives it the same measure.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

int main(int argc, char** argv) {
  std::size_t n = 5000;
  std::size_t steps = 4000;
  std::string lammps_prefix;
  int dimension = 2;
  int positional = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--write-lammps" && a + 1 < argc)
      lammps_prefix = argv[++a];
    else if (arg == "--dimension" && a + 1 < argc)
      dimension = std::atoi(argv[++a]);
    else if (positional++ == 0)
      n = std::strtoul(argv[a], nullptr, 10);
    else
      steps = std::strtoul(argv[a], nullptr, 10);
  }
  if (!valid_dimension(dimension)) {
    std::fprintf(stderr, "--dimension must be 2 or 3, not %d\n", dimension);
    return 2;
  }
  const bool spheres = dimension == 3;
  const Case cases[] = {
      {"delta0.9_xs0.5", composition_from_xs(0.9, 0.5, n, dimension)},
      spheres ? Case{"delta0.4_xs0.3", composition_from_xs(0.4, 0.3, n, dimension)}
              : Case{"delta0.1_xs0.5", composition_from_xs(0.1, 0.5, n, dimension)},
      {"mix50_50", composition_from_fn(1.0 / 1.4, 0.5, n, dimension)},
  };
  const double phi = spheres ? 0.70 : 0.85;
  // pairs/N: the near pairs the force loop visits; verlet/N: the list they are
  // refreshed from (refreshes), rebuilt from the cells (rebuilds); sweeps: the
  // steps whose displacements were checked disk by disk, not bounded by max |v| dt.
  std::printf("%-16s %6s %6s %8s %8s %8s %8s %10s %10s %8s %12s %14s\n", "case", "N_L", "N_S",
              "phi", "pairs/N", "verlet/N", "Z", "refreshes", "rebuilds", "sweeps", "Mp-st/s wall",
              "Mp-st/s CPU");
  double per_particle[3] = {0, 0, 0};
  int k = 0;
  for (const Case& c : cases) {
    double dt = 0.0;
    DemSystem sys = prepare(c.composition, phi, 7, dt);
    // Vibrations to integrate: velocities of a warm packing, not a frozen one.
    {
      const auto v = random_velocities(sys.packing().size(), 1e-4, 11, dimension);
      sys.reset(sys.packing().pos, sys.packing().box, v);
    }
    if (!lammps_prefix.empty())
      write_lammps(lammps_prefix, c.name, sys, dt, steps);
    const std::size_t builds0 = sys.neighbours().builds();
    const std::size_t refreshes0 = sys.neighbours().near_refreshes();
    const std::size_t sweeps0 = sys.neighbours().displacement_sweeps();
    const FixedBox box{sys.packing().box};
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    sys.advance(steps, box, [] { return false; });
    const double cpu = cpu_seconds() - c0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double work = static_cast<double>(n) * static_cast<double>(steps);
    per_particle[k++] = work / cpu;
    const double per_disk = 1.0 / static_cast<double>(n);
    std::printf("%-16s %6zu %6zu %8.4f %8.2f %8.2f %8.3f %10zu %10zu %8zu %12.2f %14.2f\n", c.name,
                c.composition.n_large, c.composition.n_small, sys.phi(),
                static_cast<double>(sys.neighbours().pairs().size()) * per_disk,
                static_cast<double>(sys.neighbours().verlet_pairs().size()) * per_disk,
                2.0 * static_cast<double>(sys.totals().contacts) * per_disk,
                sys.neighbours().near_refreshes() - refreshes0, sys.neighbours().builds() - builds0,
                sys.neighbours().displacement_sweeps() - sweeps0, work / wall / 1e6,
                work / cpu / 1e6);
  }
  std::printf("slowdown %s vs delta 0.9 per particle-step (CPU time): %.3f\n", cases[1].name,
              per_particle[0] / per_particle[1]);
  return 0;
}
