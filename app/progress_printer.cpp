#include "app/progress_printer.hpp"

#include "sweeps/progress_lines.hpp"

#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>
#include <sys/ioctl.h>
#include <unistd.h>

namespace bijam::app {

namespace {

// The terminal's width, or COLUMNS, or 80 when neither says.
std::size_t terminal_width() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0)
    return w.ws_col;
  if (const char* c = std::getenv("COLUMNS")) {
    const long n = std::strtol(c, nullptr, 10);
    if (n > 0 && n < 10000)
      return static_cast<std::size_t>(n);
  }
  return 80;
}

} // namespace

std::string fit_to_width(const std::string& line, std::size_t width) {
  if (width == 0 || line.size() <= width)
    return line;
  if (width <= 3)
    return line.substr(0, width);
  return line.substr(0, width - 3) + "...";
}

std::string utc_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  ::gmtime_r(&now, &t);
  char buf[32];
  const std::size_t n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ ", &t);
  return std::string(buf, n);
}

std::function<void(const std::string&)> progress_printer() {
  if (!::isatty(STDERR_FILENO))
    return [](const std::string& line) { std::cerr << utc_stamp() << line << std::endl; };
  auto open = std::make_shared<bool>(false);
  return [open](const std::string& line) {
    if (is_finished_line(line)) {
      // One column short of the width: a full line would wrap on some terminals.
      const std::size_t width = terminal_width();
      std::cerr << "\r\033[K" << fit_to_width(line, width > 1 ? width - 1 : width) << std::flush;
      *open = true;
      return;
    }
    std::cerr << (*open ? "\n" : "") << line << std::endl;
    *open = false;
  };
}

} // namespace bijam::app
