#pragma once

#include "app/command.hpp"
#include "app/output_flags.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace bijam::app {

// `bijam sweep GRID -o OUT [--jobs J] [--threads T] [--resume] [--shard K/N] [--no-traces]`
class SweepCommand : public Command {
public:
  explicit SweepCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string grid_, output_, shard_;
  CLI::Option* shard_opt_ = nullptr;
  std::size_t jobs_ = 0;    // 0: not given
  std::size_t threads_ = 1; // inside each packing (RunSpec::threads)
  bool resume_ = false, no_traces_ = false, quiet_ = false, force_ = false, json_ = false;
};

// `bijam merge OUT IN...`
class MergeCommand : public Command {
public:
  explicit MergeCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string output_;
  std::vector<std::string> inputs_;
  bool force_ = false;
  OutputFlags output_flags_;
};

// `bijam table FILE [--csv | --json] [--average]`
class TableCommand : public Command {
public:
  explicit TableCommand(CLI::App& parent);
  CLI::App* command() const override { return command_; }
  int execute() const override;

private:
  CLI::App* command_;
  std::string input_;
  bool csv_ = false, json_ = false, average_ = false;
};

} // namespace bijam::app
