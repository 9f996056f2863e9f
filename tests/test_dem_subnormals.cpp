// Damped free disks decay to exactly zero velocity inside DemSystem::advance
// (subnormals flushed, see dem/denormals_as_zero.hpp), and the thread's
// floating-point mode is restored afterwards.
#include "dem/contact_damping.hpp"
#include "dem/dem_system.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace bijam;

TEST_CASE("DEM: a damped free disk's velocity reaches zero, never a subnormal", "[dem]") {
  // Two disks far apart: no contact, only the drag, v -> exp(-gamma t) v.
  Packing p;
  p.box = 20.0;
  p.radius = {0.5, 0.5};
  p.species = {Species::Large, Species::Large};
  p.pos = {5.0, 5.0, 15.0, 15.0};
  const ContactLaw law = Hertz{};
  DemSystem sys(p, {1e-3, -2e-3, 3e-3, 1e-3}, law, calibrated_psi(law, 0.9), 0.1);
  sys.set_dt(0.01);
  sys.set_drag(10.0); // a factor exp(-0.1) per step: 1e-3 -> 1e-308 in about 7000 steps
  std::size_t subnormal_steps = 0;
  sys.advance(20000, FixedBox{p.box}, [&] {
    for (double v : sys.velocities())
      subnormal_steps += std::fpclassify(v) == FP_SUBNORMAL ? 1 : 0;
    return false;
  });
#if defined(__SSE2__)
  CHECK(subnormal_steps == 0);
  for (double v : sys.velocities())
    CHECK(v == 0.0);
#else
  WARN("no flush-to-zero mode on this architecture: subnormal velocities are kept");
#endif
  // Outside advance subnormals are ordinary numbers again.
  volatile double tiny = std::numeric_limits<double>::min();
  const double half = tiny / 2.0;
  CHECK(std::fpclassify(half) == FP_SUBNORMAL);
  // Positions still moved by the undamped part of the flight.
  CHECK(sys.packing().pos[0] != 5.0);
}
