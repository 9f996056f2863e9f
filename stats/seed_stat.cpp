#include "stats/seed_stat.hpp"

#include <cmath>

namespace bijam {

SeedStat stat_of(const SeedValues& v) {
  SeedStat s;
  s.count = v.size();
  if (v.empty())
    return s;
  for (const auto& [seed, x] : v)
    s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (const auto& [seed, x] : v)
      ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
    s.sem = s.std / std::sqrt(static_cast<double>(v.size()));
  }
  return s;
}

} // namespace bijam
