#include "sweeps/batch_runner.hpp"

#include "packing/error.hpp"
#include "sweeps/progress_lines.hpp"
#include "sweeps/run_parts.hpp"
#include "sweeps/worker_pool.hpp"

#include <chrono>

namespace bijam {

std::string batch_part_path(const std::string& parts, const BatchTask& task) {
  return RunParts(parts).finished_path(batch_task_key(task.name, task.arguments));
}

BatchOutcome run_batch(const std::vector<BatchTask>& tasks, const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.jobs < 1)
    throw InputError("--jobs must be at least 1");
  const RunParts parts(options.parts);
  parts.create();
  parts.remove_temporaries();

  BatchOutcome out;
  out.parts.resize(tasks.size());
  out.errors.resize(tasks.size());
  std::vector<std::size_t> todo; // index in tasks of each pool task
  std::vector<PoolTask> pool_tasks;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const std::string key = batch_task_key(tasks[k].name, tasks[k].arguments);
    const FoundPart found = parts.find(key);
    if (found.state == FoundPart::State::Missing) {
      todo.push_back(k);
      pool_tasks.push_back(
          {&tasks[k].spec, key, tasks[k].name, tasks[k].cost_class, tasks[k].cost});
      continue;
    }
    out.parts[k] = found.path;
    out.errors[k] = found.error;
    ++out.already_done;
  }

  PoolOptions pool;
  pool.jobs = options.jobs;
  pool.label = options.label;
  pool.total = tasks.size();
  pool.already_done = out.already_done;
  for (const std::string& e : out.errors)
    pool.already_failed += !e.empty();
  pool.progress = options.progress;
  pool.on_count = options.on_count;
  pool.on_ended = [&](const PoolOutcome& ended) {
    const std::size_t k = todo[ended.index];
    out.parts[k] = ended.part;
    out.errors[k] = ended.error;
  };
  out.ran = run_pool(pool_tasks, parts, pool).ran;
  for (const std::string& e : out.errors)
    out.failed += !e.empty();
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress)
    options.progress(end_line(options.label, out.ran, out.failed, out.wall_seconds));
  return out;
}

} // namespace bijam
