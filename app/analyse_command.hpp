#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam analyse FILE [--minimise] [--json] [-o ANALYSIS.h5]`: contacts, Z, rattlers,
// the backbone under both rules, n_L and n_S, the virial pressure and Maxwell's
// count of a packing from a LAMMPS data file or dump, an extended XYZ file, or a
// stored state of a bijam run, sweep task or analysis.
class AnalyseCommand {
public:
  explicit AnalyseCommand(CLI::App& parent);
  CLI::App* command() const { return command_; }
  int execute() const;

private:
  CLI::App* command_;
  CLI::Option* task_opt_ = nullptr;
  CLI::Option* contact_opt_ = nullptr;
  CLI::Option* minimiser_opt_ = nullptr;
  std::string input_, state_, contact_ = "hertz", rule_ = "pruned", minimiser_ = "fire", output_;
  double energy_threshold_ = 1e-16;
  std::size_t task_ = 0;
  bool minimise_ = false, json_ = false, quiet_ = false, force_ = false;
};

} // namespace bijam::app
