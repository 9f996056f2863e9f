// The DEM force loop (the minimisers' SIMD kernel with a dashpot policy) against a
// brute-force sum over every pair of the spring-dashpot law as docs/definitions.md
// ("Contact laws and damping") states it.
#include "dem/dem_system.hpp"
#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using namespace bijam;

namespace {

struct Reference {
  std::vector<double> force;
  double potential = 0.0, virial = 0.0, max_overlap = 0.0, worst_relative = 0.0;
  std::size_t contacts = 0;
};

Reference brute_force(const Packing& p, const std::vector<double>& v, const ContactLaw& law,
                      double psi, double rate, double dt) {
  Reference out;
  out.force.assign(2 * p.size(), 0.0);
  const bool harmonic = std::holds_alternative<Harmonic>(law);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.pos[2 * i] - p.pos[2 * j];
      double dy = p.pos[2 * i + 1] - p.pos[2 * j + 1];
      dx -= p.box * std::round(dx / p.box);
      dy -= p.box * std::round(dy / p.box);
      const double d = std::hypot(dx, dy);
      const double ri = p.radius[i], rj = p.radius[j];
      const double alpha = ri + rj - d;
      if (alpha <= 0.0)
        continue;
      const double reff = ri * rj / (ri + rj);
      const double f_el = harmonic ? alpha : 4.0 / 3.0 * std::sqrt(reff) * std::pow(alpha, 1.5);
      const double k_n = f_el / alpha;
      const double mi = 4 * ri * ri, mj = 4 * rj * rj;
      const double nx = dx / d, ny = dy / d;
      const double sep = (v[2 * i] - v[2 * j]) * nx + (v[2 * i + 1] - v[2 * j + 1]) * ny + rate * d;
      double gamma = psi * std::sqrt(mi * mj / (mi + mj) * k_n);
      if (harmonic && alpha < std::abs(sep) * dt)
        gamma *= alpha / (std::abs(sep) * dt) + 0.5;
      const double fn = f_el - gamma * sep;
      out.force[2 * i] += fn * nx;
      out.force[2 * i + 1] += fn * ny;
      out.force[2 * j] -= fn * nx;
      out.force[2 * j + 1] -= fn * ny;
      out.potential += harmonic ? 0.5 * alpha * alpha : 0.4 * f_el * alpha;
      out.virial += f_el * d;
      out.max_overlap = std::max(out.max_overlap, alpha);
      out.worst_relative = std::max(out.worst_relative, alpha / (2.0 * std::min(ri, rj)));
      ++out.contacts;
    }
  return out;
}

} // namespace

TEST_CASE("DEM forces with dashpot and affine rate equal the brute-force pair sum", "[dem]") {
  const ContactLaw law = GENERATE(ContactLaw{Harmonic{}}, ContactLaw{Hertz{}});
  // phi = 0.88 from a random start: overlaps from touching to deep, so both sides
  // of the harmonic first/last-sample weighting are exercised.
  const Packing p = random_packing(composition_from_xs(0.3, 0.4, 300), 0.88, 5);
  const std::vector<double> v = random_velocities(p.size(), 0.3, 9);
  const double psi = 0.37, rate = 2e-3, dt = 0.05;
  DemSystem sys(p, v, law, psi, default_skin(p));
  sys.set_dt(dt);
  sys.refresh(rate);
  const Reference ref = brute_force(p, v, law, psi, rate, dt);
  REQUIRE(ref.contacts > p.size()); // a loaded packing, not a gas
  CHECK(sys.totals().contacts == ref.contacts);
  double scale = 0.0, worst = 0.0;
  for (std::size_t q = 0; q < ref.force.size(); ++q) {
    scale = std::max(scale, std::abs(ref.force[q]));
    worst = std::max(worst, std::abs(sys.forces()[q] - ref.force[q]));
  }
  CHECK(worst <= 1e-12 * scale);
  CHECK(sys.totals().potential == Approx(ref.potential).epsilon(1e-12));
  CHECK(sys.totals().virial == Approx(ref.virial).epsilon(1e-12));
  CHECK(sys.totals().max_overlap == Approx(ref.max_overlap).epsilon(1e-12));
  CHECK(sys.worst_relative_overlap() == Approx(ref.worst_relative).epsilon(1e-12));
}
