#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace bijam::app {

// For arguments `command` did not expect: one line naming the first unknown option
// as typed (not CLI11's reversed list of leftovers) and the closest option the
// command has; empty if every option-like argument is known (a stray value).
std::string unknown_option_message(const CLI::App& command, const std::vector<std::string>& args,
                                   const std::string& command_name);

} // namespace bijam::app
