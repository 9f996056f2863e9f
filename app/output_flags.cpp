#include "app/output_flags.hpp"

#include <iostream>

namespace bijam::app {

void add_output_flags(CLI::App& command, OutputFlags& flags) {
  CLI::Option* json = command.add_flag(
      "--json", flags.json, "print one JSON object on stdout (what was written) instead of text");
  CLI::Option* quiet = command.add_flag("--quiet", flags.quiet, "print nothing but errors");
  json->excludes(quiet);
}

void print_result(const OutputFlags& flags, const std::string& text,
                  const nlohmann::ordered_json& json) {
  if (flags.quiet)
    return;
  if (flags.json) {
    // A path need not be UTF-8; replace rather than fail after the work is done.
    std::cout << json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << std::endl;
    return;
  }
  std::cout << text << std::flush;
}

} // namespace bijam::app
