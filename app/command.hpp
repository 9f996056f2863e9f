#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace bijam::app {

// A `bijam` command. Its constructor adds its CLI11 subcommand, with its options and footer,
// to the parent it is given; once the command line is parsed, the one whose subcommand was
// chosen is executed. A new command is its own app/<name>_command.* with a class derived from
// this and one line in app/builtin_commands.hpp.
class Command {
public:
  virtual ~Command() = default;
  // The subcommand it added; parsed() says whether the command line chose it.
  virtual CLI::App* command() const = 0;
  // The exit status (0 done, 3 done but not converged). An InputError thrown is exit status 2
  // and any other exception 1, each reported as one line (app/command_line.cpp).
  virtual int execute() const = 0;
};

// Builds a command under `parent` (the top-level `bijam` app).
using CommandFactory = std::unique_ptr<Command> (*)(CLI::App& parent);

template <class C> std::unique_ptr<Command> make_command(CLI::App& parent) {
  return std::make_unique<C>(parent);
}

} // namespace bijam::app
