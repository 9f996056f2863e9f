#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/random.hpp"
#include "packing/space_filling_order.hpp"
#include "protocol/protocol_run.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>

using namespace bijam;

TEST_CASE("the Hilbert index visits every cell once, each a neighbour of the last",
          "[packing][order]") {
  for (int bits : {1, 3, 5}) {
    const std::uint32_t n = std::uint32_t{1} << bits;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> at(std::size_t{n} * n, {n, n});
    for (std::uint32_t x = 0; x < n; ++x)
      for (std::uint32_t y = 0; y < n; ++y) {
        const std::uint64_t d = hilbert_index(x, y, bits);
        REQUIRE(d < at.size());
        REQUIRE(at[d].first == n); // not visited twice
        at[d] = {x, y};
      }
    for (std::size_t d = 1; d < at.size(); ++d) {
      const long dx =
          std::labs(static_cast<long>(at[d].first) - static_cast<long>(at[d - 1].first));
      const long dy =
          std::labs(static_cast<long>(at[d].second) - static_cast<long>(at[d - 1].second));
      CHECK(dx + dy == 1);
    }
  }
}

namespace {

using Disk = std::tuple<double, double, double, Species>;

std::multiset<Disk> disks_of(const Packing& p) {
  std::multiset<Disk> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    out.emplace(p.pos[2 * i], p.pos[2 * i + 1], p.radius[i], p.species[i]);
  return out;
}

// The draw random_packing makes before relabelling: the species stay in the
// order empty_packing lists them.
Packing unordered_draw(const Composition& c, double phi, std::uint64_t seed) {
  Packing p = empty_packing(c, phi);
  Rng rng(seed);
  for (double& x : p.pos)
    x = rng.uniform(0.0, p.box);
  return p;
}

double mean_label_distance(const Packing& p) {
  NeighbourList list(default_skin(p));
  list.build(p);
  double sum = 0.0;
  for (const PairIndex& pr : list.pairs())
    sum += std::fabs(static_cast<double>(pr.i) - static_cast<double>(pr.j));
  return sum / static_cast<double>(list.pairs().size());
}

} // namespace

TEST_CASE("the random packing is the same disks, relabelled along the curve", "[packing][order]") {
  const Composition c = composition_from_xs(0.15, 0.1, 4000);
  const Packing raw = unordered_draw(c, 0.3, 5);
  const Packing p = random_packing(c, 0.3, 5);
  CHECK(p.box == raw.box);
  CHECK(disks_of(p) == disks_of(raw));
  // Labels follow the curve: near disks carry near labels. In random order a
  // neighbour's label is N/3 away on average; along the curve N/64 (measured).
  const double n = static_cast<double>(c.total());
  CHECK(mean_label_distance(raw) > 0.25 * n);
  CHECK(mean_label_distance(p) < 0.05 * n);
  // Species are not grouped by label any more, and not biased along it: the
  // first half of the labels holds half of the large disks within 5 sigma.
  std::size_t large_first_half = 0;
  for (std::size_t i = 0; i < c.total() / 2; ++i)
    large_first_half += p.species[i] == Species::Large ? 1 : 0;
  const double expected = 0.5 * static_cast<double>(c.n_large);
  CHECK(std::fabs(static_cast<double>(large_first_half) - expected) <
        5.0 * std::sqrt(expected * 0.5));
}

TEST_CASE("both backends start from the same relabelled disks", "[packing][order][protocol]") {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 300);
  r.seed = 11;
  const ProtocolRun fire(r, "fire");
  const ProtocolRun dem(r, "dem");
  CHECK(fire.packing.pos == dem.packing.pos);
  CHECK(fire.packing.radius == dem.packing.radius);
  CHECK(fire.packing.species == dem.packing.species);
  CHECK(disks_of(fire.packing) == disks_of(unordered_draw(r.composition, r.phi_init, r.seed)));
}
