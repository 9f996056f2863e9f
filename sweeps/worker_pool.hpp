#pragma once

#include "backends/run_spec.hpp"
#include "sweeps/run_parts.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

// The one worker pool of the resumable runners (sweep_runner, batch_runner): `jobs` threads
// claim the tasks still to run one at a time, run each, and, under one lock (HDF5 is a serial
// build), write its part at once (sweeps/run_parts.hpp), tell the runner, count it and print
// its progress line (sweeps/progress_lines.hpp).
namespace bijam {

// One run still to do.
struct PoolTask {
  const RunSpec* spec = nullptr;
  std::string key;         // its part's key in the parts folder
  std::string description; // its progress name: "task 47 (delta 0.25, xs 0.3, seed 3)"
  // For the ETA (EtaModel in sweeps/progress_lines.hpp): a class's runs cost `cost` units.
  std::string cost_class;
  double cost = 1.0;
};

// What became of one task: a result, or the error it threw.
struct PoolOutcome {
  std::size_t index = 0;             // in the pool's task list
  const RunResult* result = nullptr; // null when the run threw
  std::string error;                 // why it threw, never empty then
  std::string part;                  // the part file written for a result
  double seconds = 0.0;              // the run's own time
};

struct PoolOptions {
  std::size_t jobs = 1;
  std::string label; // starts every progress line: "sweep", "converge"
  std::string scope; // after the task count in the first line: " in shard 1/3", or empty
  // The whole batch, for the counts: its tasks, of which already_done were found ended when
  // it started, already_failed of them failed.
  std::size_t total = 0, already_done = 0, already_failed = 0;
  std::function<void(const std::string&)> progress;
  // Called with the ended and total task counts at the start and after every run (under the
  // lock): what an interrupted batch reports (app/sweep_commands.cpp's signal handler).
  std::function<void(std::size_t done, std::size_t total)> on_count;
  // Called under the lock once a task's part is written, before its count and line. What it
  // throws (a table that cannot be written) stops the pool: no task is claimed after it, those
  // in flight finish, and run_pool rethrows it.
  std::function<void(const PoolOutcome&)> on_ended;
};

struct PoolTotals {
  std::size_t ran = 0;    // tasks run this time
  std::size_t failed = 0; // of them, failed
};

// Runs every task, writing a finished run to parts.record_finished(key) and a failed one (any
// exception; its message, or "failed without a message") to parts.record_failed(key). The
// folder must exist.
PoolTotals run_pool(const std::vector<PoolTask>& tasks, const RunParts& parts,
                    const PoolOptions& options);

} // namespace bijam
