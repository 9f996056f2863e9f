#pragma once

#include "backends/run_spec.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/shard.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace bijam {

struct SweepOptions {
  std::string output;
  std::size_t jobs = 1;
  // Threads inside each packing (RunSpec::threads). The results do not depend on it, so it is
  // no part of the grid's hash, a task's key or its part file: a resume may change it.
  std::size_t threads = 1;
  bool resume = false;
  // Without resume: an existing output is replaced by a fresh sweep (--force), not refused.
  bool replace = false;
  std::optional<Shard> shard;
  bool traces = true; // store each run's traces and transition states in the output
  std::function<void(const std::string&)> progress;
  // Called (under the pool's lock) with the finished and total task counts, at
  // the start and after every packing: what an interrupted sweep reports.
  std::function<void(std::size_t done, std::size_t total)> on_count;
};

struct SweepReport {
  std::size_t tasks = 0;        // in this sweep (its shard)
  std::size_t already_done = 0; // found finished when it started
  std::size_t ran = 0;          // run this time
  std::size_t failed = 0;       // of all tasks, failed
  double wall_seconds = 0.0;
};

// Runs every task of the grid (or of its shard) not yet finished, `jobs` at a
// time, in the worker pool (sweeps/worker_pool.hpp). Each finished packing is written at
// once, atomically, to OUTPUT.parts/task-NNNNNN.h5 (sweeps/run_parts.hpp) and the table in
// OUTPUT is rewritten, so a kill at any moment loses only the packings in flight; --resume
// picks up exactly those.
// When every task is done the runs are gathered into OUTPUT and the parts removed.
// Bad input (grid, arguments, resume onto another grid) throws InputError before
// anything is written.
SweepReport run_sweep(const Grid& grid, const SweepOptions& options,
                      const RunArgumentParser& parse);

std::string sweep_parts_dir(const std::string& output);

} // namespace bijam
