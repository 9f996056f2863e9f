#pragma once

#include <cstdint>

namespace bijam {

// xoshiro256** seeded through splitmix64: a small generator whose stream is the
// same on every compiler and standard library, so a seed names the same disks
// everywhere (std::uniform_real_distribution does not promise that).
class Rng {
public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
  std::uint64_t s_[4];
};

} // namespace bijam
