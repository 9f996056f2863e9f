#pragma once

#include "compare/crosscheck.hpp"
#include "figures/figure_style.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bijam {

// The first line of a crosscheck report.md: a later run may replace such a folder.
inline constexpr const char* crosscheck_report_marker = "<!-- bijam crosscheck report -->";

// Writes the report folder: report.md (sources, summary, the table worst first, method),
// crosscheck.dat (one block per size ratio) and delta_phi.gp / delta_phi.png, .pdf or
// .svg (`format`; A - B of phi_J1, and of phi_J2 where both have it, against X_S,
// coloured by delta, with count mismatches circled). `folder` must have passed
// check_report_folder; it appears whole or not at all. Throws InputError if gnuplot is
// missing, std::runtime_error if it fails.
void write_crosscheck_report(const std::filesystem::path& folder, const CrosscheckSide& a,
                             const CrosscheckSide& b, const Crosscheck& c,
                             FigureFormat format = FigureFormat::Png);

// A few lines for the terminal: the summary and the worst `worst` points.
std::vector<std::string> crosscheck_summary(const CrosscheckSide& a, const CrosscheckSide& b,
                                            const Crosscheck& c, std::size_t worst = 5);

} // namespace bijam
