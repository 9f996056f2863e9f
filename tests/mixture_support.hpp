#pragma once

// What the physics tests of both backends share: the reference 50:50 mixture
// (delta = 1/1.4 by number, O'Hern et al.) and the mean of a set of phi_J.
#include "backbone/run_request.hpp"
#include "packing/composition.hpp"

#include <cstdint>
#include <vector>

namespace bijam::test {

inline RunRequest mixture_50_50(std::size_t n, std::uint64_t seed, const char* contact) {
  RunRequest r;
  r.composition = composition_from_fn(1.0 / 1.4, 0.5, n);
  r.seed = seed;
  r.contact = contact_law_from_name(contact);
  return r;
}

inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

} // namespace bijam::test
