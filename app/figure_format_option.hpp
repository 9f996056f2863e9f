#pragma once

#include "figures/figure_style.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::app {

// --format png|pdf|svg, the one option of every command that draws; `format` holds
// its text, "png" unless given.
CLI::Option* add_figure_format_option(CLI::App& command, std::string& format);

// The format --format names. Throws InputError, one line naming the allowed values,
// for any other text: a command calls it before any work.
FigureFormat figure_format_option(const std::string& format);

} // namespace bijam::app
