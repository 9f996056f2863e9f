#include "sweeps/batch_runner.hpp"

#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/run_parts.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace bijam {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string failure_path(const std::string& part) {
  return part.substr(0, part.size() - 3) + ".failed";
}

// Seconds per cost unit of each class, learnt from the runs finished this time, so the
// ETA of slow DEM rates is not guessed from fast FIRE runs.
struct CostModel {
  std::map<std::string, std::pair<double, double>> seen; // class -> (seconds, units)
  double seconds = 0.0;
  std::size_t runs = 0;

  void add(const BatchTask& t, double s) {
    auto& [sec, units] = seen[t.cost_class];
    sec += s;
    units += t.cost;
    seconds += s;
    ++runs;
  }
  double estimate(const BatchTask& t) const {
    const auto it = seen.find(t.cost_class);
    if (it != seen.end() && it->second.second > 0.0)
      return it->second.first / it->second.second * t.cost;
    return runs > 0 ? seconds / static_cast<double>(runs) : -1.0;
  }
};

} // namespace

std::string batch_part_path(const std::string& parts, const BatchTask& task) {
  std::string joined;
  for (const std::string& a : task.arguments)
    joined += a + '\0';
  return fmt::format("{}/{}-{}.h5", parts, task.name, fnv1a_hex(joined).substr(0, 12));
}

BatchOutcome run_batch(const std::vector<BatchTask>& tasks, const BatchOptions& options) {
  const auto start = Clock::now();
  if (options.jobs < 1)
    throw InputError("--jobs must be at least 1");
  fs::create_directories(options.parts);
  // A kill while writing leaves a temporary; the run it held is run again.
  for (const auto& entry : fs::directory_iterator(options.parts))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path());

  BatchOutcome out;
  out.parts.resize(tasks.size());
  out.errors.resize(tasks.size());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const std::string part = batch_part_path(options.parts, tasks[k]);
    if (fs::exists(part))
      out.parts[k] = part;
    else if (fs::exists(failure_path(part)))
      out.errors[k] = read_text(failure_path(part));
    else {
      todo.push_back(k);
      continue;
    }
    ++out.already_done;
  }
  auto say = [&](const std::string& line) {
    if (options.progress)
      options.progress(fmt::format("{}: {}", options.label, line));
  };
  const std::size_t jobs = std::min(options.jobs, std::max<std::size_t>(todo.size(), 1));
  say(fmt::format("{} runs, {} already done (in {}), {} to run on {} job(s)", tasks.size(),
                  out.already_done, options.parts, todo.size(), jobs));

  std::mutex lock; // HDF5 (a serial build), the outcome and the progress lines
  std::atomic<std::size_t> next{0};
  std::exception_ptr fatal;
  CostModel model;
  std::vector<char> finished(tasks.size(), 0);

  auto eta = [&] {
    double left = 0.0;
    std::size_t unfinished = 0;
    for (std::size_t k : todo)
      if (!finished[k]) {
        const double s = model.estimate(tasks[k]);
        if (s < 0.0)
          return -1.0;
        left += s;
        ++unfinished;
      }
    return left / static_cast<double>(std::max<std::size_t>(std::min(jobs, unfinished), 1));
  };

  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= todo.size())
        return;
      {
        std::lock_guard<std::mutex> g(lock);
        if (fatal)
          return;
      }
      const std::size_t k = todo[i];
      const BatchTask& task = tasks[k];
      const auto began = Clock::now();
      std::optional<RunResult> result;
      std::string error;
      try {
        result = execute(task.spec);
      } catch (const std::exception& e) {
        error = e.what();
        if (error.empty())
          error = "failed without a message";
      }
      const double took = seconds_since(began);
      std::lock_guard<std::mutex> g(lock);
      try {
        const std::string part = batch_part_path(options.parts, task);
        std::string what;
        if (result) {
          write_run_file(part, *result);
          out.parts[k] = part;
          const Transitions& t = result->transitions;
          what = t.count == 0 ? "never jammed"
                 : t.count == 1
                     ? fmt::format("phi_J1 = {:.5f}", t.phi_j1)
                     : fmt::format("phi_J1 = {:.5f}, phi_J2 = {:.5f}", t.phi_j1, *t.phi_j2);
          if (!result->converged)
            what += ", not converged";
        } else {
          write_text_atomically(failure_path(part), error);
          out.errors[k] = error;
          what = "failed: " + error;
        }
        finished[k] = 1;
        model.add(task, took);
        ++out.ran;
        const double elapsed = seconds_since(start);
        say(fmt::format("{}/{} done, elapsed {}, ETA {}; {} in {} ({})", out.already_done + out.ran,
                        tasks.size(), progress_duration(elapsed), progress_duration(eta()),
                        task.name, progress_duration(took), what));
      } catch (...) {
        fatal = std::current_exception();
        return;
      }
    }
  };

  std::vector<std::thread> pool;
  for (std::size_t j = 0; j < jobs && !todo.empty(); ++j)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  if (fatal)
    std::rethrow_exception(fatal);
  for (const std::string& e : out.errors)
    out.failed += !e.empty();
  out.wall_seconds = seconds_since(start);
  return out;
}

} // namespace bijam
