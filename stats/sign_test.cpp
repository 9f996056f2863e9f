#include "stats/sign_test.hpp"

#include <algorithm>
#include <gsl/gsl_cdf.h>

namespace bijam {

double sign_test_p(std::size_t plus, std::size_t minus) {
  const std::size_t n = plus + minus;
  if (n == 0)
    return 1.0;
  const auto low = static_cast<unsigned>(std::min(plus, minus));
  // The binomial is symmetric at 1/2: twice the lower tail, which counts the
  // central value twice when the split is even, hence the cap.
  return std::min(1.0, 2.0 * gsl_cdf_binomial_P(low, 0.5, static_cast<unsigned>(n)));
}

} // namespace bijam
