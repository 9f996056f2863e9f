// The restitution table: measured e of head-on binary collisions integrated by the
// DEM at the time step a run would use (dt = t_c,min / n), for both laws, the
// three species pairs and impact speeds over two decades.
//
//   bench_dem_restitution [delta] [steps_per_collision]
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"
#include "dem/dem_units.hpp"
#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace bijam;

namespace {

double measured(const ContactLaw& law, double e, double ri, double rj, double v_in, double dt) {
  Packing p;
  p.box = 20.0;
  p.radius = {ri, rj};
  p.species = {ri == 0.5 ? Species::Large : Species::Small,
               rj == 0.5 ? Species::Large : Species::Small};
  p.pos = {5.0, 7.0, 5.0 + (ri + rj) * 1.001, 7.0};
  const double mi = 4.0 * ri * ri, mj = 4.0 * rj * rj;
  DemSystem sys(p, {v_in * mj / (mi + mj), 0.0, -v_in * mi / (mi + mj), 0.0}, law,
                calibrated_psi(law, e), 0.1);
  sys.set_dt(dt);
  bool touched = false;
  sys.advance(100000000, FixedBox{p.box}, [&] {
    const bool contact = sys.packing().pos[2] - sys.packing().pos[0] < ri + rj;
    touched = touched || contact;
    return touched && !contact;
  });
  return (sys.velocities()[2] - sys.velocities()[0]) / v_in;
}

} // namespace

int main(int argc, char** argv) {
  const double delta = argc > 1 ? std::atof(argv[1]) : 1.0 / 1.4;
  const int n = argc > 2 ? std::atoi(argv[2]) : 50;
  std::printf("delta = %.4f, dt = t_c,min / %d; v_ref: the impact speed whose largest overlap "
              "is 10%% of r_i + r_j\n",
              delta, n);
  std::printf("%-9s %5s %4s %9s %9s %9s %10s\n", "law", "e", "pair", "v=v_ref", "v_ref/10",
              "v_ref/100", "max|err|%");
  for (const char* name : {"harmonic", "hertz"}) {
    const ContactLaw law = contact_law_from_name(name);
    const Packing mix = random_packing(composition_from_xs(delta, 0.5, 64), 0.5, 1);
    const double dt = dem_timescales(law, mix, 0.1).t_c_min / n;
    const double rs = 0.5 * delta;
    const struct {
      const char* name;
      double ri, rj;
    } pairs[] = {{"LL", 0.5, 0.5}, {"LS", 0.5, rs}, {"SS", rs, rs}};
    for (double e : {0.5, 0.9, 0.99})
      for (const auto& pr : pairs) {
        const double mi = 4.0 * pr.ri * pr.ri, mj = 4.0 * pr.rj * pr.rj;
        const double reff = pr.ri * pr.rj / (pr.ri + pr.rj);
        const double u = std::visit(
            [&](const auto& l) { return l.pair(0.1 * (pr.ri + pr.rj), reff).energy; }, law);
        const double v_ref = std::sqrt(2.0 * u * (mi + mj) / (mi * mj));
        double got[3], worst = 0.0;
        for (int k = 0; k < 3; ++k) {
          got[k] = measured(law, e, pr.ri, pr.rj, v_ref * std::pow(10.0, -k), dt);
          worst = std::max(worst, std::abs(got[k] / e - 1.0));
        }
        std::printf("%-9s %5.2f %4s %9.5f %9.5f %9.5f %10.3f\n", name, e, pr.name, got[0], got[1],
                    got[2], 100.0 * worst);
      }
  }
  return 0;
}
