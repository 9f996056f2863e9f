#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"
#include "packing/random.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fmt/format.h>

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

// p with every disk moved by `distance` in a random direction.
Packing moved_by(const Packing& p, double distance, std::uint64_t seed) {
  Rng rng(seed);
  Packing moved = p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = rng.uniform(0.0, 2.0 * M_PI);
    moved.pos[2 * i] += distance * std::cos(a);
    moved.pos[2 * i + 1] += distance * std::sin(a);
  }
  return moved;
}

// 400 disks at phi 0.8, their list just built with a near reach of a fifth of the skin.
struct BuiltList {
  Packing packing;
  NeighbourList list;
};

BuiltList built_list() {
  Packing p = random_packing(composition_from_xs(0.5, 0.5, 400), 0.8, 17);
  NeighbourList list(default_skin(p), 0.2);
  list.build(p);
  return {std::move(p), std::move(list)};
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
      CHECK(normalised(list.verlet_pairs()) == normalised(brute_force_pairs(p, skin)));
      CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, list.near_reach())));
    }
  }
}

TEST_CASE("small boxes fall back to a full sweep and stay exact", "[packing][neighbours]") {
  const Composition c = composition_from_xs(0.5, 0.5, 12);
  Packing p = random_packing(c, 0.4, 3);
  NeighbourList list(0.05);
  list.build(p);
  CHECK(normalised(list.verlet_pairs()) == normalised(brute_force_pairs(p, 0.05)));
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
    CHECK(list.near_refreshes() > list.builds());
    // After a rebuild the list equals brute force with the skin.
    list.build(p);
    CHECK(normalised(list.verlet_pairs()) == normalised(brute_force_pairs(p, list.skin())));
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
    const Packing under = moved_by(p, 0.499 * skin, 99);
    CHECK_FALSE(list.needs_rebuild(under));
    // Moves that large outrun the near pairs, which are refreshed without a rebuild
    // as long as the Verlet list still holds every pair within near_reach of contact.
    CHECK(list.near_pairs_stale(under));
    const std::size_t builds = list.builds();
    list.update(under);
    CHECK(list_covers_contacts(list, under));
    CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(under, list.near_reach())));
    CHECK(list.builds() == builds + 1); // 0.499 skin is beyond (skin - near_reach) / 2

    Packing over = p;
    over.pos[0] += 0.501 * skin;
    CHECK(list.needs_rebuild(over));
    list.update(over);
    CHECK(normalised(list.verlet_pairs()) == normalised(brute_force_pairs(over, skin)));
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
  CHECK(normalised(list.verlet_pairs()) == normalised(brute_force_pairs(p, 4.0 * skin)));
  CHECK(list.verlet_pairs().size() > brute_force_pairs(p, skin).size());
  CHECK_FALSE(list.update(p));
}

TEST_CASE("near pairs: moves under half the near reach keep them, over it refresh them from the "
          "Verlet list without a rebuild",
          "[packing][neighbours]") {
  for (double delta : {0.1, 0.5, 1.0}) {
    const Composition c = composition_from_xs(delta, 0.5, 400);
    const Packing p = random_packing(c, 0.8, 17);
    NeighbourList list(default_skin(p), 0.2);
    list.build(p);
    const double reach = list.near_reach();
    REQUIRE(reach == Approx(0.2 * list.skin()));
    const Packing under = moved_by(p, 0.499 * reach, 5);
    INFO("delta = " << delta);
    CHECK_FALSE(list.near_pairs_stale(under));
    CHECK_FALSE(list.update(under));
    CHECK(list_covers_contacts(list, under));

    Packing over = under;
    over.pos[2] = p.pos[2] - 0.51 * reach;
    over.pos[3] = p.pos[3];
    CHECK(list.near_pairs_stale(over));
    CHECK_FALSE(list.needs_rebuild(over, reach));
    CHECK(list.update(over));
    CHECK(list.builds() == 1);
    CHECK(list.near_refreshes() == 2);
    CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(over, reach)));
  }
}

TEST_CASE("near pairs cover every contact along a random walk under compression",
          "[packing][neighbours]") {
  for (double fraction : {0.05, 0.3, 1.0}) {
    const Composition c = composition_from_xs(0.3, 0.4, 500);
    Packing p = random_packing(c, 0.75, 23);
    NeighbourList list(default_skin(p), fraction);
    list.build(p);
    Rng rng(8);
    const double step = 0.02 * default_skin(p);
    for (int k = 0; k < 300; ++k) {
      for (double& x : p.pos)
        x += rng.uniform(-step, step);
      p.set_phi(p.phi() * 1.0002);
      list.update(p);
      INFO("fraction = " << fraction << ", step " << k);
      REQUIRE(list_covers_contacts(list, p));
    }
    // The near pairs are a subsequence of the Verlet list, in its order.
    const auto& near = list.pairs();
    const auto& source = list.near_source();
    REQUIRE(near.size() == source.size());
    for (std::size_t k = 0; k < near.size(); ++k) {
      CHECK(list.verlet_pairs()[source[k]].i == near[k].i);
      CHECK(list.verlet_pairs()[source[k]].j == near[k].j);
      if (k > 0)
        CHECK(source[k] > source[k - 1]);
    }
    if (fraction < 1.0)
      CHECK(list.near_refreshes() > list.builds());
    else
      CHECK(list.near_refreshes() == list.builds());
  }
}

TEST_CASE("bounded moves skip the displacement sweeps and still cover every contact",
          "[packing][neighbours]") {
  const Composition c = composition_from_xs(0.3, 0.4, 500);
  Packing p = random_packing(c, 0.75, 23);
  NeighbourList list(default_skin(p), 0.3);
  list.build(p);
  Rng rng(8);
  const double step = 0.01 * default_skin(p);
  const int steps = 300;
  for (int k = 0; k < steps; ++k) {
    // Each coordinate moves by at most `step`, so each disk by sqrt(2) step.
    const double moved = std::sqrt(2.0) * step / p.box;
    for (double& x : p.pos)
      x += rng.uniform(-step, step);
    p.set_phi(p.phi() * 1.0002);
    list.update(p, moved);
    INFO("step " << k);
    REQUIRE(list_covers_contacts(list, p));
  }
  CHECK(list.near_refreshes() > list.builds());
  CHECK(list.displacement_sweeps() < steps / 2);
  CHECK(list.displacement_sweeps() >= list.near_refreshes() - 1);
}

TEST_CASE("a disk moved straight by its bound refreshes the near pairs once past half the reach",
          "[packing][neighbours]") {
  auto [p, list] = built_list();
  const double reach = list.near_reach();
  const double stride = 0.3 * reach;
  p.pos[0] += stride;
  CHECK_FALSE(list.update(p, stride / p.box));
  CHECK(list.displacement_sweeps() == 0);
  p.pos[0] += stride; // 0.6 of the reach: a pair may now be missed
  CHECK(list.update(p, stride / p.box));
  CHECK(list.builds() == 1);
  CHECK(list.near_refreshes() == 2);
  CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, reach)));
}

TEST_CASE("a plain update measures the displacements that bounded ones then add to",
          "[packing][neighbours]") {
  auto [p, list] = built_list();
  const double reach = list.near_reach();
  p.pos[0] += 0.4 * reach;
  CHECK_FALSE(list.update(p)); // measured: 0.4 of the reach, under half of it
  CHECK(list.displacement_sweeps() == 1);
  p.pos[0] += 0.2 * reach;
  CHECK(list.update(p, 0.2 * reach / p.box)); // 0.6 in all
  CHECK(list.near_refreshes() == 2);
  CHECK(normalised(list.pairs()) == normalised(brute_force_pairs(p, reach)));
}

TEST_CASE("a near-pair fraction outside (0, 1] is refused", "[packing][neighbours]") {
  CHECK_THROWS_WITH(NeighbourList(0.1, 0.0), Catch::Contains("must be in (0, 1]"));
  CHECK_THROWS_WITH(NeighbourList(0.1, 1.5), Catch::Contains("must be in (0, 1]"));
}

// A small delta at a large X_S leaves few large spheres in a box a couple of diameters wide:
// the list refuses it (the minimum image would miss contacts), saying why in 3D words.
TEST_CASE("a box narrower than twice the interaction range is refused, naming the large "
          "particles",
          "[neighbour]") {
  const Composition c = composition_from_xs(0.1, 0.4, 5000, 3);
  REQUIRE(c.n_large < 10);
  const Packing p = random_packing(c, 0.85, 1);
  NeighbourList list(0.025);
  try {
    list.build(p);
    FAIL("a box of side " << p.box << " was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains(fmt::format("({} large spheres of 5000)", c.n_large)) &&
                         Catch::Contains("use more spheres"));
  }
}
