#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace bijam::app {

// `bijam equivalence FIRE.h5 DEM_OVERDAMPED.h5 [DEM_PAPER.h5] -o REPORT [--format F]`: the
// equivalence map of slow DEM and energy minimisation (sweeps/crosscheck/*.toml).
class EquivalenceCommand : public Command {
public:
  explicit EquivalenceCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string fire_, overdamped_, paper_, output_;
  std::vector<std::string> more_fire_, more_overdamped_, more_paper_;
  double tolerance_ = 0.002, sigmas_ = 2.0;
  bool point_errors_ = false;
  bool control_ = false;
  std::string count_rule_ = "sign-test";
  std::string format_ = "png";
  bool force_ = false;
  OutputFlags output_flags_;
};

} // namespace bijam::app
