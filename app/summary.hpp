#pragma once

#include "backbone/run_result.hpp"

#include <string>

namespace bijam::app {

// A few readable lines for a person: composition, transitions, work, convergence,
// output. Ends with a newline.
std::string human_summary(const RunResult& result, const std::string& output);

// One JSON object on one line: the keys of run_summary() plus "output" (the file
// written, or null). Numbers are exact (shortest round-trip form), never NaN.
std::string json_summary(const RunResult& result, const std::string& output);

} // namespace bijam::app
