#pragma once

#include "compare/diagram_analysis.hpp"

#include <map>
#include <string>
#include <vector>

// The diagram's figures (the paper's Figs. 1a-c, 2, S3, S4): their data files,
// gnuplot scripts and captions. diagram_report.cpp writes and renders them.
namespace bijam::diagram {

struct DiagramFigure {
  std::string script, png, title, caption;
};

// In the order report.md shows them.
// `backbone`: what the runs' n_L and n_S count (DiagramInput::backbone), for labels.
std::vector<DiagramFigure> figures(const std::string& backbone);

// File name -> text of every .dat and .gp file the figures' scripts read.
std::map<std::string, std::string> figure_files(const DiagramInput& input,
                                                const DiagramAnalysis& a);

} // namespace bijam::diagram
