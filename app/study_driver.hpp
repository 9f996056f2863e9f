#pragma once

#include "app/output_rule.hpp"
#include "sweeps/batch_runner.hpp"
#include "sweeps/output_lock.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace bijam::app {

// What the resumable study commands (converge, scaling) do around their batch of runs, in one
// place: the overwrite rule for the output (with --force), the parts and report folders, the
// lock held until the study is written (a second writer or --resume is refused), the
// temporaries a killed final write left behind, and the batch itself.
struct StudyOutput {
  std::string output; // the study's HDF5 file
  OutputKind kind = OutputKind::Convergence;
  std::vector<std::string> inputs; // files the study reads (never replaced)
  bool force = false, resume = false;
  std::string report_option; // --report, empty for the default
  std::string report_marker; // the first line of a report this command writes
};

class StudyDriver {
public:
  // Checks everything and takes the lock; throws InputError (one line) before any run.
  explicit StudyDriver(const StudyOutput& out);
  const std::string& parts() const { return parts_; }
  const std::filesystem::path& report_folder() const { return folder_; }
  // jobs 0: every CPU this process may use.
  BatchOutcome run(const std::vector<BatchTask>& tasks, std::size_t jobs, const std::string& label,
                   bool quiet) const;

private:
  std::string parts_;
  std::filesystem::path folder_;
  std::unique_ptr<OutputLock> lock_;
};

// What --resume compares between the study on disk and the one asked for: a resume continues a
// study, it never swaps it for another. `fixed` must be equal (composition, contact, the
// options every run gets); `growing` may only gain members (seeds, rates, sizes), never lose
// one. Throws InputError naming the first difference.
struct StudyIdentity {
  std::vector<std::pair<std::string, std::string>> fixed;
  std::vector<std::pair<std::string, std::vector<std::string>>> growing;
};
void check_resume_matches(const std::string& output, const StudyIdentity& on_disk,
                          const StudyIdentity& asked);

// The values a run option is given in `args` ("--init A ... --init B" -> {A, B}): the files a
// study's runs read.
std::vector<std::string> option_values(const std::vector<std::string>& args,
                                       const std::string& name);

// The study's runs from its finished batch, index for index with its tasks: finished(k, part)
// for a task that wrote its part file, failed(k, error) for one that did not.
template <class Finished, class Failed>
auto study_runs(const BatchOutcome& outcome, Finished finished, Failed failed) {
  std::vector<decltype(finished(std::size_t{}, outcome.parts.front()))> runs;
  for (std::size_t k = 0; k < outcome.parts.size(); ++k)
    if (!outcome.parts[k].empty())
      runs.push_back(finished(k, outcome.parts[k]));
    else
      runs.push_back(failed(k, outcome.errors[k]));
  return runs;
}

// The CPUs this process may run on (its affinity mask, as under taskset or a Slurm
// allocation), at least 1.
std::size_t usable_cpus();

} // namespace bijam::app
