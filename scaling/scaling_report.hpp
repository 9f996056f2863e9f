#pragma once

#include "figures/figure_style.hpp"
#include "scaling/scaling.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bijam {

// The first line of a scaling report.md: a later run may replace such a folder.
inline constexpr const char* scaling_report_marker = "<!-- bijam scaling report -->";

// Writes the report folder: report.md (phi_J per N and protocol, the N -> infinity
// fits with nu free and fixed, the exponents above each transition, method) and the
// figures in `format` (the names below with its extension), each with its .dat and
// .gp: size.png (phi_J against N^(-1/(2 nu)) with
// both fits), response_J1.png (P and Z_backbone - Z_iso against phi - phi_J, log-log,
// with the mean fitted slopes) and, where a second transition was found,
// response_J2.png (the whole packing's and the small disks' excess over J2).
// `folder` must have passed check_report_folder; it appears whole or not at all.
void write_scaling_report(const std::filesystem::path& folder, const std::string& record,
                          const ScalingStudy& study, const std::vector<ScalingRun>& runs,
                          const ScalingAnalysis& analysis, const ScalingOptions& options,
                          FigureFormat format = FigureFormat::Png);

// The results as aligned lines for the terminal.
std::vector<std::string> scaling_table(const ScalingAnalysis& analysis,
                                       const ScalingOptions& options);

} // namespace bijam
