#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bijam {

struct MergeReport {
  std::size_t rows = 0;
  std::vector<std::size_t> missing; // grid tasks no input holds
};

// Merges sweep files of one grid (shards, or pieces of one) into `output`:
// refuses files of different grids (by hash) and a task present twice, stores
// every run, and reports the grid's tasks that none of the inputs holds. The
// output is written atomically; nothing is written on a refusal.
MergeReport merge_sweeps(const std::string& output, const std::vector<std::string>& inputs);

} // namespace bijam
