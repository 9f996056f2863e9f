#include "packing/magnitude_key.hpp"
#include "packing/random.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

using namespace bijam;

namespace {

std::vector<double> sample_of_doubles() {
  std::vector<double> xs{0.0,
                         -0.0,
                         std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::min(),
                         1.0,
                         -1.0,
                         std::nextafter(1.0, 2.0),
                         std::numeric_limits<double>::max()};
  Rng rng(3);
  for (int k = 0; k < 2000; ++k)
    xs.push_back((rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0) * rng.uniform(0.0, 1.0) *
                 std::pow(10.0, rng.uniform(-300.0, 300.0)));
  return xs;
}

} // namespace

TEST_CASE("magnitude keys bound |x| from above, within a millionth for normal numbers",
          "[packing]") {
  for (double x : sample_of_doubles()) {
    INFO("x = " << x);
    const double above = above_magnitude_key(magnitude_key(x));
    CHECK(std::abs(x) < above);
    if (std::abs(x) >= std::numeric_limits<double>::min() &&
        std::abs(x) < std::numeric_limits<double>::max() / 2)
      CHECK(above <= std::abs(x) * (1.0 + std::ldexp(1.0, -19)));
  }
}

TEST_CASE("magnitude keys are ordered as |x|", "[packing]") {
  std::vector<double> xs = sample_of_doubles();
  std::sort(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (std::size_t k = 1; k < xs.size(); ++k) {
    INFO(xs[k - 1] << " then " << xs[k]);
    CHECK(magnitude_key(xs[k - 1]) <= magnitude_key(xs[k]));
  }
}

TEST_CASE("the key of an infinity or a NaN bounds nothing finite", "[packing]") {
  for (double x :
       {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()})
    CHECK(above_magnitude_key(magnitude_key(x)) == std::numeric_limits<double>::infinity());
  CHECK(std::max(magnitude_key(std::numeric_limits<double>::quiet_NaN()), magnitude_key(1e300)) ==
        magnitude_key(std::numeric_limits<double>::quiet_NaN()));
}
