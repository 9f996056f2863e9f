#pragma once

#include "app/command.hpp"

#include <span>

namespace bijam::app {

// All of `bijam` but recording the command line: builds every command of `commands` under the
// top-level app (--help lists them in this order), then applies the plain-numbers rule to all
// of their options, parses argv, executes the command chosen and returns its exit status.
// Every refusal and failure is one line on stderr: 2 for bad input (an unknown command or
// option, an InputError), 1 for any other failure.
int run_command_line(int argc, const char* const* argv, std::span<const CommandFactory> commands);

} // namespace bijam::app
