#pragma once

#include "compare/definition_sensitivity.hpp"
#include "compare/diagram_features.hpp"
#include "compare/figure_style.hpp"
#include "compare/paper_claims.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/table_average.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bijam {

// What the diagram is drawn from: a sweep file, already read and averaged over
// realisations (the caller reads it, so this layer needs nothing but plain data).
struct DiagramInput {
  std::string source; // the (first) sweep file's path, as given
  SweepHeader header; // grid text, hash, backend, shard
  // Further sweep files whose runs were pooled with the first's, with their headers.
  std::vector<std::pair<std::string, SweepHeader>> more_sources;
  std::string sweep_version; // the bijam version that wrote the sweep
  CompositionAxis axis = CompositionAxis::Xs;
  std::size_t rows = 0; // runs in the table, failed ones included
  std::vector<PointAverage> points;
  // What the runs' n_L and n_S count: the grid's [options] backbone rule.
  std::string backbone = "rigid cluster (pruned backbone)";
  // The second-transition region under each definition (empty: the sweep stores no runs).
  std::vector<DefinitionOutcome> sensitivity;
};

struct DiagramOptions {
  std::string output;              // the report's folder
  std::optional<double> phi_mono;  // Furnas' phi_J of one species; from the data if absent
  std::string gnuplot = "gnuplot"; // the program that renders the figures
  std::size_t resolution = 201;    // lattice points per axis of the interpolated surface
  FigureFormat format = FigureFormat::Png;
  bool force = false; // replace a report folder of another kind (never foreign files)
};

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
