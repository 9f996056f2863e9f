#include "fire/fire2.hpp"
#include "fire/minimiser.hpp"
#include "fire/nlopt_minimiser.hpp"
#include "packing/composition.hpp"
#include "packing/contact_law.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/pair_forces.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

using namespace bijam;

namespace {

const std::vector<std::string> registered = {"fire", "lbfgs", "tnewton", "var2", "var1"};
// Also FIRE with the paper's fixed dt_start instead of one set from the stiffness.
const std::vector<std::string> all_minimisers = {"fire",    "fire-fixed-dt", "lbfgs",
                                                 "tnewton", "var2",          "var1"};

std::unique_ptr<Minimiser> minimiser(const std::string& name) {
  if (name != "fire-fixed-dt")
    return make_minimiser(name);
  Fire2Parameters p;
  p.stable_fraction = 0.0;
  return std::make_unique<Fire2Minimiser>(p);
}

// NLopt's line searches need the energy to fall measurably at each step; once
// the decrease sinks below the roundoff of the total energy they stop, which on
// these problems happens at forces between 1e-12 and 1e-10. FIRE follows the
// forces alone and reaches bijam's default tolerance.
MinimiserSettings settings_for(const std::string& name) {
  MinimiserSettings s;
  s.force_tolerance = name.rfind("fire", 0) == 0 ? 1e-13 : 1e-9;
  s.max_iterations = 200'000;
  return s;
}

std::vector<ContactLaw> both_laws() {
  return {Harmonic{}, Hertz{}};
}

Packing equal_disks(std::size_t n, double box) {
  Packing p;
  p.box = box;
  p.radius.assign(n, 0.5);
  p.species.assign(n, Species::Large);
  p.pos.assign(2 * n, 0.0);
  return p;
}

// A triangular lattice of nx x ny unit disks filling the square box exactly:
// nx / ny = 7 / 8 instead of sqrt(3) / 2 stretches the rows apart by 1 %, so each
// disk overlaps its two row neighbours by alpha_row and its four neighbours in
// the adjacent rows by alpha_diag. Every site is a centre of inversion of a
// Bravais lattice, so the forces vanish there, and with every contact
// compressed the lattice is a strict minimum up to translation.
struct Lattice {
  Packing packing;
  double alpha_row = 0.0;
  double alpha_diag = 0.0;
};

Lattice triangular_lattice(int nx, int ny, double row_spacing) {
  const double box = nx * row_spacing;
  Lattice l{equal_disks(static_cast<std::size_t>(nx * ny), box), 0.0, 0.0};
  const double ax = box / nx;
  const double ay = box / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      l.packing.pos[2 * k] = (i + 0.5 * (j % 2)) * ax;
      l.packing.pos[2 * k + 1] = j * ay;
    }
  l.alpha_row = 1.0 - ax;
  l.alpha_diag = 1.0 - std::hypot(0.5 * ax, ay);
  return l;
}

// U(alpha) for two unit disks (R* = 1/4), written out rather than taken from the law.
double analytic_pair_energy(const ContactLaw& law, double alpha) {
  if (std::holds_alternative<Harmonic>(law))
    return 0.5 * std::get<Harmonic>(law).k * alpha * alpha;
  return 8.0 / 15.0 * std::get<Hertz>(law).e_star * std::sqrt(0.25) * std::pow(alpha, 2.5);
}

// Largest deviation from `reference` after removing the mean displacement.
double deviation_up_to_translation(const Packing& p, const std::vector<double>& reference) {
  const double inv_box = 1.0 / p.box;
  const std::size_t n = p.size();
  std::vector<double> d(2 * n);
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    d[2 * i] = minimum_image(p.pos[2 * i] - reference[2 * i], p.box, inv_box);
    d[2 * i + 1] = minimum_image(p.pos[2 * i + 1] - reference[2 * i + 1], p.box, inv_box);
    mx += d[2 * i];
    my += d[2 * i + 1];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::hypot(d[2 * i] - mx, d[2 * i + 1] - my));
  return worst;
}

// What a report claims must be true of the positions it left behind.
void check_report_matches_packing(EnergyLandscape& landscape, const MinimiserReport& r) {
  std::vector<double> force;
  const ForceSummary s = landscape.evaluate(force);
  CHECK(r.energy == Approx(s.energy).margin(1e-300));
  CHECK(r.max_force == Approx(max_particle_force(force)).margin(1e-300));
}

} // namespace

TEST_CASE("every built-in minimiser is registered", "[fire][minimiser]") {
  const std::vector<std::string> names = minimiser_names();
  for (const std::string& m : registered) {
    INFO(m);
    CHECK(std::find(names.begin(), names.end(), m) != names.end());
    CHECK(make_minimiser(m)->name() == m);
  }
}

TEST_CASE("an unknown minimiser is an input error naming the allowed ones", "[fire][minimiser]") {
  CHECK_THROWS_AS(make_minimiser("nope"), InputError);
  CHECK_THROWS_WITH(make_minimiser("nope"),
                    Catch::StartsWith("unknown minimiser 'nope': allowed are fire, lbfgs, "
                                      "tnewton, var1") &&
                        Catch::Contains(" or "));
}

TEST_CASE("minimisers can be added under a new name, not over an old one", "[fire][minimiser]") {
  CHECK(register_minimiser("fire-slow", [] {
    Fire2Parameters p;
    p.dt_start = 0.01;
    return std::make_unique<Fire2Minimiser>(p);
  }));
  CHECK_FALSE(register_minimiser("fire", [] { return std::make_unique<Fire2Minimiser>(); }));
  CHECK(make_minimiser("fire-slow")->name() == "fire");
}

TEST_CASE("max_particle_force takes the largest per-disk norm", "[fire][minimiser]") {
  CHECK(max_particle_force({}) == 0.0);
  CHECK(max_particle_force({3.0, -4.0, 0.0, 1.0, -2.0, 2.0}) == Approx(5.0));
}

TEST_CASE("two overlapping disks are pushed apart", "[fire][minimiser]") {
  for (const ContactLaw& law : both_laws())
    for (const std::string& m : all_minimisers) {
      INFO(m << " " << contact_law_name(law));
      Packing p = equal_disks(2, 10.0);
      p.pos = {5.0, 5.0, 5.3, 5.1};
      EnergyLandscape landscape(p, law, 0.1);
      const MinimiserSettings s = settings_for(m);
      const MinimiserReport r = minimiser(m)->minimise(landscape, s);
      INFO(r.status);
      CHECK(r.converged);
      CHECK(r.energy < 2 * s.energy_floor_per_particle);
      const double d = std::hypot(p.pos[2] - p.pos[0], p.pos[3] - p.pos[1]);
      CHECK(d >= 1.0 - 1e-10);
      check_report_matches_packing(landscape, r);
    }
}

TEST_CASE("a displaced disk returns to the compressed triangular lattice", "[fire][minimiser]") {
  for (const ContactLaw& law : both_laws())
    for (const std::string& m : all_minimisers) {
      INFO(m << " " << contact_law_name(law));
      Lattice l = triangular_lattice(7, 8, 0.99);
      REQUIRE(l.alpha_diag > 0.0);
      const std::vector<double> perfect = l.packing.pos;
      l.packing.pos[2 * 20] += 0.04;
      l.packing.pos[2 * 20 + 1] -= 0.03;
      EnergyLandscape landscape(l.packing, law, 0.2);
      const MinimiserReport r = minimiser(m)->minimise(landscape, settings_for(m));
      INFO(r.status);
      CHECK(r.converged);
      CHECK(deviation_up_to_translation(l.packing, perfect) < 1e-6);
      const double n = static_cast<double>(l.packing.size());
      const double expected = n * (analytic_pair_energy(law, l.alpha_row) +
                                   2.0 * analytic_pair_energy(law, l.alpha_diag));
      CHECK(r.energy == Approx(expected).epsilon(1e-10));
      check_report_matches_packing(landscape, r);
    }
}

TEST_CASE("a random overlapping bidisperse packing relaxes to a force-balanced state",
          "[fire][minimiser]") {
  const Composition c = composition_from_xs(1.0 / 1.4, 0.5, 50);
  for (const ContactLaw& law : both_laws())
    for (const std::string& m : all_minimisers) {
      INFO(m << " " << contact_law_name(law));
      Packing p = random_packing(c, 0.9, 17);
      EnergyLandscape landscape(p, law, default_skin(p));
      std::vector<double> force;
      const double initial = landscape.evaluate(force).energy;
      const MinimiserSettings s = settings_for(m);
      const MinimiserReport r = minimiser(m)->minimise(landscape, s);
      INFO(r.status);
      CHECK(r.converged);
      CHECK(r.max_force < s.force_tolerance);
      CHECK(r.energy < initial);
      // Well above jamming, the minimum keeps a finite energy.
      CHECK(r.energy / 50.0 > 1e-8);
      check_report_matches_packing(landscape, r);
    }
}

TEST_CASE("FIRE bounds its own moves, so most evaluations skip the displacement sweep, and "
          "its forces stay those of every contact",
          "[fire][minimiser]") {
  const Composition c = composition_from_xs(0.3, 0.5, 400);
  for (const ContactLaw& law : both_laws()) {
    INFO(contact_law_name(law));
    Packing p = random_packing(c, 0.86, 5);
    EnergyLandscape landscape(p, law, default_skin(p));
    const MinimiserReport r = Fire2Minimiser().minimise(landscape, MinimiserSettings{});
    INFO(r.status);
    CHECK(r.converged);
    const NeighbourList& list = landscape.neighbours();
    CHECK(list.displacement_sweeps() < landscape.evaluations() / 2);
    CHECK(list.near_refreshes() > 1);
    // Every contact of the final state is among the near pairs, and a list built
    // afresh gives the same energy and forces to the bit.
    std::vector<double> force, fresh_force;
    const ForceSummary kept = elastic_forces(p, list, law, force);
    Packing copy = p;
    EnergyLandscape fresh(copy, law, default_skin(copy));
    const ForceSummary rebuilt = fresh.evaluate(fresh_force);
    CHECK(kept.energy == rebuilt.energy);
    CHECK(kept.contacts == rebuilt.contacts);
    CHECK(force == fresh_force);
  }
}

TEST_CASE("FIRE leaves a packing that is already at its minimum alone", "[fire][minimiser]") {
  Lattice l = triangular_lattice(7, 8, 0.99);
  const std::vector<double> perfect = l.packing.pos;
  EnergyLandscape landscape(l.packing, Harmonic{}, 0.2);
  const MinimiserReport r = Fire2Minimiser().minimise(landscape, MinimiserSettings{});
  CHECK(r.converged);
  CHECK(r.iterations == 0);
  CHECK(l.packing.pos == perfect);
}

TEST_CASE("a minimiser that runs out of iterations says so", "[fire][minimiser]") {
  const Composition c = composition_from_xs(1.0 / 1.4, 0.5, 50);
  for (const std::string& m : all_minimisers) {
    INFO(m);
    Packing p = random_packing(c, 0.9, 3);
    EnergyLandscape landscape(p, Harmonic{}, default_skin(p));
    MinimiserSettings s;
    s.max_iterations = 5;
    const MinimiserReport r = minimiser(m)->minimise(landscape, s);
    INFO(r.status);
    CHECK_FALSE(r.converged);
    CHECK(r.status.find("not converged") != std::string::npos);
    CHECK(r.force_evaluations <= 7);
    check_report_matches_packing(landscape, r);
  }
}

TEST_CASE("an unreachable force tolerance is reported, not claimed", "[fire][minimiser]") {
  const Composition c = composition_from_xs(1.0 / 1.4, 0.5, 50);
  for (const ContactLaw& law : both_laws())
    for (const std::string& m : all_minimisers) {
      INFO(m << " " << contact_law_name(law));
      Packing p = random_packing(c, 0.9, 8);
      EnergyLandscape landscape(p, law, default_skin(p));
      std::vector<double> force;
      const double initial = landscape.evaluate(force).energy;
      MinimiserSettings s;
      s.force_tolerance = 1e-300;
      s.energy_floor_per_particle = 0.0;
      s.max_iterations = 20'000;
      const MinimiserReport r = minimiser(m)->minimise(landscape, s);
      INFO(r.status);
      CHECK_FALSE(r.converged);
      CHECK(r.status.find("not converged") != std::string::npos);
      CHECK(r.energy < initial);
      check_report_matches_packing(landscape, r);
    }
}

TEST_CASE("FIRE's stable time step follows the Gershgorin bound", "[fire][minimiser]") {
  Lattice l = triangular_lattice(7, 8, 0.99);
  // Six harmonic contacts of stiffness 1 per disk (F/d = alpha/d is far smaller):
  // omega_max^2 <= 12, so dt_max = 0.8 * 2 / sqrt(12) and dt_start a tenth of it.
  EnergyLandscape harmonic(l.packing, Harmonic{}, 0.2);
  std::vector<double> force;
  harmonic.evaluate(force);
  Fire2Minimiser fire;
  CHECK(fire.stable_dt_start(harmonic) == Approx(0.08 * 2.0 / std::sqrt(12.0)));

  // Hertz: the row stiffness 2 E* sqrt(R* alpha) per contact, row and diagonal overlaps.
  EnergyLandscape hertz(l.packing, Hertz{}, 0.2);
  hertz.evaluate(force);
  const double row = 2.0 * std::sqrt(0.25 * l.alpha_row);
  const double diag = 2.0 * std::sqrt(0.25 * l.alpha_diag);
  CHECK(fire.stable_dt_start(hertz) == Approx(0.08 * 2.0 / std::sqrt(2.0 * (2 * row + 4 * diag))));

  // Without contacts the configured dt_start stands in.
  Packing apart = equal_disks(2, 10.0);
  apart.pos = {2.0, 2.0, 6.0, 6.0};
  EnergyLandscape none(apart, Harmonic{}, 0.2);
  none.evaluate(force);
  CHECK(fire.stable_dt_start(none) == fire.parameters().dt_start);
}

TEST_CASE("the relative force tolerance scales with the typical contact force",
          "[fire][minimiser]") {
  MinimiserSettings s;
  s.force_tolerance = 1e-11;
  ForceSummary f;
  f.virial = 3.0;
  f.contacts = 6;
  CHECK(force_tolerance_at(s, f) == 1e-11); // relative 0: the absolute one
  s.relative_force_tolerance = 1e-6;
  CHECK(force_tolerance_at(s, f) == Approx(0.5e-6)); // 1e-6 x W / N_c
  s.force_tolerance_floor = 1e-3;
  CHECK(force_tolerance_at(s, f) == 1e-3); // never below the floor
  s.force_tolerance_floor = 0.0;
  f.contacts = 0;
  CHECK(force_tolerance_at(s, f) == 0.0); // no contact: only the energy floor ends it
}

TEST_CASE("with a relative tolerance FIRE and L-BFGS stop at the same fraction of the contact "
          "forces, whatever their scale",
          "[fire][minimiser]") {
  // The same packing at two packing fractions: its contact forces differ by orders
  // of magnitude, the converged residual relative to them does not.
  const Composition c = composition_from_xs(1.0 / 1.4, 0.5, 50);
  for (const std::string& m : {std::string("fire"), std::string("lbfgs")})
    for (double phi : {0.86, 0.95}) {
      INFO(m << " phi " << phi);
      Packing p = random_packing(c, phi, 17);
      EnergyLandscape landscape(p, Harmonic{}, default_skin(p));
      MinimiserSettings s;
      s.relative_force_tolerance = 1e-6;
      s.max_iterations = 200'000;
      const MinimiserReport r = minimiser(m)->minimise(landscape, s);
      INFO(r.status);
      REQUIRE(r.converged);
      std::vector<double> force;
      const ForceSummary at_end = landscape.evaluate(force);
      REQUIRE(at_end.contacts > 0);
      const double typical = at_end.virial / static_cast<double>(at_end.contacts);
      CHECK(max_particle_force(force) < 1e-6 * typical);
      // Not converged by a wide margin: the stop is where the criterion first holds.
      CHECK(max_particle_force(force) > 1e-9 * typical);
    }
}
