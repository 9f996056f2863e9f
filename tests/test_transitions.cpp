#include "backbone/trace.hpp"
#include "backbone/transitions.hpp"
#include "packing/random.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

using namespace bijam;

namespace {

// States on a grid phi_k = 0.80 + k 1e-4 up to 0.90, listed from high to low phi
// as along a decompression. Transitions are put between grid points, so the
// expected phi is the grid point just above them.
constexpr double phi_lo = 0.80, dphi = 1e-4;
constexpr int grid = 1001;

double grid_phi(int k) {
  return phi_lo + k * dphi;
}
// The lowest grid point above phi.
int grid_above(double phi) {
  return static_cast<int>(std::ceil((phi - phi_lo) / dphi));
}

struct Profile {
  double phi_c1 = 0.84005; // rigidity and n_L jump
  double phi_c2 = 0.84005; // n_S rises past n_S*
  double ns_low = 0.05;    // n_S between phi_c1 and phi_c2
  double ns_high = 0.9;    // n_S above phi_c2
};

StateObservables sample(double phi, const Profile& pr) {
  StateObservables s;
  s.phi = phi;
  const bool jammed = phi > pr.phi_c1;
  const double e = phi - pr.phi_c1;
  s.energy_per_particle = jammed ? 1e-3 * e * e : 1e-20;
  s.pressure = jammed ? 0.1 * e : 1e-9;
  s.n_large = jammed ? 0.95 : 0.0;
  s.n_small = !jammed ? 0.0 : (phi > pr.phi_c2 ? pr.ns_high : pr.ns_low);
  // Half the disks large, half small.
  s.n_large_of_all = 0.5 * s.n_large;
  s.n_small_of_all = 0.5 * s.n_small;
  return s;
}

Trace decompression(const Profile& pr) {
  Trace t{"decompression", {}};
  for (int k = grid - 1; k >= 0; --k)
    t.states.push_back(sample(grid_phi(k), pr));
  return t;
}

// These traces set the per-species n_S; the paper's N_S^c / N is tested on its own.
LocatorOptions per_species() {
  LocatorOptions o;
  o.ns_of_all = false;
  return o;
}

// Where grid point k sits in a trace built by decompression().
std::size_t index_of(int k) {
  return static_cast<std::size_t>(grid - 1 - k);
}

} // namespace

TEST_CASE("is_rigid follows the chosen criterion and reads NaN as not rigid", "[transitions]") {
  StateObservables s;
  s.n_large = 0.9; // a backbone, so that the mechanical signal decides
  s.n_large_of_all = 0.45;
  LocatorOptions energy, pressure;
  pressure.criterion = RigidityCriterion::Pressure;
  s.energy_per_particle = 2e-16;
  s.pressure = 0.0;
  CHECK(is_rigid(s, energy));
  CHECK_FALSE(is_rigid(s, pressure));
  s.energy_per_particle = 1e-16;
  s.pressure = 2e-6;
  CHECK_FALSE(is_rigid(s, energy));
  CHECK(is_rigid(s, pressure));
  s.energy_per_particle = std::numeric_limits<double>::quiet_NaN();
  s.pressure = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(is_rigid(s, energy));
  CHECK_FALSE(is_rigid(s, pressure));
}

TEST_CASE("a state with an empty backbone is not rigid, whatever its pressure", "[transitions]") {
  StateObservables s;
  LocatorOptions pressure;
  pressure.criterion = RigidityCriterion::Pressure;
  s.pressure = 1e-3;
  s.energy_per_particle = 1e-6;
  CHECK(is_mechanically_rigid(s, pressure));
  CHECK_FALSE(is_rigid(s, pressure));
  CHECK_FALSE(is_rigid(s, LocatorOptions{}));
  // Without large disks in it, the small ones judge it (a mixture without large
  // disks, X_S = 1).
  s.n_small = 0.7;
  s.n_small_of_all = 0.7;
  CHECK(is_rigid(s, pressure));
  // What is left of an eroding DEM cluster, below the midpoint of the n_L jump, and
  // a few disks in the gas are not the rigid cluster.
  s.n_large = 0.3;
  s.n_large_of_all = 0.1;
  CHECK_FALSE(is_rigid(s, pressure));
  s.n_large = 0.02;
  CHECK_FALSE(is_rigid(s, pressure));
  pressure.min_nl = 0.0;
  CHECK(is_rigid(s, pressure));
  s.n_large = s.n_large_of_all = s.n_small = s.n_small_of_all = 0.0;
  CHECK_FALSE(is_rigid(s, pressure)); // never an empty one
}

TEST_CASE("DEM-like branch: pressure lingers below the cluster, phi_J1 is where the cluster "
          "dissolves",
          "[transitions]") {
  // The cluster exists down to 0.8500 and is gone below; the colliding gas keeps the
  // pressure above the threshold down to 0.8470.
  Trace t{"decompression", {}};
  for (int k = 0; k <= 100; ++k) {
    StateObservables s;
    s.phi = 0.86 - 1e-4 * k;
    s.pressure = s.phi > 0.8469 ? 1e-5 : 1e-8;
    const bool cluster = s.phi > 0.84995;
    s.n_large = cluster ? 0.9 : 0.0;
    s.n_small = cluster ? 0.8 : 0.0;
    s.n_large_of_all = 0.5 * s.n_large;
    s.n_small_of_all = 0.5 * s.n_small;
    // Below the cluster, a remnant of a few large disks lingers for 3e-4 in phi.
    if (!cluster && s.phi > 0.84965)
      s.n_large = 0.04, s.n_large_of_all = 0.02;
    t.states.push_back(s);
  }
  LocatorOptions opt;
  opt.criterion = RigidityCriterion::Pressure;
  opt.pressure_threshold = 1e-6;
  const Transitions tr = locate_transitions(t, opt);
  REQUIRE(tr.count == 1);
  CHECK(tr.phi_j1 == Approx(0.85).margin(1e-9));
  CHECK(t.states[tr.index_j1].n_large > 0.5);
}

TEST_CASE("n_S at phi_J1 is the median over the window: one eroding sample cannot fake a "
          "second transition",
          "[transitions]") {
  // A cluster eroding over its last 3e-4: the lowest samples have n_S 0.3 while the
  // plateau above holds 0.55; above 0.87 n_S reaches 0.62, past n_S* = 0.6 but only
  // 0.07 above the plateau (less than min_rise). With the window n_S1 is the plateau's
  // and there is one transition; without it the eroded sample alone makes the rise
  // 0.32 and a second transition appears (the delta = 0.5, X_S = 0.3 DEM artefact).
  Trace t{"decompression", {}};
  for (int k = 0; k <= 400; ++k) {
    StateObservables s;
    s.phi = 0.88 - 1e-4 * k;
    s.energy_per_particle = s.phi > 0.84995 ? 1e-10 : 0.0;
    s.n_large = s.phi > 0.84995 ? 0.95 : 0.0;
    const bool eroding = s.phi > 0.84995 && s.phi < 0.85025;
    s.n_small = s.phi <= 0.84995 ? 0.0 : eroding ? 0.3 : (s.phi > 0.87 ? 0.62 : 0.55);
    s.n_large_of_all = 0.5 * s.n_large;
    s.n_small_of_all = 0.5 * s.n_small;
    t.states.push_back(s);
  }
  LocatorOptions opt;
  const Transitions windowed = locate_transitions(t, opt);
  CHECK(windowed.count == 1);
  CHECK(windowed.ns_j1 == Approx(0.55));
  CHECK(windowed.ns_j1_states == 11);
  opt.ns1_window = 0.0;
  const Transitions single = locate_transitions(t, opt);
  CHECK(single.count == 2);
  CHECK(single.ns_j1 == Approx(0.3));
}

TEST_CASE("one jump of rigidity, n_L and n_S together: one transition", "[transitions]") {
  const Profile pr;
  const Trace t = decompression(pr);
  for (RigidityCriterion c : {RigidityCriterion::Energy, RigidityCriterion::Pressure}) {
    LocatorOptions opt = per_species();
    opt.criterion = c;
    const Transitions tr = locate_transitions(t, opt);
    CHECK(tr.count == 1);
    CHECK(tr.index_j1 == index_of(grid_above(pr.phi_c1)));
    CHECK(tr.phi_j1 == t.states[tr.index_j1].phi);
    CHECK(tr.phi_j1 == Approx(0.8401).margin(1e-12));
    CHECK_FALSE(tr.phi_j2.has_value());
    CHECK_FALSE(tr.index_j2.has_value());
  }
}

TEST_CASE("n_L jumps first, n_S passes n_S* well above: two transitions", "[transitions]") {
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.85005;
  const Trace t = decompression(pr);
  const Transitions tr = locate_transitions(t, per_species());
  REQUIRE(tr.count == 2);
  CHECK(tr.phi_j1 == Approx(0.8201).margin(1e-12));
  CHECK(tr.index_j1 == index_of(grid_above(pr.phi_c1)));
  REQUIRE(tr.phi_j2.has_value());
  REQUIRE(tr.index_j2.has_value());
  CHECK(*tr.phi_j2 == Approx(0.8501).margin(1e-12));
  CHECK(*tr.index_j2 == index_of(grid_above(pr.phi_c2)));
  CHECK(t.states[*tr.index_j2].phi == *tr.phi_j2);

  SECTION("a threshold the small disks never reach leaves one transition") {
    LocatorOptions opt = per_species();
    opt.ns_threshold = 0.95;
    CHECK(locate_transitions(t, opt).count == 1);
  }
  SECTION("n_S already above n_S* at phi_J1 leaves one transition") {
    LocatorOptions opt = per_species();
    opt.ns_threshold = 0.04;
    const Transitions one = locate_transitions(t, opt);
    CHECK(one.count == 1);
    CHECK(one.phi_j1 == tr.phi_j1);
  }
}

TEST_CASE("n_S passing n_S* closer to phi_J1 than min_gap: one transition", "[transitions]") {
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.82055; // phi_J2 - phi_J1 = 5e-4 < 1e-3
  const Trace t = decompression(pr);
  const Transitions tr = locate_transitions(t, per_species());
  CHECK(tr.count == 1);
  CHECK(tr.phi_j1 == Approx(0.8201).margin(1e-12));
  CHECK_FALSE(tr.phi_j2.has_value());

  LocatorOptions narrow = per_species();
  narrow.min_gap = 4e-4;
  // The n_S1 window must end below phi_J2, or n_S1 is read among the joined states.
  narrow.ns1_window = 2e-4;
  const Transitions two = locate_transitions(t, narrow);
  CHECK(two.count == 2);
  CHECK(*two.phi_j2 == Approx(0.8206).margin(1e-12));
}

TEST_CASE("n_S creeping over n_S* from just below it: one transition", "[transitions]") {
  // A single jamming whose n_S at phi_J1 sits just under n_S* and edges over it
  // later: not the paper's second transition, where more than 10 % join.
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.85005;
  pr.ns_low = 0.57;
  pr.ns_high = 0.63;
  const Trace t = decompression(pr);
  const Transitions one = locate_transitions(t, per_species());
  CHECK(one.count == 1);
  CHECK_FALSE(one.phi_j2.has_value());

  LocatorOptions any_rise = per_species();
  any_rise.min_rise = 0.05;
  const Transitions two = locate_transitions(t, any_rise);
  CHECK(two.count == 2);
  CHECK(*two.phi_j2 == Approx(0.8501).margin(1e-12));

  // A rise of exactly min_rise counts, one just short of it does not.
  LocatorOptions exact = per_species();
  exact.min_rise = 0.0625;
  Profile edge = pr;
  edge.ns_low = 0.5625; // 0.625 - 0.0625, both exact in binary
  edge.ns_high = 0.625;
  CHECK(locate_transitions(decompression(edge), exact).count == 2);
  exact.min_rise = 0.0626;
  CHECK(locate_transitions(decompression(edge), exact).count == 1);
}

TEST_CASE("noise: persistence rides over isolated spikes, dips and n_S outliers", "[transitions]") {
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.85005;
  Trace t = decompression(pr);
  // n_S scattered by up to 0.25 on each side of n_S* = 0.6, never across it...
  Rng rng(2024);
  for (auto& s : t.states)
    if (s.n_small > 0.0)
      s.n_small = s.phi > pr.phi_c2 ? rng.uniform(0.62, 0.9) : rng.uniform(0.1, 0.58);
  // ...except for single outliers on each side, and single-state pressure
  // spikes in the unjammed part and a dip to zero in the jammed part.
  auto at = [&](double phi) -> StateObservables& { return t.states[index_of(grid_above(phi))]; };
  at(0.87005).n_small = 0.3;
  at(0.83505).n_small = 0.7;
  at(0.81005).pressure = 0.5;
  at(0.80505).pressure = 0.5;
  at(0.83005).pressure = 0.0;

  LocatorOptions opt = per_species();
  opt.criterion = RigidityCriterion::Pressure;
  opt.persistence = 3;
  const Transitions tr = locate_transitions(t, opt);
  REQUIRE(tr.count == 2);
  CHECK(tr.phi_j1 == Approx(0.8201).margin(1e-12));
  CHECK(*tr.phi_j2 == Approx(0.8501).margin(1e-12));

  // Without persistence the dip and the high outlier are taken at their word:
  // each ends its stretch one grid point above itself.
  opt.persistence = 1;
  const Transitions naive = locate_transitions(t, opt);
  CHECK(naive.phi_j1 == Approx(0.8302).margin(1e-12));
  CHECK(*naive.phi_j2 == Approx(0.8702).margin(1e-12));
}

TEST_CASE("the order of the states does not matter", "[transitions]") {
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.85005;
  Trace t = decompression(pr);
  const Transitions sorted = locate_transitions(t, per_species());

  // Fisher-Yates with bijam's own generator, so the shuffle is the same everywhere.
  Rng rng(99);
  for (std::size_t k = t.states.size() - 1; k > 0; --k)
    std::swap(t.states[k], t.states[static_cast<std::size_t>(rng.next() % (k + 1))]);
  const Transitions shuffled = locate_transitions(t, per_species());
  REQUIRE(shuffled.count == 2);
  CHECK(shuffled.phi_j1 == sorted.phi_j1);
  CHECK(*shuffled.phi_j2 == *sorted.phi_j2);
  CHECK(t.states[shuffled.index_j1].phi == shuffled.phi_j1);
  CHECK(t.states[*shuffled.index_j2].phi == *shuffled.phi_j2);

  // A compression branch, listed from low to high phi, reads the same.
  std::sort(t.states.begin(), t.states.end(),
            [](const StateObservables& a, const StateObservables& b) { return a.phi < b.phi; });
  const Transitions ascending = locate_transitions(t, per_species());
  CHECK(ascending.phi_j1 == sorted.phi_j1);
  CHECK(ascending.index_j1 == static_cast<std::size_t>(grid_above(pr.phi_c1)));
}

TEST_CASE("never jammed, empty, single-species and NaN traces", "[transitions]") {
  SECTION("never jammed") {
    Profile pr;
    pr.phi_c1 = 0.95;
    pr.phi_c2 = 0.95;
    const Transitions tr = locate_transitions(decompression(pr), {});
    CHECK(tr.count == 0);
    CHECK_FALSE(tr.phi_j2.has_value());
  }
  SECTION("unjammed at the top although rigid further down") {
    Profile pr;
    Trace t = decompression(pr);
    t.states.front().energy_per_particle = 0.0;
    CHECK(locate_transitions(t, per_species()).count == 0);
  }
  SECTION("empty") {
    CHECK(locate_transitions(Trace{}, {}).count == 0);
  }
  SECTION("jammed all the way down") {
    Profile pr;
    pr.phi_c1 = 0.7;
    pr.phi_c2 = 0.7;
    const Transitions tr = locate_transitions(decompression(pr), {});
    CHECK(tr.count == 1);
    CHECK(tr.phi_j1 == Approx(phi_lo).margin(1e-12));
  }
  SECTION("no small disks: n_S = 0 throughout, never a second transition") {
    Profile pr;
    pr.phi_c1 = 0.82005;
    pr.phi_c2 = 0.85005;
    pr.ns_low = 0.0;
    pr.ns_high = 0.0;
    const Transitions tr = locate_transitions(decompression(pr), {});
    CHECK(tr.count == 1);
    CHECK(tr.phi_j1 == Approx(0.8201).margin(1e-12));
  }
  SECTION("NaN samples") {
    Profile pr;
    pr.phi_c1 = 0.82005;
    pr.phi_c2 = 0.85005;
    Trace t = decompression(pr);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    StateObservables broken = t.states.front();
    broken.phi = nan;
    t.states.insert(t.states.begin() + 10, broken);
    // A NaN n_S above phi_J2 breaks the n_S run only where it stands,
    // and a NaN energy in the unjammed part is simply not rigid.
    t.states[index_of(grid_above(0.87005)) + 1].n_small = nan;
    t.states[index_of(grid_above(0.81005)) + 1].energy_per_particle = nan;
    LocatorOptions opt = per_species();
    opt.persistence = 2;
    const Transitions tr = locate_transitions(t, opt);
    REQUIRE(tr.count == 2);
    CHECK(tr.phi_j1 == Approx(0.8201).margin(1e-12));
    CHECK(*tr.phi_j2 == Approx(0.8501).margin(1e-12));
    CHECK(std::isfinite(t.states[tr.index_j1].phi));
  }
}

TEST_CASE("the n_S threshold applies to N_S^c / N_S by default, to N_S^c / N on request",
          "[transitions]") {
  Trace t;
  // A rigid branch from 0.90 down to 0.84 where 90 % of the small disks, which are
  // half of all disks, are jammed above 0.86: N_S^c / N = 0.45 never reaches 0.6.
  for (int k = 0; k <= 60; ++k) {
    StateObservables s;
    s.phi = 0.90 - 0.001 * k;
    s.energy_per_particle = s.phi >= 0.84 ? 1e-10 : 0.0;
    s.n_small = s.phi > 0.86 ? 0.9 : 0.2;
    s.n_small_of_all = 0.5 * s.n_small;
    s.n_large = 0.95;
    s.n_large_of_all = 0.475;
    t.states.push_back(s);
  }
  for (int k = 1; k <= 5; ++k) {
    StateObservables s;
    s.phi = 0.84 - 0.001 * k;
    t.states.push_back(s);
  }
  LocatorOptions of_all;
  of_all.ns_of_all = true;
  CHECK(locate_transitions(t, of_all).count == 1);
  const Transitions species = locate_transitions(t, LocatorOptions{});
  CHECK(species.count == 2);
  REQUIRE(species.phi_j2);
  CHECK(*species.phi_j2 == Approx(0.861));
  LocatorOptions lower = of_all;
  lower.ns_threshold = 0.4;
  CHECK(locate_transitions(t, lower).count == 2);
}

TEST_CASE("phi_J1 is settled once persistence non-rigid states close the top stretch, and a "
          "trace cut there gives the full trace's transitions",
          "[transitions]") {
  Profile pr;
  pr.phi_c1 = 0.82005;
  pr.phi_c2 = 0.85005;
  Trace full = decompression(pr);
  // A dip of two states inside the jammed part: shorter than the persistence of 3.
  full.states[index_of(grid_above(0.83005))].pressure = 0.0;
  full.states[index_of(grid_above(0.83005) - 1)].pressure = 0.0;
  LocatorOptions opt = per_species();
  opt.criterion = RigidityCriterion::Pressure;
  opt.persistence = 3;
  const Transitions expected = locate_transitions(full, opt);
  REQUIRE(expected.count == 2);

  // Grown state by state as the DEM records it: open until the third state
  // below phi_J1, then settled at the full trace's phi_J1.
  Trace grown{"decompression", {}};
  std::size_t settled_at = 0;
  for (std::size_t k = 0; k < full.states.size() && settled_at == 0; ++k) {
    grown.states.push_back(full.states[k]);
    if (const auto j1 = settled_phi_j1(grown, opt)) {
      CHECK(*j1 == Approx(expected.phi_j1).margin(1e-15));
      settled_at = k;
    }
  }
  CHECK(settled_at == expected.index_j1 + 3);
  const Transitions cut = locate_transitions(grown, opt);
  CHECK(cut.count == expected.count);
  CHECK(cut.phi_j1 == expected.phi_j1);
  CHECK(*cut.phi_j2 == *expected.phi_j2);
  CHECK(cut.ns_j1 == expected.ns_j1);

  // Never settled when the top is not rigid, or while the stretch is open.
  Trace unjammed{"decompression", {full.states.back()}};
  CHECK_FALSE(settled_phi_j1(unjammed, opt).has_value());
  Trace open{"decompression", {full.states.begin(), full.states.begin() + 50}};
  CHECK_FALSE(settled_phi_j1(open, opt).has_value());
}
