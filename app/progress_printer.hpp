#pragma once

#include <functional>
#include <string>

namespace bijam::app {

// Where every command's progress lines go (stderr). On a terminal a line that
// reports one finished packing (is_finished_line, sweeps/progress_lines.hpp) redraws a
// single status line, cut to the
// terminal's width so it never wraps; other lines stay. Off a terminal (a log,
// a batch system's output file) every line stays, prefixed with its UTC time.
std::function<void(const std::string&)> progress_printer();

// `line` cut to `width` columns (bytes; bijam's progress lines are ASCII), the
// last three replaced by "..." when it is cut; unchanged for width 0.
std::string fit_to_width(const std::string& line, std::size_t width);

// "2026-12-22T03:04:05Z ": the prefix of a progress line off a terminal.
std::string utc_stamp();

} // namespace bijam::app
