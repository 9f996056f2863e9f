#pragma once

#include "compare/crosscheck.hpp"
#include "compare/equivalence.hpp"
#include "figures/figure_style.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace bijam {

// The first line of an equivalence report.md: a later run may replace such a folder.
inline constexpr const char* equivalence_report_marker = "<!-- bijam equivalence report -->";

struct EquivalenceSources {
  const CrosscheckSide* fire = nullptr;
  const CrosscheckSide* overdamped = nullptr;
  const CrosscheckSide* paper = nullptr; // may be null
};

// report.md (sources, the overall verdicts, a row per grid point with both
// differences and the transition counts, the points that disagree with their likely
// cause, the method), maps.dat and maps.gp / maps.png, .pdf or .svg (`format`; DEM -
// FIRE of phi_J1 over (X_S, delta) for each regime, count disagreements circled).
// `folder` must have passed check_report_folder; it appears whole or not at all.
void write_equivalence_report(const std::filesystem::path& folder, const EquivalenceSources& s,
                              const Equivalence& e, FigureFormat format = FigureFormat::Png);

// A few lines for the terminal.
std::vector<std::string> equivalence_summary(const Equivalence& e);

} // namespace bijam
