#pragma once

#include "diagram/diagram_input.hpp"
#include "stats/diagram_surface.hpp"

#include <string>
#include <vector>

// What the diagram report computes from the grid averages before anything is
// written: the interpolated surfaces, slices, emerging point, extrema and the
// Furnas reference. Shared by the figures (diagram_figures.cpp) and report.md
// (diagram_report.cpp); only those include it.
namespace bijam::diagram {

struct DiagramAnalysis {
  DiagramGrid grid;
  Interpolation interpolation = Interpolation::Bicubic;
  std::string fallback;
  std::vector<std::size_t> filled_phi; // nodes with no phi_J1, filled for the surface
  std::vector<std::size_t> filled_fractions;
  GridValues phi, n_l1, n_s1, dn_s;        // on the fine lattice, in grid coordinates
  std::vector<std::vector<double>> slices; // per delta: phi_J1 along the composition axis
  std::vector<double> slice_c;
  EmergingPoint emerging;
  std::vector<char> in_region; // per lattice point
  std::vector<Extremum> minima;
  std::vector<std::vector<Extremum>> minima_per_delta;
  Extremum maximum;
  MonodisperseReference mono;
  double phi_mono = 0.0;
  bool phi_mono_given = false;
  double furnas_xs = 0.0;
  // The plotted rectangle in (X_S, delta) and phi_J's range over data and surface.
  double xs_lo = 0, xs_hi = 1, delta_lo = 0, delta_hi = 1, phi_lo = 0, phi_hi = 1;
  double surf_lo = 0, surf_hi = 1; // the interpolated phi_J1 alone: the maps' colour range
};

DiagramAnalysis analyse(const DiagramInput& in, const DiagramOptions& opt);

double mean_or_nan(const PointAverage::Stat& s);
// n_S2 - n_S1 over all finished runs of a point, 0 for those with one transition
// (they have no residual); NaN where no run finished.
double residual_dn_s(const PointAverage& p);
double std_or_nan(const PointAverage::Stat& s);
// N_S / N_L at (X_S, delta) of disks (2) or spheres (3); NaN at X_S = 1.
double ns_over_nl(double xs, double delta, int dimension = 2);

} // namespace bijam::diagram
