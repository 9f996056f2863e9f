#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/random.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using namespace bijam;

namespace {

std::vector<std::pair<std::uint32_t, std::uint32_t>> normalised(std::vector<PairIndex> v) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (auto p : v)
    out.emplace_back(std::min(p.i, p.j), std::max(p.i, p.j));
  std::sort(out.begin(), out.end());
  return out;
}

// Pairs actually in contact must all be in the list.
bool list_covers_contacts(const NeighbourList& list, const Packing& p) {
  const auto have = normalised(list.pairs());
  for (auto pr : normalised(brute_force_pairs(p, 0.0)))
    if (!std::binary_search(have.begin(), have.end(), pr))
      return false;
  return true;
}

} // namespace

TEST_CASE("cell lists equal the brute-force pair sweep", "[packing][neighbours]") {
  for (double delta : {0.1, 0.5, 1.0}) {
    for (double phi : {0.3, 0.85}) {
      const Composition c = composition_from_xs(delta, 0.5, 600);
      Packing p = random_packing(c, phi, 7);
      const double skin = default_skin(p);
      NeighbourList list(skin);
      list.build(p);
      INFO("delta = " << delta << " phi = " << phi);
      CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, skin)));
    }
  }
}

TEST_CASE("small boxes fall back to a full sweep and stay exact", "[packing][neighbours]") {
  const Composition c = composition_from_xs(0.5, 0.5, 12);
  Packing p = random_packing(c, 0.4, 3);
  NeighbourList list(0.05);
  list.build(p);
  CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, 0.05)));
}

TEST_CASE("the list stays valid under affine compression", "[packing][neighbours]") {
  for (double delta : {0.1, 0.5, 1.0}) {
    const Composition c = composition_from_xs(delta, 0.3, 500);
    Packing p = random_packing(c, 0.5, 11);
    NeighbourList list(default_skin(p));
    list.build(p);
    // Small steps must not trigger a rebuild and must keep every contact listed;
    // the criterion must ask for a rebuild before a contact can be missed.
    double phi = p.phi();
    for (int step = 0; step < 500; ++step) {
      phi *= 1.001;
      p.set_phi(phi);
      list.update(p);
      REQUIRE(list_covers_contacts(list, p));
    }
    CHECK(list.builds() > 1);
    CHECK(list.builds() < 100);
    // After a rebuild the list equals brute force with the skin.
    list.build(p);
    CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, list.skin())));
  }
}

TEST_CASE("moves just under half the skin keep the list, just over rebuild it",
          "[packing][neighbours]") {
  for (double delta : {0.1, 0.5, 1.0}) {
    const Composition c = composition_from_xs(delta, 0.5, 400);
    Packing p = random_packing(c, 0.7, 5);
    const double skin = default_skin(p);
    NeighbourList list(skin);
    list.build(p);
    Rng rng(99);
    Packing under = p;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double a = rng.uniform(0.0, 2.0 * M_PI);
      under.pos[2 * i] += 0.499 * skin * std::cos(a);
      under.pos[2 * i + 1] += 0.499 * skin * std::sin(a);
    }
    CHECK_FALSE(list.needs_rebuild(under));
    CHECK(list_covers_contacts(list, under));

    Packing over = p;
    over.pos[0] += 0.501 * skin;
    CHECK(list.needs_rebuild(over));
    list.update(over);
    CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(over, skin)));
  }
}

TEST_CASE("a new skin rebuilds the list at the next update, to the brute-force pairs of that skin",
          "[packing][neighbours]") {
  const Packing p = random_packing(composition_from_xs(0.3, 0.5, 400), 0.5, 3);
  const double skin = default_skin(p);
  NeighbourList list(skin);
  CHECK(list.update(p));
  CHECK_FALSE(list.update(p));
  list.set_skin(4.0 * skin);
  CHECK(list.needs_rebuild(p));
  CHECK(list.update(p));
  CHECK(list.skin() == 4.0 * skin);
  CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, 4.0 * skin)));
  CHECK(list.pairs().size() > brute_force_pairs(p, skin).size());
  CHECK_FALSE(list.update(p));
}
