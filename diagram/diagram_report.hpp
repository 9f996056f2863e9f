#pragma once

#include "diagram/diagram_input.hpp"
#include "diagram/paper_claims.hpp"

#include <string>
#include <vector>

namespace bijam {

// The figures and the numbers, for the caller to tell the user.
struct DiagramSummary {
  std::string folder;
  std::vector<std::string> figures; // the pictures' file names inside the folder
  std::string interpolation;        // "bicubic" or "bilinear"
  EmergingPoint emerging;
  std::vector<std::string> lines; // one-line findings for the terminal
  std::vector<ClaimCheck> claims; // the paper's claims on this diagram
  // The verdicts that differ under the sensitivity table's other definitions, and the
  // definitions they were checked under.
  std::vector<ClaimChange> claim_changes;
  std::vector<std::string> other_definitions;
};

// Writes OUTPUT/ with report.md, the data files (.dat), the gnuplot scripts (.gp) and
// the pictures they render (options.format). Everything is built in a hidden sibling folder and
// renamed into place only when every figure rendered, so a failure leaves no report (and an earlier
// report at OUTPUT intact). OUTPUT may be a previous diagram report, which is replaced,
// or absent; anything else there is refused. Throws InputError for a grid a diagram
// cannot be drawn from, a --phi-mono outside (0, 1), or gnuplot missing or failing.
DiagramSummary write_diagram_report(const DiagramInput& input, const DiagramOptions& options);

} // namespace bijam
