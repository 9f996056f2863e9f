#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam compare A B -o REPORT/ [--format png|pdf|svg]`: two sweep or run files (one per backend,
// say) at the grid points they share: phi_J1 and phi_J2 differences and transition counts.
class CompareCommand : public Command {
public:
  explicit CompareCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string a_, b_, output_, format_ = "png";
  std::size_t worst_ = 5;
  bool force_ = false;
  OutputFlags output_flags_;
};

} // namespace bijam::app
