#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"
#include "app/state_input.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam export RUN.h5 [--state J1|J2] [--format lammps-dump|lammps-data|xyz] -o FILE`
class ExportCommand : public Command {
public:
  explicit ExportCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string input_, state_, format_, output_;
  bool force_ = false;
  OutputFlags output_flags_;
  std::size_t task_ = 0;
  CLI::Option* task_opt_ = nullptr;
};

} // namespace bijam::app
