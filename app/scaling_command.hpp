#pragma once

#include "app/command.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace bijam::app {

// `bijam scaling --delta D (--xs X | --fn F) --sizes 256,512,... --seeds 1-5
//  [--protocols quench,decompress] [--above-points K] -o OUT.h5 [--report DIR]
//  [--format png|pdf|svg] [--jobs J] [--resume] [--json] [any other `bijam run` option]`: FIRE runs
//  over N,
// seeds and protocols with fresh minimisations above each transition; phi_J(N) and its
// N -> infinity fits, the exponents above each transition, OUT.h5 and a report folder.
class ScalingCommand : public Command {
public:
  explicit ScalingCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  // Exit status 0, or 3 when some run failed or did not converge (said in the output).
  int execute() const override;

private:
  CLI::App* command_;
  std::string sizes_ = "256,512,1024,2048";
  std::string seeds_ = "1-5";
  std::string protocols_ = "quench,decompress";
  std::size_t above_points_ = 16;
  double nu_ = 0.71;
  std::size_t exponent_min_n_ = 1000;
  double z_fit_min_ = 1e-4;
  std::string output_, report_, format_ = "png";
  std::size_t jobs_ = 0;    // 0: not given
  std::size_t threads_ = 1; // inside each run (RunSpec::threads)
  bool force_ = false;
  bool resume_ = false, json_ = false, quiet_ = false;
};

} // namespace bijam::app
