#pragma once

#include <limits>
#include <vector>

// Straight-line least squares with GSL, shared by the rate and scaling fits.
namespace bijam {

struct Line {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double c0 = nan, c1 = nan, cov00 = nan, cov01 = nan, cov11 = nan, chi2 = nan;
};

// y = c0 + c1 x with weights w = 1 / sigma^2; the covariance is that of the given errors
// (not rescaled by chi^2), since the errors are measured ones.
Line weighted_line(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& w);

// Unweighted; the covariance is scaled by the residual variance (GSL's convention), and
// chi2 is the residual sum of squares.
Line plain_line(const std::vector<double>& x, const std::vector<double>& y);

} // namespace bijam
