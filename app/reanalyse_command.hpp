#pragma once

#include "app/command.hpp"

#include "backbone/reanalysis.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam reanalyse IN.h5 -o OUT.h5 [--backbone ...] [--ns-fraction ...]
// [--ns-threshold ...] [--min-gap ...] [--min-rise ...] [--ns1-window ...] [--json]`:
// the transitions of a run or a sweep located again on its stored states under
// other definitions, without re-simulating.
class ReanalyseCommand : public Command {
public:
  explicit ReanalyseCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  int reanalyse_convergence(const ReanalysisChoice& choice) const;
  CLI::App* command_;
  std::string input_, output_, backbone_, ns_fraction_;
  double ns_threshold_ = 0, min_gap_ = 0, min_rise_ = 0, ns1_window_ = 0, min_nl_ = 0;
  CLI::Option *ns_threshold_opt_ = nullptr, *min_gap_opt_ = nullptr, *min_rise_opt_ = nullptr,
              *ns1_window_opt_ = nullptr, *min_nl_opt_ = nullptr;
  bool json_ = false, force_ = false, quiet_ = false;
};

} // namespace bijam::app
