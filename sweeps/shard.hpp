#pragma once

#include <cstddef>
#include <string>

namespace bijam {

// Part K of N (1-based) of a task list. Task i belongs to part (i mod N) + 1:
// round robin, so every part gets its share of the slow corners of a grid, and
// the partition depends only on the task order, never on timing.
struct Shard {
  std::size_t k = 1;
  std::size_t n = 1;
  bool holds(std::size_t task_index) const { return task_index % n == k - 1; }
  std::string spec() const { return std::to_string(k) + "/" + std::to_string(n); }
};

// Parses "K/N" with 1 <= K <= N; throws InputError otherwise.
Shard parse_shard(const std::string& spec);

} // namespace bijam
