#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>

namespace bijam::app {

// --threads T: how many threads each run's loops use (RunSpec::threads, packing/loop_threads.hpp).
// The results are the same bits for any T, so T is how a run is executed, never what it computes:
// it enters no run file's parameters, no part file's name, no task key and no study's identity
// (a study resumed with another --threads reuses its parts). `what` ends the help text: "this one
// run", "each packing", ...
CLI::Option* add_threads_option(CLI::App& command, std::size_t& threads, const char* what);

// For `bijam run`: T in [1, max_loop_threads] and at most the CPUs this process may use (its
// affinity mask, usable_cpus()); throws InputError (one line) otherwise.
void check_run_threads(std::size_t threads);

// For the batch commands (sweep, converge, scaling): the runs at a time for --jobs J (0: not
// given) with --threads T. T is checked as for one run; J not given is every CPU shared out,
// max(1, CPUs / T); with T > 1, J x T may not exceed the CPUs (with T = 1, --jobs keeps its
// meaning: whole runs, any number of them at a time). Throws InputError (one line) naming both
// values and the CPU count.
std::size_t jobs_with_threads(std::size_t jobs, std::size_t threads);

} // namespace bijam::app
