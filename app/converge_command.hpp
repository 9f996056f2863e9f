#pragma once

#include "app/command.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace bijam::app {

// `bijam converge --delta D (--xs X | --fn F) [-N N] --seeds 1-3 --rates R1,R2,...
//  --damping paper,overdamped -o OUT.h5 [--report DIR] [--format png|pdf|svg] [--jobs J]
//  [--resume] [--json]
//  [any other `bijam run` option]`: DEM at each rate in each damping regime and FIRE,
// per seed, on the same initial disks; fits, verdicts, OUT.h5 and a report folder.
class ConvergeCommand : public Command {
public:
  explicit ConvergeCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  // Exit status 0, or 3 when some run failed or did not converge (said in the output).
  int execute() const override;

private:
  CLI::App* command_;
  std::string seeds_ = "1-3";
  std::string rates_ = "1e-3,3e-4,1e-4";
  std::string damping_ = "paper,overdamped";
  std::string output_, report_, format_ = "png";
  std::size_t jobs_ = 0;    // 0: not given
  std::size_t threads_ = 1; // inside each run (RunSpec::threads)
  double tolerance_ = 1e-3;
  bool resume_ = false, json_ = false, quiet_ = false, force_ = false;
};

} // namespace bijam::app
