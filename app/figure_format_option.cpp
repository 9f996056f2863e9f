#include "app/figure_format_option.hpp"

namespace bijam::app {

CLI::Option* add_figure_format_option(CLI::App& command, std::string& format) {
  return command
      .add_option("--format", format,
                  "the figures' format: " + figure_format_names.names_text() +
                      " (the file names take its extension)")
      ->capture_default_str();
}

FigureFormat figure_format_option(const std::string& format) {
  return figure_format_names.parse(format, "--format");
}

} // namespace bijam::app
