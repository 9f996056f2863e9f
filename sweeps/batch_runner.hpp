#pragma once

#include "backends/run_spec.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bijam {

// One run of a batch that is not a grid (the runs of `bijam converge`).
struct BatchTask {
  // File-name-safe and readable, e.g. "dem-overdamped-rate1e-04-seed2".
  std::string name;
  // The `bijam run` arguments the spec was parsed from: their hash names the part
  // file, so a part is reused only by a task that asks for exactly the same run.
  std::vector<std::string> arguments;
  RunSpec spec;
  // For the ETA: runs of one class cost `cost` units each, and a class's seconds
  // per unit are learnt from its finished runs (DEM: class "dem", cost 1 / rate).
  std::string cost_class;
  double cost = 1.0;
};

struct BatchOptions {
  std::string parts; // the folder of part files; made if absent
  std::size_t jobs = 1;
  std::string label = "batch"; // starts every progress line
  std::function<void(const std::string&)> progress;
  // The ended and total run counts, at the start and after every run (PoolOptions::on_count).
  std::function<void(std::size_t done, std::size_t total)> on_count;
};

struct BatchOutcome {
  std::vector<std::string> parts;  // per task: its part file, empty if it failed
  std::vector<std::string> errors; // per task: why it failed, empty if it finished
  std::size_t already_done = 0;    // found in the parts folder when it started
  std::size_t ran = 0;             // run this time
  std::size_t failed = 0;          // of all tasks
  double wall_seconds = 0.0;
};

// The part file of a task: PARTS/<name>-<hash of arguments>.h5 (and .failed for a run
// that threw, holding its error): sweeps/run_parts.hpp's scheme with batch_task_key.
std::string batch_part_path(const std::string& parts, const BatchTask& task);

// Runs every task without a part yet, `jobs` at a time, in the worker pool
// (sweeps/worker_pool.hpp), which writes each finished run at once, atomically, to its part
// file (a failure to its .failed file), so a kill at any moment loses only the runs in flight
// and a second call runs exactly those. Leftover temporaries of an interrupted write are
// removed first. The parts are left in place: the caller gathers them.
BatchOutcome run_batch(const std::vector<BatchTask>& tasks, const BatchOptions& options);

} // namespace bijam
