#pragma once

#include "backbone/run_result.hpp"
#include "backbone/state.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// The state `name` (J1 or J2, either case) of a run read from `path`; throws
// InputError naming the states the run holds when it lacks that one.
const FullState& stored_state(const RunResult& run, const std::string& name,
                              const std::string& path);

// The run a command reads: a run file, or with `task` (--task K) the run of task K
// stored inside a sweep file. Throws InputError for a sweep without a task (naming
// --task) and for a task the sweep did not store.
RunResult read_run_input(const std::string& path, const CLI::Option* task_opt, std::size_t task);

// Adds --task K with the one help text export and render share.
CLI::Option* add_task_option(CLI::App& command, std::size_t& task);

// `bijam export RUN.h5 [--state J1|J2] [--format lammps-dump|lammps-data|xyz] -o FILE`
class ExportCommand {
public:
  explicit ExportCommand(CLI::App& parent);
  CLI::App* command() const { return command_; }
  int execute() const;

private:
  CLI::App* command_;
  std::string input_, state_ = "J1", format_, output_;
  bool force_ = false;
  std::size_t task_ = 0;
  CLI::Option* task_opt_ = nullptr;
};

} // namespace bijam::app
