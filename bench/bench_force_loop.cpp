// Cost of the pair force loop, the neighbour-list build and a FIRE step at
// realistic overlaps: the three things a compress-and-minimise run spends its
// time on. Usage: bench_force_loop [N = 5000] [repeats = 200]
#include "fire/fire2.hpp"
#include "packing/composition.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/pair_forces.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <time.h>
#include <vector>

using namespace bijam;

namespace {

// CPU time of this process rather than wall time, so that other jobs sharing the
// machine inflate the numbers less (caches are still shared).
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

double seconds_since(double t0) {
  return Clock::now() - t0;
}

struct Case {
  std::string name;
  Composition composition;
};

// Keeps the optimiser from discarding work whose result is never read.
volatile double sink = 0.0;

} // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 5000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 200;
  const double phi = 0.85;
  const std::vector<Case> cases = {
      {"d=1/1.4 fn=0.5", composition_from_fn(1.0 / 1.4, 0.5, n)},
      {"d=0.1 XS=0.5", composition_from_xs(0.1, 0.5, n)},
      {"d=0.9 XS=0.5", composition_from_xs(0.9, 0.5, n)},
  };
  const std::vector<ContactLaw> laws = {Harmonic{}, Hertz{}};

  std::printf("N = %zu, phi = %.2f, %d repeats, skin = default_skin (r_S / 2), CPU time\n\n", n,
              phi, repeats);
  std::printf("%-15s %-8s %8s %8s %10s %9s %11s %11s %10s %10s\n", "case", "law", "pairs/N",
              "cont/N", "<alpha>", "fire_its", "ns/pair", "ns/contact", "eval_us", "fire_it/s");
  for (const Case& k : cases) {
    for (const ContactLaw& law : laws) {
      Packing p = random_packing(k.composition, phi, 1);
      EnergyLandscape landscape(p, law, default_skin(p));
      // A quick relaxation from the random overlaps down to those of a packing
      // near its minimum, which are what the force loop sees in production.
      MinimiserSettings quick;
      quick.force_tolerance = 1e-6;
      quick.max_iterations = 50'000;
      Fire2Minimiser fire;
      const MinimiserReport relax = fire.minimise(landscape, quick);

      NeighbourList& list = landscape.neighbours();
      list.build(p);
      std::vector<double> force;
      ForceSummary s = elastic_forces(p, list, law, force);
      double mean_overlap = 0.0;
      for_each_contact(p, list, [&](const Contact& c) { mean_overlap += c.alpha; });
      mean_overlap /= static_cast<double>(s.contacts > 0 ? s.contacts : 1);

      // The minimisers' kernel, with its scratch kept between calls as they keep it.
      PairScratch scratch;
      auto t0 = Clock::now();
      for (int r = 0; r < repeats; ++r)
        sink = sink + std::visit(
                          [&](const auto& l) {
                            return elastic_forces_into(p, list, l, force, scratch).energy;
                          },
                          law);
      const double loop_s = seconds_since(t0);

      // One landscape evaluation also checks the list against the displacements.
      t0 = Clock::now();
      for (int r = 0; r < repeats; ++r)
        sink = sink + landscape.evaluate(force).energy;
      const double eval_s = seconds_since(t0);

      // FIRE steps after a small affine compression, as in one step of a branch.
      p.set_phi(p.phi() * 1.001);
      MinimiserSettings step;
      step.force_tolerance = 1e-13;
      step.max_iterations = static_cast<std::size_t>(repeats) * 10;
      t0 = Clock::now();
      const MinimiserReport run = fire.minimise(landscape, step);
      const double fire_s = seconds_since(t0);

      const double calls = static_cast<double>(repeats);
      const double pairs = static_cast<double>(list.pairs().size());
      std::printf("%-15s %-8s %8.2f %8.2f %10.3e %9zu %11.2f %11.2f %10.1f %10.0f\n",
                  k.name.c_str(), contact_law_name(law).c_str(), pairs / static_cast<double>(n),
                  static_cast<double>(s.contacts) / static_cast<double>(n), mean_overlap,
                  relax.iterations, 1e9 * loop_s / (calls * pairs),
                  1e9 * loop_s / (calls * static_cast<double>(s.contacts)), 1e6 * eval_s / calls,
                  static_cast<double>(run.iterations) / fire_s);
      std::fflush(stdout);
    }
  }

  std::printf("\nneighbour-list build at phi = %.2f (relaxed, harmonic)\n", phi);
  std::printf("%-15s %8s %10s %10s %12s\n", "case", "skin", "pairs/N", "build_us", "ns/particle");
  for (const Case& k : cases) {
    Packing p = random_packing(k.composition, phi, 1);
    EnergyLandscape landscape(p, Harmonic{}, default_skin(p));
    MinimiserSettings quick;
    quick.force_tolerance = 1e-6;
    quick.max_iterations = 50'000;
    Fire2Minimiser().minimise(landscape, quick);
    NeighbourList list(default_skin(p));
    list.build(p);
    const auto t0 = Clock::now();
    for (int r = 0; r < repeats; ++r)
      list.build(p);
    const double build_s = seconds_since(t0) / repeats;
    std::printf("%-15s %8.4f %10.2f %10.1f %12.1f\n", k.name.c_str(), list.skin(),
                static_cast<double>(list.pairs().size()) / static_cast<double>(n), 1e6 * build_s,
                1e9 * build_s / static_cast<double>(n));
  }
  return sink == 12345.678 ? 1 : 0;
}
