#include "dem/dashpot.hpp"
#include "packing/composition.hpp"
#include "packing/elastic_force_kernel.hpp"
#include "packing/harmonic_law.hpp"
#include "packing/hertz_law.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/random.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

using namespace bijam;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Forces, energy, virial and contacts from the near pairs and from the whole
// Verlet list (near fraction 1), along a random walk under compression that
// refreshes the near pairs many times between rebuilds.
template <class Law, class Damping> void check_same_sums(const Law& law, const Damping& damping) {
  for (double delta : {0.15, 0.7}) {
    Packing p = random_packing(composition_from_xs(delta, 0.3, 600), 0.84, 31);
    NeighbourList near(default_skin(p), 0.05), whole(default_skin(p), 1.0);
    PairScratch near_scratch, whole_scratch;
    std::vector<double> f_near, f_whole;
    Rng rng(3);
    std::vector<double> v(p.pos.size());
    for (double& x : v)
      x = rng.uniform(-1e-3, 1e-3);
    const double step = 0.004 * default_skin(p);
    for (int k = 0; k < 200; ++k) {
      for (double& x : p.pos)
        x += rng.uniform(-step, step);
      p.set_phi(p.phi() * 1.0001);
      near.update(p);
      whole.update(p);
      const ForceSummary a =
          pair_forces_into(p, near, law, f_near, near_scratch, v.data(), damping);
      const ForceSummary b =
          pair_forces_into(p, whole, law, f_whole, whole_scratch, v.data(), damping);
      INFO("delta = " << delta << ", step " << k);
      REQUIRE(same_bits(f_near, f_whole));
      REQUIRE(same_bits(a.energy, b.energy));
      REQUIRE(same_bits(a.virial, b.virial));
      REQUIRE(a.contacts == b.contacts);
      REQUIRE(same_bits(a.max_overlap, b.max_overlap));
    }
    CHECK(near.near_refreshes() > 2 * near.builds());
    CHECK(near.pairs().size() < whole.pairs().size());
    CHECK(near_scratch.rsum.size() == near.pairs().size());
  }
}

} // namespace

TEST_CASE("near pairs give the Verlet list's forces and totals to the bit",
          "[packing][neighbours][forces]") {
  SECTION("harmonic") {
    check_same_sums(Harmonic{}, Undamped{});
  }
  SECTION("Hertz") {
    check_same_sums(Hertz{}, Undamped{});
  }
  SECTION("Hertz with the DEM's dashpot") {
    check_same_sums(Hertz{}, Dashpot{1e-4, 0.3, 0.01});
  }
}
