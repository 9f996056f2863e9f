#pragma once

#include "backbone/run_result.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <utility>

// The one format of the progress lines of a resumable batch of runs (sweep, converge,
// scaling), written by the worker pool (sweeps/worker_pool.hpp):
//   sweep: 42 tasks, 18 already done (in s.h5.parts), 24 to run on 4 job(s)
//   sweep: 24/42 done, 0 failed, elapsed 2h46m, ETA 2h04m; last: task 47 (delta 0.25, xs 0.3,
//     seed 3) in 7m12s: phi_J1 0.88600
//   sweep: ran 24 task(s) this time, 0 failed in all, 4h50m wall
// app/progress_printer.cpp redraws the middle kind in place on a terminal: it tells them by
// " done, " without "already done", so the other kinds must not contain " done, ".
namespace bijam {

// A duration such as "42s", "3m07s" or "2h05m"; "?" when unknown (negative, NaN or absurdly
// large, as an ETA before any run has finished).
std::string progress_duration(double seconds);

// What a finished run found: "phi_J1 0.88600", "phi_J1 0.85595, phi_J2 0.93375" or "never
// jammed", with ", not converged" when a minimisation did not converge.
std::string jamming_note(const RunResult& result);

struct StartCounts {
  std::string label; // "sweep", "converge", "scaling"
  std::size_t tasks = 0;
  std::string scope; // " in shard 1/3", or empty
  std::size_t already_done = 0;
  std::string parts; // the parts folder
  std::size_t to_run = 0;
  std::size_t jobs = 0;
};
std::string start_line(const StartCounts& c);

struct FinishedCounts {
  std::string label;
  std::size_t done = 0, tasks = 0, failed = 0;
  double elapsed = 0.0, eta = -1.0;
  std::string task;   // what the task is: "task 47 (delta 0.25, xs 0.3, seed 3)", "fire-seed1"
  double took = 0.0;  // its run's seconds
  std::string result; // jamming_note, or "failed: <why>"
};
std::string finished_line(const FinishedCounts& c);

std::string end_line(const std::string& label, std::size_t ran, std::size_t failed,
                     double wall_seconds);

// Whether `line` is a finished_line: what a terminal redraws in place.
bool is_finished_line(const std::string& line);

// The seconds left, from the runs finished so far: runs of one cost class cost `cost` units
// each and a class's seconds per unit are learnt from its own runs, so the ETA of slow DEM
// rates is not guessed from fast FIRE runs (a class not seen yet: the mean run so far).
class EtaModel {
public:
  void add(const std::string& cost_class, double cost, double seconds);
  // -1 before any run has finished.
  double estimate(const std::string& cost_class, double cost) const;

private:
  std::map<std::string, std::pair<double, double>> seen_; // class -> (seconds, units)
  double seconds_ = 0.0;
  std::size_t runs_ = 0;
};

} // namespace bijam
