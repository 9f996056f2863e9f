#pragma once

#include "stats/diagram_surface.hpp"
#include "sweeps/table_average.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bijam {

// The composition a grid was laid out in: X_S (area fraction, volume for spheres) or f_n
// (number fraction).
enum class CompositionAxis { Xs, Fn };

// A sweep's grid averages on their (delta, composition) nodes. Node (i, j) is
// (delta[i], composition[j]); node[i * composition.size() + j] indexes points, -1 where
// the grid has no such point.
struct DiagramGrid {
  CompositionAxis axis = CompositionAxis::Xs;
  int dimension = 2; // 3 for spheres: X_S and f_n then convert through delta^3
  std::vector<double> delta, composition;
  std::vector<PointAverage> points;
  std::vector<long> node;

  const PointAverage* at(std::size_t i, std::size_t j) const;
  std::size_t size() const { return delta.size() * composition.size(); }
  // The two composition conventions at a grid coordinate (delta, c).
  double xs(double delta_value, double c) const;
  double fn(double delta_value, double c) const;
};

// Arranges grid averages (one backend, contact law and N) on the rectangle spanned by
// their distinct size ratios and compositions; values equal to 1e-9 are one value.
// The failed runs of a grid point, which carry no contact law and so average into a
// group of their own, are merged into its finished ones. Throws InputError for mixed
// backends, laws or N, a point given twice, or fewer than two size ratios or compositions.
DiagramGrid arrange_grid(std::vector<PointAverage> points, CompositionAxis axis, int dimension = 2);

// The axis a sweep's grid was laid out in, from its points alone (for a grid file that
// cannot be read back): the requested composition of a finished point matches its
// realised X_S or its realised f_n, whichever is closer over all points.
CompositionAxis infer_axis(const std::vector<PointAverage>& points);

// One quantity on the grid's nodes, NaN where a node is absent or the quantity is.
GridValues node_values(const DiagramGrid& g, const std::function<double(const PointAverage&)>& f);

// Whether most of a point's finished realisations found two transitions.
bool majority_two(const PointAverage& p);

// Where the second-transition region ends. The region is the largest connected
// (edge-sharing) set of nodes with two transitions in a majority of realisations, so an
// isolated node that found two transitions by chance neither defines nor extends it;
// such nodes are listed as outliers. delta* and X_S* are the largest size ratio and
// composition in the region; the boundary lies between them and the next grid value
// up, hence the uncertainty of half that spacing. A region that reaches the grid's last
// value along an axis gives only a lower bound there (at_edge).
struct EmergingPoint {
  bool found = false;
  double delta = 0.0, delta_error = 0.0;
  double xs = 0.0, xs_error = 0.0;
  double fn = 0.0, fn_error = 0.0;
  bool delta_at_edge = false, xs_at_edge = false;
  std::vector<std::size_t> region;   // flat node indices i * nc + j
  std::vector<std::size_t> outliers; // majority-two nodes outside the region
  std::vector<double> boundary_xs;   // per delta: largest X_S in the region, NaN if none
};
EmergingPoint find_emerging_point(const DiagramGrid& g);

// For each point of a lattice over the grid's rectangle (x = delta, y = composition),
// whether it belongs to the region: the nearest node along each axis is in it.
std::vector<char> region_mask(const DiagramGrid& g, const std::vector<std::size_t>& region,
                              const GridValues& lattice);

enum class ExtremumPlace { Interior, GridEdge, RegionEdge };
const char* extremum_place_name(ExtremumPlace p);

struct Extremum {
  std::size_t i = 0, j = 0; // lattice indices
  double x = 0.0, y = 0.0, value = 0.0;
  ExtremumPlace place = ExtremumPlace::Interior;
};

// Local minima of a sampled surface: points no higher than any of their eight
// neighbours, over the points not excluded (excluded may be empty). A minimum with a
// neighbour outside the lattice is on the grid's edge, one with an excluded neighbour on
// the region's edge: constrained minima, not stationary points. Minima closer than
// `merge` lattice steps (a flat valley floor) are one, the lowest; sorted by value.
std::vector<Extremum> local_minima(const GridValues& lattice, const std::vector<char>& excluded,
                                   std::size_t merge = 3);

// The highest point of a sampled surface (excluded may be empty).
Extremum global_maximum(const GridValues& lattice, const std::vector<char>& excluded = {});

// Local minima of the surface along y at fixed x, on `samples` points (ends included,
// marked GridEdge), sorted by y.
std::vector<Extremum> minima_along_y(const Surface& s, double x, std::size_t samples = 401);

// Furnas' limits for delta -> 0: large particles alone jam, the small ones filling their
// voids (phi_mono / (1 - X_S)), and small ones jam around a few large ones
// (phi_mono / (phi_mono + (1 - phi_mono) X_S)). They cross at X_S* = (1 - phi_mono) /
// (2 - phi_mono). In X_S, the small particles' share of the particles' area (2D) or volume
// (3D), the model holds in either dimension: only phi_mono, that of disks or of spheres,
// carries the dimension (Furnas' own model was of spheres).
double furnas_large_limit(double xs, double phi_mono);
double furnas_small_limit(double xs, double phi_mono);
double furnas_crossing(double phi_mono);

// phi_J of a monodisperse packing from the data: the mean phi_J1 of the points with
// X_S = 0 or X_S = 1 (one species only) where the grid has them, otherwise of every
// point at the size ratio closest to 1.
struct MonodisperseReference {
  double phi = 0.0, std = 0.0;
  std::size_t points = 0;
  std::string source;
};
// Throws InputError when no point has a phi_J1.
MonodisperseReference monodisperse_phi(const DiagramGrid& g);

} // namespace bijam
