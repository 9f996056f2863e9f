#include "sweeps/sweep_runner.hpp"

#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/output_lock.hpp"
#include "sweeps/results_table.hpp"
#include "sweeps/run_parts.hpp"
#include "sweeps/sweep_file.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <mutex>
#include <thread>

namespace bijam {

namespace fs = std::filesystem;

std::string sweep_parts_dir(const std::string& output) {
  return sibling_path(output, ".parts");
}

namespace {

std::string part_path(const std::string& dir, std::size_t task) {
  return fmt::format("{}/{}.h5", dir, run_group_name(task));
}
std::string failure_path(const std::string& dir, std::size_t task) {
  return fmt::format("{}/{}.failed", dir, run_group_name(task));
}

// phi_J of a finished packing, for the progress line.
std::string jamming_note(const RunResult& r) {
  if (r.transitions.count == 0)
    return "never jammed";
  std::string s = fmt::format("phi_J1 {:.5f}", r.transitions.phi_j1);
  if (r.transitions.count >= 2 && r.transitions.phi_j2)
    s += fmt::format(", phi_J2 {:.5f}", *r.transitions.phi_j2);
  return s;
}

struct Finished {
  TableRow row;
  std::string source; // where the full run lives: a part file or "output#task"; empty if none
};

} // namespace

SweepReport run_sweep(const Grid& grid, const SweepOptions& options,
                      const RunArgumentParser& parse) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Task> all = grid_tasks(grid);
  std::vector<Task> tasks;
  for (const Task& t : all)
    if (!options.shard || options.shard->holds(t.index))
      tasks.push_back(t);
  if (tasks.empty())
    throw InputError(fmt::format("shard {} of this grid holds no task (the grid has {})",
                                 options.shard->spec(), all.size()));
  if (options.jobs < 1)
    throw InputError("--jobs must be at least 1");

  // Every task's options are checked before anything is written.
  std::map<std::size_t, RunSpec> specs;
  for (const Task& t : tasks) {
    try {
      specs.emplace(t.index, parse(t.run_arguments(grid)));
    } catch (const InputError& e) {
      throw InputError(fmt::format("grid task {} (delta = {}, {} = {}, seed {}): {}", t.index,
                                   t.delta, grid.composition_key, t.composition, t.seed, e.what()));
    }
  }

  SweepHeader header{
      grid.text, grid.hash, grid.path, grid.backend, options.shard ? options.shard->spec() : "all",
      all.size()};
  const std::string& output = options.output;
  const std::string parts = sweep_parts_dir(output);
  // Held to the end: a second sweep (or --resume) of this output is refused.
  const OutputLock claim(output);
  std::map<std::size_t, Finished> done;
  const bool parts_existed = fs::exists(parts);
  bool output_has_runs = false;

  // --force replaces a finished file afresh; parts of an unfinished sweep are resumed or kept.
  const bool replacing = options.replace && !options.resume && !parts_existed;
  if ((fs::exists(output) || parts_existed) && !replacing) {
    if (!options.resume)
      throw InputError(fmt::format("{} already exists: pass --resume to continue that sweep, or "
                                   "choose another output",
                                   fs::exists(output) ? output : parts));
    if (fs::exists(output)) {
      const SweepContents old = read_sweep_file(output);
      if (old.header.grid_hash != grid.hash)
        throw InputError(fmt::format("{} was made from another grid (hash {}, this grid {}): "
                                     "resume it with the grid file it was made from",
                                     output, old.header.grid_hash, grid.hash));
      if (old.header.shard != header.shard)
        throw InputError(
            fmt::format("{} holds shard {}, not {}", output, old.header.shard, header.shard));
      output_has_runs = hdf5::File::open(output).has_group("runs");
      for (const TableRow& r : old.rows)
        done[r.task] = Finished{r, output_has_runs && r.status != "failed"
                                       ? fmt::format("{}#{}", output, r.task)
                                       : std::string()};
    }
    if (fs::exists(parts)) {
      const std::string marker = parts + "/grid_hash";
      if (fs::exists(marker) && read_text(marker) != grid.hash)
        throw InputError(fmt::format("{} holds runs of another grid: resume it with the grid "
                                     "file it was made from",
                                     parts));
    }
  }

  // Parts are the record of every finished packing; leftovers of a write that a
  // kill interrupted (a part's, or the output's during the final gather) are removed.
  remove_stale_temporaries(output);
  if (parts_existed)
    for (const auto& entry : fs::directory_iterator(parts)) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp-") != std::string::npos) {
        fs::remove(entry.path());
        continue;
      }
      if (name.rfind("task-", 0) != 0)
        continue;
      const std::size_t task = std::stoul(name.substr(5, 6));
      const auto it =
          std::find_if(tasks.begin(), tasks.end(), [&](const Task& t) { return t.index == task; });
      if (it == tasks.end())
        continue;
      if (name.ends_with(".failed"))
        done[task] = Finished{row_from_failure(*it, grid, read_text(entry.path().string())), ""};
      else if (name.ends_with(".h5"))
        done[task] = Finished{row_from_result(*it, read_run_file(entry.path().string())),
                              entry.path().string()};
    }

  std::vector<const Task*> todo;
  for (const Task& t : tasks)
    if (!done.count(t.index))
      todo.push_back(&t);
  if (!todo.empty() && output_has_runs)
    throw InputError(fmt::format("{} is a gathered (finished or merged) sweep file with tasks "
                                 "missing: rerun the missing tasks into a new file and merge",
                                 output));
  if (!todo.empty()) {
    fs::create_directories(parts);
    write_text_atomically(parts + "/grid_hash", grid.hash);
  }

  SweepReport report;
  report.tasks = tasks.size();
  report.already_done = tasks.size() - todo.size();
  auto say = [&](const std::string& line) {
    if (options.progress)
      options.progress(line);
  };
  if (options.on_count)
    options.on_count(done.size(), tasks.size());
  say(fmt::format("sweep: {} tasks{}, {} already done, {} to run on {} job(s)", tasks.size(),
                  options.shard ? " in shard " + options.shard->spec() : "", report.already_done,
                  todo.size(), options.jobs));

  std::mutex lock; // HDF5 (a serial build) and the shared tables
  std::atomic<std::size_t> next{0};
  std::exception_ptr fatal;
  auto rows_in_order = [&] {
    std::vector<TableRow> rows;
    for (const auto& [task, f] : done)
      rows.push_back(f.row);
    return rows;
  };
  auto failed_count = [&] {
    std::size_t n = 0;
    for (const auto& [task, f] : done)
      n += f.row.status == "failed";
    return n;
  };

  auto worker = [&] {
    for (;;) {
      const std::size_t k = next++;
      if (k >= todo.size())
        return;
      {
        std::lock_guard<std::mutex> g(lock);
        if (fatal)
          return;
      }
      const Task& task = *todo[k];
      std::optional<RunResult> result;
      std::string error;
      try {
        result = execute(specs.at(task.index));
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::lock_guard<std::mutex> g(lock);
      try {
        if (result) {
          const std::string path = part_path(parts, task.index);
          write_run_file(path, *result);
          done[task.index] = Finished{row_from_result(task, *result), path};
        } else {
          write_text_atomically(failure_path(parts, task.index), error);
          done[task.index] = Finished{row_from_failure(task, grid, error), ""};
        }
        ++report.ran;
        SweepHeader running = header;
        running.gathered = false;
        write_sweep_file(output, running, rows_in_order());
        if (options.on_count)
          options.on_count(done.size(), tasks.size());
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::size_t remaining = todo.size() - report.ran;
        say(fmt::format("sweep: {}/{} done, {} failed, elapsed {}, ETA {}{}", done.size(),
                        tasks.size(), failed_count(), progress_duration(elapsed),
                        progress_duration(elapsed / static_cast<double>(report.ran) *
                                          static_cast<double>(remaining)),
                        error.empty()
                            ? fmt::format("; last: task {} (delta {}, {} {}, seed {}): {}",
                                          task.index, task.delta, grid.composition_key,
                                          task.composition, task.seed, jamming_note(*result))
                            : fmt::format(" (task {} failed: {})", task.index, error)));
      } catch (...) {
        fatal = std::current_exception();
        return;
      }
    }
  };

  std::vector<std::thread> pool;
  const std::size_t jobs = std::min(options.jobs, std::max<std::size_t>(todo.size(), 1));
  for (std::size_t j = 0; j < jobs; ++j)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  if (fatal)
    std::rethrow_exception(fatal);

  // Everything is done: gather the runs into the output and drop the parts.
  std::vector<std::string> sources;
  for (const auto& [task, f] : done)
    sources.push_back(options.traces ? f.source : std::string());
  const bool any_source =
      std::any_of(sources.begin(), sources.end(), [](const std::string& s) { return !s.empty(); });
  if (report.ran > 0 || parts_existed) {
    write_sweep_file(output, header, rows_in_order(),
                     any_source ? sources : std::vector<std::string>{});
    fs::remove_all(parts);
  }
  report.failed = failed_count();
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  say(fmt::format("sweep: ran {} task(s) this time, {} failed in all, {} wall", report.ran,
                  report.failed, progress_duration(report.wall_seconds)));
  return report;
}

} // namespace bijam
