#pragma once

#include "sweeps/results_table.hpp"

#include <string>
#include <vector>

namespace bijam {

// Mean and standard deviation over the realisations of one grid point, as the
// paper plots them (std is the sample standard deviation; 0 for one run).
struct PointAverage {
  std::string backend, contact;
  double delta = 0.0, xs_requested = 0.0, xs = 0.0, fn = 0.0;
  std::size_t n = 0;
  std::size_t runs = 0;   // finished runs averaged
  std::size_t failed = 0; // failed runs left out
  std::size_t two = 0;    // runs with two transitions
  struct Stat {
    double mean = 0.0, std = 0.0;
    std::size_t count = 0;
  };
  Stat phi_j1, phi_j2, n_l1, n_s1, n_s2, dn_s, alpha1, alpha2;
};

// Groups rows by (backend, contact, N, delta, requested composition) in first-seen order.
std::vector<PointAverage> average_over_realisations(const std::vector<TableRow>& rows);

} // namespace bijam
