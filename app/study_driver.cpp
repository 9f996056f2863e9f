#include "app/study_driver.hpp"

#include "app/interrupt_handler.hpp"
#include "app/progress_printer.hpp"
#include "app/study_arguments.hpp"
#include "io/atomic_file.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <sched.h>
#include <thread>

namespace bijam::app {

StudyDriver::StudyDriver(const StudyOutput& out) : parts_(sibling_path(out.output, ".parts")) {
  check_output(out.output, out.kind, out.inputs, out.force);
  folder_ =
      check_study_folders(out.output, parts_, out.resume, out.report_option, out.report_marker);
  lock_ = std::make_unique<OutputLock>(out.output);
  remove_stale_temporaries(out.output);
}

BatchOutcome StudyDriver::run(const std::vector<BatchTask>& tasks, std::size_t jobs,
                              const std::string& label, bool quiet) const {
  BatchOptions batch;
  batch.parts = parts_;
  batch.jobs = jobs > 0 ? jobs : usable_cpus();
  batch.label = label;
  if (!quiet)
    batch.progress = progress_printer();
  // A study interrupted mid-batch says how far it got, as a sweep does: its finished runs are
  // kept in the parts folder for --resume.
  batch.on_count = count_for_interrupt;
  report_counts_on_interrupt("runs");
  return run_batch(tasks, batch);
}

void check_resume_matches(const std::string& output, const StudyIdentity& on_disk,
                          const StudyIdentity& asked) {
  for (const auto& [key, value] : on_disk.fixed)
    for (const auto& [key2, value2] : asked.fixed)
      if (key == key2 && value != value2)
        throw InputError(fmt::format("--resume: {} is a study of {} {}, not {}: a resume continues "
                                     "the same study; choose another output for this one",
                                     output, key, value, value2));
  for (const auto& [key, values] : on_disk.growing)
    for (const auto& [key2, values2] : asked.growing)
      if (key == key2)
        for (const std::string& v : values)
          if (std::find(values2.begin(), values2.end(), v) == values2.end())
            throw InputError(fmt::format(
                "--resume: {} holds {} {}, which this command leaves out: a resume may add {}s but "
                "drop none (give them all, or choose another output)",
                output, key, v, key));
}

std::size_t usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
    return static_cast<std::size_t>(CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<std::string> option_values(const std::vector<std::string>& args,
                                       const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k + 1 < args.size(); ++k)
    if (args[k] == name)
      out.push_back(args[k + 1]);
  return out;
}

} // namespace bijam::app
