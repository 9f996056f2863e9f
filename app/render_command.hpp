#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// `bijam render RUN.h5 [--state J1|J2 | --fractions] [--format png|pdf|svg] -o PICTURE`
class RenderCommand : public Command {
public:
  explicit RenderCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  CLI::Option* state_opt_ = nullptr;
  CLI::Option* normalisation_opt_ = nullptr;
  std::string input_, state_ = "J1", output_, normalisation_, title_, format_ = "png";
  CLI::Option* format_opt_ = nullptr;
  bool fractions_ = false, force_ = false;
  OutputFlags output_flags_;
  std::size_t task_ = 0;
  CLI::Option* task_opt_ = nullptr;
};

} // namespace bijam::app
