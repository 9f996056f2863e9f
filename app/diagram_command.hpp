#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace bijam::app {

// `bijam diagram SWEEP.h5 -o REPORT/ [--phi-mono X] [--gnuplot PROGRAM] [--resolution N]`
class DiagramCommand {
public:
  explicit DiagramCommand(CLI::App& parent);
  CLI::App* command() const { return command_; }
  int execute() const;

private:
  CLI::App* command_;
  std::string input_, output_, gnuplot_ = "gnuplot";
  std::optional<double> phi_mono_;
  std::size_t resolution_ = 201;
};

} // namespace bijam::app
