#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

using namespace bijam;

namespace {

struct Pair {
  const char* name;
  double ri, rj;
};

// A head-on collision of two disks at relative speed v_in in a box far larger
// than their range, integrated with the time step a run of this composition would
// use; returns v_out / v_in once they have separated.
double measured_restitution(const ContactLaw& law, double e, const Pair& pr, double v_in,
                            double dt) {
  Packing p;
  p.box = 20.0;
  p.radius = {pr.ri, pr.rj};
  p.species = {pr.ri == 0.5 ? Species::Large : Species::Small,
               pr.rj == 0.5 ? Species::Large : Species::Small};
  const double gap = 1e-3 * (pr.ri + pr.rj);
  p.pos = {5.0, 7.0, 5.0 + pr.ri + pr.rj + gap, 7.0};
  const double mi = 4.0 * pr.ri * pr.ri, mj = 4.0 * pr.rj * pr.rj;
  // Centre-of-mass frame: zero total momentum.
  const double vi = v_in * mj / (mi + mj), vj = -v_in * mi / (mi + mj);
  DemSystem sys(p, {vi, 0.0, vj, 0.0}, law, calibrated_psi(law, e), 0.1);
  sys.set_dt(dt);
  bool touched = false;
  sys.advance(100000000, FixedBox{p.box}, [&] {
    const double dx = sys.packing().pos[2] - sys.packing().pos[0];
    const bool contact = dx < pr.ri + pr.rj;
    touched = touched || contact;
    return touched && !contact;
  });
  REQUIRE(touched);
  const auto& v = sys.velocities();
  return (v[2] - v[0]) / v_in;
}

// Speed of an undamped collision whose largest overlap is strain (r_i + r_j).
double impact_speed(const ContactLaw& law, const Pair& pr, double strain) {
  const double mi = 4.0 * pr.ri * pr.ri, mj = 4.0 * pr.rj * pr.rj;
  const double reff = pr.ri * pr.rj / (pr.ri + pr.rj);
  const double u =
      std::visit([&](const auto& l) { return l.pair(strain * (pr.ri + pr.rj), reff).energy; }, law);
  return std::sqrt(2.0 * u * (mi + mj) / (mi * mj));
}

} // namespace

TEST_CASE("the harmonic calibration reproduces the exact linear spring-dashpot", "[dem][damping]") {
  for (double e : {0.1, 0.5, 0.9, 0.99}) {
    INFO("e = " << e);
    CHECK(calibrated_psi(Harmonic{}, e) == Approx(closed_form_psi(Harmonic{}, e)).epsilon(1e-6));
    CHECK(reduced_restitution(1.0, closed_form_psi(Harmonic{}, e)) == Approx(e).epsilon(1e-6));
  }
  CHECK(calibrated_psi(Hertz{}, 1.0) == 0.0);
  CHECK(reduced_restitution(1.5, 0.0) == Approx(1.0).epsilon(1e-7));
}

TEST_CASE("the paper's sqrt(5) Hertz damping with the secant stiffness is the calibrated one",
          "[dem][damping]") {
  // Measured, not assumed: the reduced Hertz collision with psi = -sqrt(5) beta
  // rebounds with e to better than 1e-6, so the calibration lands on the closed form.
  for (double e : {0.3, 0.5, 0.9, 0.99}) {
    const double closed = closed_form_psi(Hertz{}, e);
    INFO("e = " << e << " closed-form psi gives e = " << reduced_restitution(1.5, closed));
    CHECK(std::abs(reduced_restitution(1.5, closed) - e) < 2e-6);
    CHECK(calibrated_psi(Hertz{}, e) == Approx(closed).epsilon(2e-5));
    CHECK(reduced_restitution(1.5, calibrated_psi(Hertz{}, e)) == Approx(e).epsilon(1e-9));
  }
  // A different exponent does not share the identity: the calibration is not a copy
  // of the closed form.
  CHECK(std::abs(reduced_restitution(2.0, closed_form_psi(Hertz{}, 0.5)) - 0.5) > 1e-3);
}

TEST_CASE("Hertz collision time: 2.94 alpha_max / v", "[dem][units]") {
  const double reff = 0.25, m = 0.5, amax = 0.01;
  const double t = collision_time(Hertz{}, m, reff, amax);
  const double v = std::sqrt(2.0 * Hertz{}.pair(amax, reff).energy / m);
  CHECK(t == Approx(2.9432 * amax / v).epsilon(1e-4));
  CHECK(collision_time(Harmonic{}, m, reff, amax) ==
        Approx(std::numbers::pi * std::sqrt(m)).epsilon(1e-12));
}

TEST_CASE("binary collisions give the requested restitution within 1 % over two decades of speed",
          "[dem][damping]") {
  for (const char* law_name : {"harmonic", "hertz"}) {
    const ContactLaw law = contact_law_from_name(law_name);
    for (double delta : {1.0 / 1.4, 0.2}) {
      const Packing mix = random_packing(composition_from_xs(delta, 0.5, 64), 0.5, 1);
      const DemTimescales ts = dem_timescales(law, mix, 0.1);
      const double dt = ts.t_c_min / 50.0;
      const double rs = 0.5 * delta;
      for (const Pair& pr : {Pair{"LL", 0.5, 0.5}, Pair{"LS", 0.5, rs}, Pair{"SS", rs, rs}}) {
        const double v_ref = impact_speed(law, pr, 0.1);
        for (double e : {0.5, 0.9, 0.99}) {
          for (double speed : {1.0, 0.1, 0.01}) {
            const double got = measured_restitution(law, e, pr, speed * v_ref, dt);
            INFO(law_name << " delta = " << delta << " " << pr.name << " e = " << e
                          << " v = " << speed << " v_ref: measured " << got);
            CHECK(got == Approx(e).epsilon(0.01));
          }
        }
      }
    }
  }
}
