#include "stats/straight_line.hpp"

#include <gsl/gsl_fit.h>

namespace bijam {

Line weighted_line(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& w) {
  Line l;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &l.c0, &l.c1, &l.cov00, &l.cov01,
                  &l.cov11, &l.chi2);
  return l;
}

Line plain_line(const std::vector<double>& x, const std::vector<double>& y) {
  Line l;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &l.c0, &l.c1, &l.cov00, &l.cov01, &l.cov11,
                 &l.chi2);
  return l;
}

} // namespace bijam
