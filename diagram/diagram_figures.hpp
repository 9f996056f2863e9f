#pragma once

#include "diagram/diagram_analysis.hpp"
#include "figures/figure_style.hpp"

#include <map>
#include <string>
#include <vector>

// The diagram's figures (the paper's Figs. 1a-c, 2, S3, S4): their data files,
// gnuplot scripts and captions. diagram_report.cpp writes and renders them.
namespace bijam::diagram {

struct DiagramFigure {
  std::string script, picture, title, caption;
};

// In the order report.md shows them, each picture named with the format's extension.
// `backbone`: what the runs' n_L and n_S count (DiagramInput::backbone), for labels; the
// captions name disks (dimension 2) or spheres (3).
std::vector<DiagramFigure> figures(const std::string& backbone, FigureFormat format,
                                   int dimension = 2);

// File name -> text of every .dat and .gp file the figures' scripts read; common.gp
// selects the terminal of `format`.
std::map<std::string, std::string> figure_files(const DiagramInput& input, const DiagramAnalysis& a,
                                                FigureFormat format);

} // namespace bijam::diagram
