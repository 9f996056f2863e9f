#include "sweeps/sweep_runner.hpp"

#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/output_lock.hpp"
#include "sweeps/progress_lines.hpp"
#include "sweeps/results_table.hpp"
#include "sweeps/run_parts.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/worker_pool.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <utility>

namespace bijam {

namespace fs = std::filesystem;

std::string sweep_parts_dir(const std::string& output) {
  return sibling_path(output, ".parts");
}

namespace {

// The folder's marker: which grid its parts are runs of.
constexpr const char* grid_marker = "grid_hash";

struct Finished {
  TableRow row;
  std::string source; // where the full run lives: a part file or "output#task"; empty if none
};

// The tasks of the grid this sweep runs (its shard's), each with its checked run options.
struct SweepTasks {
  std::vector<Task> tasks;
  std::map<std::size_t, RunSpec> specs; // by task index
  std::size_t grid_tasks = 0;
};

SweepTasks select_tasks(const Grid& grid, const SweepOptions& options,
                        const RunArgumentParser& parse) {
  SweepTasks s;
  const std::vector<Task> all = grid_tasks(grid);
  s.grid_tasks = all.size();
  for (const Task& t : all)
    if (!options.shard || options.shard->holds(t.index))
      s.tasks.push_back(t);
  if (s.tasks.empty())
    throw InputError(fmt::format("shard {} of this grid holds no task (the grid has {})",
                                 options.shard->spec(), all.size()));
  if (options.jobs < 1)
    throw InputError("--jobs must be at least 1");
  // Every task's options are checked before anything is written.
  for (const Task& t : s.tasks) {
    try {
      RunSpec spec = parse(t.run_arguments(grid));
      spec.threads = options.threads;
      s.specs.emplace(t.index, std::move(spec));
    } catch (const InputError& e) {
      throw InputError(fmt::format("grid task {} (delta = {}, {} = {}, seed {}): {}", t.index,
                                   t.delta, grid.composition_key, t.composition, t.seed, e.what()));
    }
  }
  return s;
}

// What an earlier try of this sweep left: the table in the output and the parts.
struct EarlierTry {
  std::map<std::size_t, Finished> done;
  bool parts_existed = false;
  bool output_has_runs = false; // a gathered file: nothing may be added to it
};

// Refuses an output or parts folder that this sweep may not continue (no --resume, another
// grid or shard) and reads what it may.
EarlierTry read_earlier_try(const Grid& grid, const SweepOptions& options,
                            const SweepHeader& header, const RunParts& parts) {
  EarlierTry e;
  const std::string& output = options.output;
  e.parts_existed = fs::exists(parts.folder());
  // --force replaces a finished file afresh; parts of an unfinished sweep are resumed or kept.
  const bool replacing = options.replace && !options.resume && !e.parts_existed;
  if ((!fs::exists(output) && !e.parts_existed) || replacing)
    return e;
  if (!options.resume)
    throw InputError(fmt::format("{} already exists: pass --resume to continue that sweep, or "
                                 "choose another output",
                                 fs::exists(output) ? output : parts.folder()));
  if (fs::exists(output)) {
    const SweepContents old = read_sweep_file(output);
    if (old.header.grid_hash != grid.hash)
      throw InputError(fmt::format("{} was made from another grid (hash {}, this grid {}): "
                                   "resume it with the grid file it was made from",
                                   output, old.header.grid_hash, grid.hash));
    if (old.header.shard != header.shard)
      throw InputError(
          fmt::format("{} holds shard {}, not {}", output, old.header.shard, header.shard));
    e.output_has_runs = hdf5::File::open(output).has_group("runs");
    for (const TableRow& r : old.rows)
      e.done[r.task] = Finished{r, e.output_has_runs && r.status != "failed"
                                       ? fmt::format("{}#{}", output, r.task)
                                       : std::string()};
  }
  if (e.parts_existed) {
    const std::optional<std::string> marker = parts.marker(grid_marker);
    if (marker && *marker != grid.hash)
      throw InputError(fmt::format("{} holds runs of another grid: resume it with the grid "
                                   "file it was made from",
                                   parts.folder()));
  }
  return e;
}

// The parts are the record of every packing that ended; they win over the table's rows.
void read_parts(const Grid& grid, const std::vector<Task>& tasks, const RunParts& parts,
                std::map<std::size_t, Finished>& done) {
  for (const Task& t : tasks) {
    const FoundPart found = parts.find(grid_task_key(t.index));
    if (found.state == FoundPart::State::Finished)
      done[t.index] = Finished{row_from_result(t, read_run_file(found.path)), found.path};
    else if (found.state == FoundPart::State::Failed)
      done[t.index] = Finished{row_from_failure(t, grid, found.error), ""};
  }
}

std::vector<TableRow> rows_in_order(const std::map<std::size_t, Finished>& done) {
  std::vector<TableRow> rows;
  for (const auto& [task, f] : done)
    rows.push_back(f.row);
  return rows;
}

std::size_t failed_count(const std::map<std::size_t, Finished>& done) {
  std::size_t n = 0;
  for (const auto& [task, f] : done)
    n += f.row.status == "failed";
  return n;
}

std::string describe(const Task& t, const Grid& grid) {
  return fmt::format("task {} (delta {}, {} {}, seed {})", t.index, t.delta, grid.composition_key,
                     t.composition, t.seed);
}

} // namespace

SweepReport run_sweep(const Grid& grid, const SweepOptions& options,
                      const RunArgumentParser& parse) {
  const auto start = std::chrono::steady_clock::now();
  const SweepTasks selected = select_tasks(grid, options, parse);
  const std::vector<Task>& tasks = selected.tasks;
  const SweepHeader header{grid.text,
                           grid.hash,
                           grid.path,
                           grid.backend,
                           options.shard ? options.shard->spec() : "all",
                           selected.grid_tasks};
  const std::string& output = options.output;
  const RunParts parts(sweep_parts_dir(output));
  // Held to the end: a second sweep (or --resume) of this output is refused.
  const OutputLock claim(output);
  EarlierTry earlier = read_earlier_try(grid, options, header, parts);
  std::map<std::size_t, Finished>& done = earlier.done;

  // Leftovers of a write that a kill interrupted (a part's, or the output's during the final
  // gather) are removed.
  remove_stale_temporaries(output);
  parts.remove_temporaries();
  if (earlier.parts_existed)
    read_parts(grid, tasks, parts, done);

  std::vector<const Task*> todo;
  std::vector<PoolTask> pool_tasks;
  for (const Task& t : tasks)
    if (!done.count(t.index)) {
      todo.push_back(&t);
      pool_tasks.push_back(
          {&selected.specs.at(t.index), grid_task_key(t.index), describe(t, grid), "", 1.0});
    }
  if (!todo.empty() && earlier.output_has_runs)
    throw InputError(fmt::format("{} is a gathered (finished or merged) sweep file with tasks "
                                 "missing: rerun the missing tasks into a new file and merge",
                                 output));
  if (!todo.empty()) {
    parts.create();
    parts.write_marker(grid_marker, grid.hash);
  }

  SweepReport report;
  report.tasks = tasks.size();
  report.already_done = tasks.size() - todo.size();
  PoolOptions pool;
  pool.jobs = options.jobs;
  pool.label = "sweep";
  pool.scope = options.shard ? " in shard " + options.shard->spec() : "";
  pool.total = tasks.size();
  pool.already_done = report.already_done;
  pool.already_failed = failed_count(done);
  pool.progress = options.progress;
  pool.on_count = options.on_count;
  pool.on_ended = [&](const PoolOutcome& ended) {
    const Task& task = *todo[ended.index];
    done[task.index] = ended.result ? Finished{row_from_result(task, *ended.result), ended.part}
                                    : Finished{row_from_failure(task, grid, ended.error), ""};
    SweepHeader running = header;
    running.gathered = false;
    write_sweep_file(output, running, rows_in_order(done));
  };
  report.ran = run_pool(pool_tasks, parts, pool).ran;

  // Everything is done: gather the runs into the output and drop the parts.
  std::vector<std::string> sources;
  for (const auto& [task, f] : done)
    sources.push_back(options.traces ? f.source : std::string());
  const bool any_source =
      std::any_of(sources.begin(), sources.end(), [](const std::string& s) { return !s.empty(); });
  if (report.ran > 0 || earlier.parts_existed) {
    write_sweep_file(output, header, rows_in_order(done),
                     any_source ? sources : std::vector<std::string>{});
    fs::remove_all(parts.folder());
  }
  report.failed = failed_count(done);
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress)
    options.progress(end_line("sweep", report.ran, report.failed, report.wall_seconds));
  return report;
}

} // namespace bijam
