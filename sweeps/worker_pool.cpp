#include "sweeps/worker_pool.hpp"

#include "sweeps/progress_lines.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace bijam {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A run's result, or why it threw: a failure is recorded, it never stops the batch.
struct Attempt {
  std::optional<RunResult> result;
  std::string error;
  double seconds = 0.0;
};

Attempt attempt(const RunSpec& spec) {
  Attempt a;
  const auto began = Clock::now();
  try {
    a.result = execute(spec);
  } catch (const std::exception& e) {
    a.error = e.what();
  } catch (...) {
    a.error = "failed with an exception that is not a std::exception";
  }
  if (!a.result && a.error.empty())
    a.error = "failed without a message";
  a.seconds = seconds_since(began);
  return a;
}

// Everything the workers share, touched only under `lock` (but `next`).
class Pool {
public:
  Pool(const std::vector<PoolTask>& tasks, const RunParts& parts, const PoolOptions& options)
      : tasks_(tasks), parts_(parts), options_(options), ended_(tasks.size(), 0),
        jobs_(std::min(options.jobs, std::max<std::size_t>(tasks.size(), 1))) {}

  PoolTotals run() {
    say(start_line({options_.label, options_.total, options_.scope, options_.already_done,
                    parts_.folder(), tasks_.size(), jobs_}));
    count();
    std::vector<std::thread> threads;
    for (std::size_t j = 0; j < jobs_ && !tasks_.empty(); ++j)
      threads.emplace_back([this] { work(); });
    for (auto& t : threads)
      t.join();
    if (fatal_)
      std::rethrow_exception(fatal_);
    return totals_;
  }

private:
  void work() {
    for (;;) {
      const std::size_t i = next_++;
      if (i >= tasks_.size())
        return;
      {
        std::lock_guard<std::mutex> g(lock_);
        if (fatal_)
          return;
      }
      const Attempt a = attempt(*tasks_[i].spec);
      std::lock_guard<std::mutex> g(lock_);
      try {
        record(i, a);
      } catch (...) {
        fatal_ = std::current_exception();
        return;
      }
    }
  }

  void record(std::size_t i, const Attempt& a) {
    const PoolTask& task = tasks_[i];
    PoolOutcome ended{i, a.result ? &*a.result : nullptr, a.error, "", a.seconds};
    if (a.result)
      ended.part = parts_.record_finished(task.key, *a.result);
    else
      parts_.record_failed(task.key, a.error);
    if (options_.on_ended)
      options_.on_ended(ended);
    ended_[i] = 1;
    model_.add(task.cost_class, task.cost, a.seconds);
    ++totals_.ran;
    totals_.failed += !a.result;
    count();
    say(finished_line({options_.label, options_.already_done + totals_.ran, options_.total,
                       options_.already_failed + totals_.failed, seconds_since(start_), eta(),
                       task.description, a.seconds,
                       a.result ? jamming_note(*a.result) : "failed: " + a.error}));
  }

  // The unfinished tasks' estimated seconds shared among the jobs that will run them.
  double eta() const {
    double left = 0.0;
    std::size_t unfinished = 0;
    for (std::size_t i = 0; i < tasks_.size(); ++i)
      if (!ended_[i]) {
        const double s = model_.estimate(tasks_[i].cost_class, tasks_[i].cost);
        if (s < 0.0)
          return -1.0;
        left += s;
        ++unfinished;
      }
    return left / static_cast<double>(std::max<std::size_t>(std::min(jobs_, unfinished), 1));
  }

  void count() const {
    if (options_.on_count)
      options_.on_count(options_.already_done + totals_.ran, options_.total);
  }
  void say(const std::string& line) const {
    if (options_.progress)
      options_.progress(line);
  }

  const std::vector<PoolTask>& tasks_;
  const RunParts& parts_;
  const PoolOptions& options_;
  const Clock::time_point start_ = Clock::now();
  std::vector<char> ended_;
  const std::size_t jobs_;
  std::mutex lock_;
  std::atomic<std::size_t> next_{0};
  std::exception_ptr fatal_;
  EtaModel model_;
  PoolTotals totals_;
};

} // namespace

PoolTotals run_pool(const std::vector<PoolTask>& tasks, const RunParts& parts,
                    const PoolOptions& options) {
  return Pool(tasks, parts, options).run();
}

} // namespace bijam
