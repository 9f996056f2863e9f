#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"
#include "backbone/run_request.hpp"
#include "backbone/transitions.hpp"
#include "fire/fire_backend.hpp"
#include "packing/contact_law.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam analyse FILE [--minimise] [--json] [-o ANALYSIS.h5]`: contacts, Z, rattlers,
// the backbone under both rules, n_L and n_S, the virial pressure and Maxwell's
// count of a packing from a LAMMPS data file or dump, an extended XYZ file, or a
// stored state of a bijam run, sweep task or analysis.
class AnalyseCommand : public Command {
public:
  explicit AnalyseCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  CLI::Option* task_opt_ = nullptr;
  CLI::Option* contact_opt_ = nullptr;
  CLI::Option* minimiser_opt_ = nullptr;
  // The defaults of `bijam run`: its contact law, backbone rule and minimiser.
  std::string input_, state_, contact_ = contact_law_name(RunRequest{}.contact);
  std::string rule_ = backbone_rule_names.name(NetworkOptions{}.rule);
  std::string minimiser_ = FireSettings{}.minimiser, output_;
  double energy_threshold_ = LocatorOptions{}.energy_threshold;
  std::size_t task_ = 0;
  bool minimise_ = false, force_ = false;
  OutputFlags output_flags_;
};

} // namespace bijam::app
