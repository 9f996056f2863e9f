#pragma once

#include "io/analysis_file.hpp"

#include <string>

namespace bijam::app {

// What `bijam analyse` prints: per state, the packing, its contacts and pressure,
// and a two-column table of both backbone rules (the chosen rule first).
std::string analysis_summary_text(const AnalysisRecord& record);

} // namespace bijam::app
