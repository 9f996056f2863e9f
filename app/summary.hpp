#pragma once

#include "backbone/run_result.hpp"
#include "io/run_record.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace bijam::app {

// A few readable lines for a person: composition, transitions, work, convergence,
// output. Ends with a newline.
std::string human_summary(const RunResult& result, const std::string& output);

// One JSON object on one line: the keys of run_summary() plus "output" (the file
// written, or null), then the keys of `extra` (bijam run's "threads"). Numbers are exact
// (shortest round-trip form), never NaN.
std::string json_summary(const RunResult& result, const std::string& output,
                         const nlohmann::ordered_json& extra = nlohmann::ordered_json::object());

// Adds each key of a summary to `j` (null where it has no value): the one mapping of
// summary values to JSON behind every command's --json.
void add_summary_values(nlohmann::ordered_json& j, const Summary& summary);

} // namespace bijam::app
