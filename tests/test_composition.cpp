#include "packing/composition.hpp"
#include "packing/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace bijam;

TEST_CASE("composition counts follow N_S/N_L = X_S/((1-X_S) delta^2)", "[packing]") {
  const Composition c = composition_from_xs(0.15, 0.1, 1000);
  // N_S / N_L = 0.1 / (0.9 * 0.0225) = 4.938..., so N_S = round(1000 * 4.938/5.938) = 832.
  CHECK(c.n_small == 832);
  CHECK(c.n_large == 168);
  const double d2 = 0.15 * 0.15;
  CHECK(c.xs == Approx(832 * d2 / (168 + 832 * d2)));
  CHECK(std::abs(c.xs - 0.1) < 1e-3);
  CHECK(c.fn == Approx(0.832));
}

TEST_CASE("50:50 by number through f_n", "[packing]") {
  const Composition c = composition_from_fn(1.0 / 1.4, 0.5, 256);
  CHECK(c.n_small == 128);
  CHECK(c.n_large == 128);
  CHECK(c.xs == Approx(0.5 / 1.96 / (0.5 + 0.5 / 1.96)));
}

TEST_CASE("f_n and X_S convert into each other", "[packing]") {
  for (double delta : {0.1, 0.25, 0.5, 1.0 / 1.4, 1.0})
    for (double fn : {0.0, 0.05, 0.3, 0.5, 0.9, 1.0}) {
      const double xs = xs_from_fn(fn, delta);
      CHECK(fn_from_xs(xs, delta) == Approx(fn).margin(1e-14));
    }
  CHECK(xs_from_fn(0.5, 1.0) == Approx(0.5));
}

TEST_CASE("pure compositions are allowed, empty species are not", "[packing]") {
  CHECK(composition_from_xs(0.3, 0.0, 10).n_small == 0);
  CHECK(composition_from_xs(0.3, 1.0, 10).n_large == 0);
  CHECK_THROWS_AS(composition_from_xs(0.9, 1e-4, 10), InputError);
  CHECK_THROWS_AS(composition_from_xs(0.1, 0.999, 10), InputError);
  CHECK_THROWS_AS(composition_from_xs(0.0, 0.5, 10), InputError);
  CHECK_THROWS_AS(composition_from_xs(1.2, 0.5, 10), InputError);
  CHECK_THROWS_AS(composition_from_xs(0.5, -0.1, 10), InputError);
  CHECK_THROWS_AS(composition_from_fn(0.5, 1.5, 10), InputError);
  CHECK_THROWS_AS(composition_from_xs(0.5, 0.5, 1), InputError);
}
