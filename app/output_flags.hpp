#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace bijam::app {

// --json and --quiet, with the help texts every command shares.
struct OutputFlags {
  bool json = false;  // one JSON object on stdout instead of the text
  bool quiet = false; // nothing on stdout (errors still on stderr)
};
// Adds both flags to `command`; they exclude each other (CLI11 refuses both at once).
void add_output_flags(CLI::App& command, OutputFlags& flags);

// What a command prints when it is done: `text` (lines ending in '\n'), or `json`
// as one line, or nothing, as the flags say.
void print_result(const OutputFlags& flags, const std::string& text,
                  const nlohmann::ordered_json& json);

} // namespace bijam::app
