#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace bijam {

// Values of one quantity over seeds (realisations), as (seed, value).
using SeedValues = std::vector<std::pair<std::uint64_t, double>>;

// Mean, sample standard deviation and standard error of the mean over seeds (std and
// sem are 0 for a single value).
struct SeedStat {
  double mean = 0.0, std = 0.0, sem = 0.0;
  std::size_t count = 0;
};

SeedStat stat_of(const SeedValues& values);

} // namespace bijam
