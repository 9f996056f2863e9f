#include "app/threads_option.hpp"

#include "app/study_driver.hpp"
#include "packing/error.hpp"
#include "packing/loop_threads.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <string>

namespace bijam::app {

namespace {

std::string cpus_text(std::size_t cpus) {
  return fmt::format("{} CPU{}", cpus, cpus == 1 ? "" : "s");
}

void check_range(std::size_t threads) {
  if (threads < 1 || threads > max_loop_threads)
    throw InputError(fmt::format("--threads {} is outside [1, {}]: give a whole number of threads "
                                 "from 1 to {}",
                                 threads, max_loop_threads, max_loop_threads));
}

} // namespace

CLI::Option* add_threads_option(CLI::App& command, std::size_t& threads, const char* what) {
  return command
      .add_option("--threads", threads,
                  fmt::format("threads inside {} (1 to {}, at most the CPUs this process may "
                              "use); the results are the same bits for any number",
                              what, max_loop_threads))
      ->type_name("UINT")
      ->capture_default_str();
}

void check_run_threads(std::size_t threads) {
  check_range(threads);
  const std::size_t cpus = usable_cpus();
  if (threads > cpus)
    throw InputError(fmt::format("--threads {} is more than the {} this process may use: lower it",
                                 threads, cpus_text(cpus)));
}

std::size_t jobs_with_threads(std::size_t jobs, std::size_t threads) {
  if (jobs == 0) {
    check_run_threads(threads);
    return std::max<std::size_t>(1, usable_cpus() / threads);
  }
  check_range(threads);
  const std::size_t cpus = usable_cpus();
  if (threads > 1 && jobs * threads > cpus)
    throw InputError(fmt::format("--jobs {} x --threads {} = {} threads, more than the {} this "
                                 "process may use: lower one of them",
                                 jobs, threads, jobs * threads, cpus_text(cpus)));
  return jobs;
}

} // namespace bijam::app
