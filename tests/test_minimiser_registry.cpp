// A new minimiser is one file and one registration line: a test-only steepest descent,
// stopping by the one stopping rule (fire/stopping_rule.hpp), is registered by name and run
// through make_minimiser and relax_packing (the path of bijam analyse --minimise). Also the
// registry's order and names text, and the stopping rule's two forms.
#include "fire/minimiser.hpp"
#include "fire/relax_packing.hpp"
#include "fire/stopping_rule.hpp"
#include "packing/composition.hpp"
#include "packing/contact_law.hpp"
#include "packing/energy_landscape.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/named_registry.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace bijam;

namespace {

// x += step F, every step: the simplest descent, stable for step < 2 / lambda_max of the
// Hessian (at most 2 x 6 contacts x unit stiffness for these harmonic packings).
class SteepestDescent final : public Minimiser {
public:
  std::string name() const override { return "steepest-descent"; }

  MinimiserReport minimise(EnergyLandscape& landscape, const MinimiserSettings& s) override {
    Packing& packing = landscape.packing();
    const StoppingRule stopping(s, packing.size());
    MinimiserReport report;
    for (;; ++report.iterations) {
      const ForceSummary forces = landscape.evaluate(force_);
      ++report.force_evaluations;
      report.energy = forces.energy;
      report.max_force = max_particle_force(force_);
      const StopTest stop = stopping.test(forces, report.max_force);
      if (stop.converged()) {
        report.converged = true;
        report.status =
            stopping.converged_status(stop, fmt::format("after {} steps", report.iterations));
        return report;
      }
      if (report.iterations >= s.max_iterations) {
        report.status = "not converged: reached the step limit";
        return report;
      }
      for (std::size_t k = 0; k < packing.pos.size(); ++k)
        packing.pos[k] += step * force_[k];
    }
  }

private:
  static constexpr double step = 0.05;
  std::vector<double> force_;
};

// The one registration line, run once by whichever test comes first.
bool steepest_descent_registered() {
  static const bool registered =
      register_minimiser("steepest-descent", [] { return std::make_unique<SteepestDescent>(); });
  return registered;
}

Packing random_harmonic_start() {
  return random_packing(composition_from_xs(1.0 / 1.4, 0.5, 50), 0.9, 17);
}

} // namespace

TEST_CASE("a test-only minimiser registers by name and minimises through make_minimiser",
          "[fire][minimiser]") {
  REQUIRE(steepest_descent_registered());
  CHECK_FALSE(register_minimiser(
      "steepest-descent", [] { return std::make_unique<SteepestDescent>(); })); // the name is taken
  CHECK_FALSE(register_minimiser("", [] { return std::make_unique<SteepestDescent>(); }));
  CHECK_FALSE(register_minimiser("no-factory", {}));
  const std::vector<std::string> names = minimiser_names();
  CHECK(std::find(names.begin(), names.end(), "steepest-descent") != names.end());

  Packing p = random_harmonic_start();
  EnergyLandscape landscape(p, Harmonic{}, default_skin(p));
  std::vector<double> force;
  const double initial = landscape.evaluate(force).energy;
  MinimiserSettings s;
  s.force_tolerance = 1e-9;
  auto descent = make_minimiser("steepest-descent");
  REQUIRE(descent->name() == "steepest-descent");
  const MinimiserReport r = descent->minimise(landscape, s);
  INFO(r.status);
  CHECK(r.converged);
  CHECK(r.status.rfind("converged: max force below 1e-09 after", 0) == 0);
  CHECK(r.max_force < 1e-9);
  CHECK(r.energy < initial);
  // Well above jamming the minimum keeps a finite energy, which FIRE finds too.
  CHECK(r.energy / 50.0 > 1e-8);
  const ForceSummary at_end = landscape.evaluate(force);
  CHECK(at_end.energy == r.energy);
  CHECK(max_particle_force(force) == r.max_force);
}

TEST_CASE("a test-only minimiser relaxes a packing by name, as analyse --minimise does",
          "[fire][minimiser]") {
  REQUIRE(steepest_descent_registered());
  Packing p = random_harmonic_start();
  const std::vector<double> start = p.pos;
  const RelaxReport r = relax_packing(p, Harmonic{}, "steepest-descent", 1e-16);
  CHECK(r.converged);
  CHECK(r.force_evaluations > 1);
  CHECK(p.pos != start);
  // Well above jamming: a jammed minimum (FIRE's, from these disks, lies in another basin).
  CHECK(r.energy_per_particle > 1e-8);
  CHECK(r.energy_per_particle < 1e-2);
}

TEST_CASE("the minimisers are listed in their order and an unknown one names them",
          "[fire][minimiser]") {
  const std::vector<std::string> names = minimiser_names();
  REQUIRE(names.size() >= 5);
  CHECK(std::vector<std::string>(names.begin(), names.begin() + 5) ==
        std::vector<std::string>{"fire", "lbfgs", "tnewton", "var1", "var2"});
  try {
    (void)make_minimiser("nope");
    FAIL("an unknown minimiser was made");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "unknown minimiser 'nope': allowed are " + names_text(minimiser_names()));
  }
}

TEST_CASE("the stopping rule: the force below the state's tolerance, else the energy floor",
          "[fire][minimiser]") {
  MinimiserSettings s;
  s.force_tolerance = 1e-6;
  s.energy_floor_per_particle = 1e-20;
  const StoppingRule rule(s, 10);
  ForceSummary f;
  f.energy = 1.0;
  CHECK(rule.test(f, 0.9e-6).reason == StopReason::ForceBelowTolerance);
  CHECK(rule.test_squared(f, 0.81e-12).reason == StopReason::ForceBelowTolerance);
  CHECK(rule.test(f, 0.9e-6).force_tolerance == 1e-6);
  CHECK_FALSE(rule.test(f, 1e-6).converged());
  CHECK_FALSE(rule.test_squared(f, 1e-12 * 1.0000001).converged());
  f.energy = 0.9e-19; // 10 disks: below 10 x 1e-20
  CHECK(rule.test(f, 1.0).reason == StopReason::EnergyBelowFloor);
  CHECK(rule.test_squared(f, 1.0).reason == StopReason::EnergyBelowFloor);
  // The force is named first when both hold.
  CHECK(rule.test(f, 0.0).reason == StopReason::ForceBelowTolerance);
  CHECK(rule.converged_status(rule.test(f, 0.0), "after 3 steps") ==
        "converged: max force below 1e-06 after 3 steps");
  CHECK(rule.converged_status(rule.test(f, 1.0), "after 3 steps") ==
        "converged: energy per particle below 1e-20 after 3 steps");
  // A NaN force or energy meets neither.
  f.energy = std::nan("");
  CHECK_FALSE(rule.test(f, std::nan("")).converged());
}
