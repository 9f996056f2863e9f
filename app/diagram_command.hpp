#pragma once

#include "app/command.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bijam::app {

// `bijam diagram SWEEP.h5 [MORE.h5 ...] -o REPORT/ [--phi-mono X] [--gnuplot PROGRAM]
// [--resolution N] [--format png|pdf|svg] [--json]`: more sweeps of the same backend, law and N add
// realisations.
class DiagramCommand : public Command {
public:
  explicit DiagramCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::vector<std::string> inputs_;
  std::string output_, gnuplot_ = "gnuplot", format_ = "png";
  bool json_ = false, quiet_ = false, force_ = false;
  std::optional<double> phi_mono_;
  std::size_t resolution_ = 201;
};

} // namespace bijam::app
