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

// `bijam export RUN.h5 [--state J1|J2] [--format lammps-dump|lammps-data|xyz] -o FILE`
class ExportCommand {
public:
  explicit ExportCommand(CLI::App& parent);
  CLI::App* command() const { return command_; }
  int execute() const;

private:
  CLI::App* command_;
  std::string input_, state_ = "J1", format_, output_;
};

} // namespace bijam::app
