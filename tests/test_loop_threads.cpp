// Threads inside one run: the same bits for every thread count. Every array a run's loops
// produce (the neighbour lists, the forces and their totals, a FIRE minimisation, a DEM
// stretch) is compared byte by byte for T = 1, 2 and 3 at N = 20000, where every loop is
// split (min_items_per_thread) and every chunked sum has many chunks (reduction_chunk).
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "fire/fire2.hpp"
#include "packing/composition.hpp"
#include "packing/elastic_force_kernel.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/error.hpp"
#include "packing/harmonic_law.hpp"
#include "packing/hertz_law.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/loop_threads.hpp"
#include "packing/neighbour_list.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace bijam;

namespace {

constexpr std::size_t thread_counts[] = {1, 2, 3};

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

bool same_pairs(const std::vector<PairIndex>& a, const std::vector<PairIndex>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](auto l, auto r) {
           return l.i == r.i && l.j == r.j;
         });
}

// The pairs as unordered pairs, sorted: a list keeps a pair of two species from the smaller
// disk's end, the O(N^2) reference from the lower label's.
std::vector<PairIndex> as_set(std::vector<PairIndex> pairs) {
  for (PairIndex& pr : pairs)
    if (pr.i > pr.j)
      std::swap(pr.i, pr.j);
  std::sort(pairs.begin(), pairs.end(),
            [](auto l, auto r) { return l.i != r.i ? l.i < r.i : l.j < r.j; });
  return pairs;
}

bool same_summary(const ForceSummary& a, const ForceSummary& b) {
  return same_bits(a.energy, b.energy) && same_bits(a.virial, b.virial) &&
         a.contacts == b.contacts && same_bits(a.max_overlap, b.max_overlap);
}

// A 50:50 mixture above jamming, so that most near pairs touch.
Packing dense_mixture(std::size_t n, double delta, std::uint64_t seed) {
  return random_packing(composition_from_fn(delta, 0.5, n), 0.86, seed);
}

} // namespace

TEST_CASE("a loop-threads scope sets the calling thread's count and restores it") {
  REQUIRE(loop_threads() == 1);
  {
    const LoopThreads two(2);
    CHECK(loop_threads() == 2);
    {
      const LoopThreads three(3);
      CHECK(loop_threads() == 3);
    }
    CHECK(loop_threads() == 2);
  }
  CHECK(loop_threads() == 1);
  CHECK_THROWS_AS(LoopThreads(0), InputError);
  CHECK_THROWS_AS(LoopThreads(max_loop_threads + 1), InputError);
}

TEST_CASE("the threads' parts cover every item once and a part's failure reaches the caller") {
  const LoopThreads three(3);
  const std::size_t n = 10 * min_items_per_thread + 7;
  std::vector<int> seen(n, 0);
  parallel_ranges(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k)
      ++seen[k];
  });
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  CHECK_THROWS_AS(on_threads(3,
                             [](std::size_t t, std::size_t) {
                               if (t == 2)
                                 throw std::runtime_error("part 2 failed");
                             }),
                  std::runtime_error);
}

TEST_CASE("a chunked sum is the one-chain sum up to a chunk, and the chunks' sum beyond") {
  std::vector<double> x(3 * reduction_chunk + 11);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 1.0 / static_cast<double>(k + 3); // sums whose rounding depends on the order
  auto chain = [&](std::size_t b, std::size_t e) {
    double s = 0.0;
    for (std::size_t k = b; k < e; ++k)
      s += x[k];
    return s;
  };
  auto add = [](double total, double part) { return total + part; };
  CHECK(same_bits(chunked_sum(reduction_chunk, 0.0, chain, add), chain(0, reduction_chunk)));
  double by_chunks = 0.0;
  for (std::size_t b = 0; b < x.size(); b += reduction_chunk)
    by_chunks += chain(b, std::min(x.size(), b + reduction_chunk));
  for (std::size_t t : thread_counts) {
    const LoopThreads scope(t);
    CHECK(same_bits(chunked_sum(x.size(), 0.0, chain, add), by_chunks));
  }
}

TEST_CASE("neighbour lists are the same pairs, in the same order, on any number of threads") {
  for (double delta : {0.15, 0.714}) {
    const Packing p = dense_mixture(20000, delta, 5);
    NeighbourList reference(default_skin(p));
    reference.build(p);
    CHECK(same_pairs(as_set(reference.verlet_pairs()), brute_force_pairs(p, default_skin(p))));
    for (std::size_t t : thread_counts) {
      const LoopThreads scope(t);
      NeighbourList list(default_skin(p));
      list.build(p);
      CHECK(same_pairs(list.verlet_pairs(), reference.verlet_pairs()));
      CHECK(same_pairs(list.pairs(), reference.pairs()));
      CHECK(same_bits(list.near_source(), reference.near_source()));
    }
  }
}

TEST_CASE("pair forces and their totals are the same bits on any number of threads") {
  const Packing p = dense_mixture(20000, 1.0 / 1.4, 7);
  NeighbourList list(default_skin(p));
  list.build(p);
  REQUIRE(list.pairs().size() > 4 * reduction_chunk);
  // The serial reference: each pair's force added in list order, the totals in chunks.
  PairScratch reference_scratch;
  std::vector<double> reference(2 * p.size(), 0.0);
  pair_terms_into(p, list, Hertz{}, reference_scratch);
  for (std::size_t k = 0; k < list.pairs().size(); ++k) {
    const PairIndex pr = list.pairs()[k];
    reference[2 * pr.i] += reference_scratch.fx[k];
    reference[2 * pr.i + 1] += reference_scratch.fy[k];
    reference[2 * pr.j] -= reference_scratch.fx[k];
    reference[2 * pr.j + 1] -= reference_scratch.fy[k];
  }
  const ForceSummary reference_totals = chunked_pair_summary(reference_scratch);
  CHECK(reference_totals.contacts > 0);
  for (std::size_t t : thread_counts) {
    const LoopThreads scope(t);
    PairScratch scratch;
    std::vector<double> force;
    const ForceSummary totals = elastic_forces_into(p, list, Hertz{}, force, scratch);
    CHECK(same_bits(force, reference));
    CHECK(same_summary(totals, reference_totals));
    std::vector<double> scattered(2 * p.size());
    scatter_pair_forces(list, scratch, scattered, 1.0);
    CHECK(same_bits(scattered, reference));
  }
}

TEST_CASE("a FIRE minimisation of 20000 disks ends on the same bits on any number of threads") {
  const Packing start = dense_mixture(20000, 1.0 / 1.4, 11);
  MinimiserSettings settings;
  settings.force_tolerance = 1e-300; // unreachable: a fixed number of steps
  settings.max_iterations = 600;
  std::vector<double> reference_pos;
  MinimiserReport reference_report;
  for (std::size_t t : thread_counts) {
    const LoopThreads scope(t);
    Packing p = start;
    EnergyLandscape landscape(p, Harmonic{}, default_skin(p));
    Fire2Minimiser fire;
    const MinimiserReport report = fire.minimise(landscape, settings);
    CHECK(report.force_evaluations == settings.max_iterations + 1);
    if (t == 1) {
      reference_pos = p.pos;
      reference_report = report;
      continue;
    }
    CHECK(same_bits(p.pos, reference_pos));
    CHECK(same_bits(report.energy, reference_report.energy));
    CHECK(same_bits(report.max_force, reference_report.max_force));
  }
}

TEST_CASE("a DEM stretch of 20000 disks under compression is the same bits on any threads") {
  Packing start = dense_mixture(20000, 0.4, 13);
  start.set_phi(0.80);
  const ContactLaw law = Hertz{};
  const DemTimescales ts = dem_timescales(law, start, 0.1);
  std::vector<double> reference_pos, reference_vel, reference_force;
  for (std::size_t t : thread_counts) {
    const LoopThreads scope(t);
    DemSystem sys(start, random_velocities(start.size(), 1e-2, 17), law, calibrated_psi(law, 0.9),
                  default_skin(start));
    sys.set_dt(ts.t_c_min / 50.0);
    const double l0 = sys.packing().box;
    struct Shrinking {
      double l0;
      double box(double time) const { return l0 * (1.0 - 1e-3 * time); }
      double strain_rate(double) const { return -1e-3; }
    } box{l0};
    sys.advance(800, box, [] { return false; });
    REQUIRE(sys.neighbours().builds() + sys.neighbours().near_refreshes() > 2);
    if (t == 1) {
      reference_pos = sys.packing().pos;
      reference_vel = sys.velocities();
      reference_force = sys.forces();
      continue;
    }
    CHECK(same_bits(sys.packing().pos, reference_pos));
    CHECK(same_bits(sys.velocities(), reference_vel));
    CHECK(same_bits(sys.forces(), reference_force));
  }
}
