#pragma once

#include "compare/convergence.hpp"
#include "figures/figure_style.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bijam {

// The first line of a convergence report.md: a later run may replace such a folder.
inline constexpr const char* convergence_report_marker = "<!-- bijam convergence report -->";

// Writes the report folder: report.md (verdicts, per-rate tables, fits, method), and
// phi_J against the rate (rate.dat, rate.gp, rate.png, .pdf or .svg: log rate axis, seed means with
// their standard deviations, the fit, the rate-zero limit where established, FIRE as a
// band of mean ± standard deviation). `folder` must have passed check_report_folder;
// it appears whole or not at all. Throws InputError if gnuplot is missing,
// std::runtime_error if it fails. `record` names the HDF5 file, for the report.
void write_convergence_report(const std::filesystem::path& folder, const std::string& record,
                              const ConvergenceStudy& study, const ConvergenceAnalysis& analysis,
                              const ConvergenceOptions& options,
                              FigureFormat format = FigureFormat::Png);

// The verdicts as an aligned table for the terminal: per transition and regime, DEM at
// the slowest rate, the rate-zero limit (or "no limit"), FIRE, DEM - FIRE and the verdict.
std::vector<std::string> convergence_table(const ConvergenceAnalysis& analysis);

} // namespace bijam
