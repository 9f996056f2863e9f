#include "packing/composition.hpp"

#include "packing/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace bijam {

double xs_from_fn(double fn, double delta) {
  const double d2 = delta * delta;
  return fn * d2 / (1.0 - fn + fn * d2);
}

double fn_from_xs(double xs, double delta) {
  const double d2 = delta * delta;
  return xs / (xs + (1.0 - xs) * d2);
}

namespace {

void check_common(double delta, std::size_t n) {
  if (!(delta > 0.0 && delta <= 1.0))
    throw InputError(fmt::format("delta = {} is outside (0, 1]: delta is r_S / r_L", delta));
  if (n < 2)
    throw InputError(fmt::format("N = {} is too small: N must be at least 2", n));
}

Composition from_small_count(double delta, double xs_requested, std::size_t n_small, std::size_t n,
                             bool both_species_wanted) {
  Composition c;
  c.delta = delta;
  c.n_small = n_small;
  c.n_large = n - n_small;
  c.xs_requested = xs_requested;
  if (both_species_wanted && (c.n_small == 0 || c.n_large == 0))
    throw InputError(fmt::format(
        "composition X_S = {} with N = {} rounds to N_L = {}, N_S = {}: both species need at "
        "least one disk; raise N or move X_S away from 0 and 1",
        xs_requested, n, c.n_large, c.n_small));
  const double d2 = delta * delta;
  c.xs = static_cast<double>(c.n_small) * d2 /
         (static_cast<double>(c.n_large) + static_cast<double>(c.n_small) * d2);
  c.fn = static_cast<double>(c.n_small) / static_cast<double>(n);
  return c;
}

} // namespace

Composition composition_from_xs(double delta, double xs, std::size_t n) {
  check_common(delta, n);
  if (!(xs >= 0.0 && xs <= 1.0))
    throw InputError(fmt::format("X_S = {} is outside [0, 1]", xs));
  const double fn = fn_from_xs(xs, delta);
  const auto n_small = static_cast<std::size_t>(std::llround(fn * static_cast<double>(n)));
  return from_small_count(delta, xs, n_small, n, xs > 0.0 && xs < 1.0);
}

Composition composition_from_fn(double delta, double fn, std::size_t n) {
  check_common(delta, n);
  if (!(fn >= 0.0 && fn <= 1.0))
    throw InputError(fmt::format("f_n = {} is outside [0, 1]", fn));
  const auto n_small = static_cast<std::size_t>(std::llround(fn * static_cast<double>(n)));
  return from_small_count(delta, xs_from_fn(fn, delta), n_small, n, fn > 0.0 && fn < 1.0);
}

} // namespace bijam
