#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace bijam {

enum class Interpolation { Bicubic, Bilinear };
const char* interpolation_name(Interpolation kind);

// Values on a rectangular grid: node (i, j) is (x[i], y[j]) and holds z[i * y.size() + j].
// NaN marks a node without a value.
struct GridValues {
  std::vector<double> x, y;
  std::vector<double> z;

  double& at(std::size_t i, std::size_t j) { return z[i * y.size() + j]; }
  double at(std::size_t i, std::size_t j) const { return z[i * y.size() + j]; }
};

// The nodes that had no value, and the grid with them filled in.
struct FilledGrid {
  GridValues grid;
  std::vector<std::size_t> filled; // flat indices i * ny + j
};

// Fills each NaN node with the discrete harmonic interpolant of the known nodes (the
// solution of Laplace's equation with the known values held fixed and zero normal
// derivative at the grid's edge): each filled node is the mean of its neighbours, so
// filling never creates a minimum or maximum among the nodes that the diagram would then
// report as a finding. Throws InputError when no node has a value.
FilledGrid fill_missing(const GridValues& values);

// A cubic (GSL's gsl_interp2d_bicubic) or bilinear interpolant of a complete grid.
// Bicubic needs at least four nodes along each axis; with fewer the surface falls back
// to bilinear and says why in fallback_reason().
class Surface {
public:
  // Throws InputError for fewer than two nodes along an axis, an axis that is not
  // strictly increasing, or a node that is not finite (fill them first).
  explicit Surface(const GridValues& values, Interpolation wanted = Interpolation::Bicubic);
  ~Surface();
  Surface(Surface&&) noexcept;
  Surface& operator=(Surface&&) noexcept;
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  // The interpolant at (x, y), clamped to the grid's rectangle: GSL aborts the
  // program outside it rather than returning an error.
  double operator()(double x, double y) const;

  Interpolation interpolation() const { return kind_; }
  const std::string& fallback_reason() const { return fallback_; }
  const GridValues& nodes() const { return values_; }
  double x_min() const { return values_.x.front(); }
  double x_max() const { return values_.x.back(); }
  double y_min() const { return values_.y.front(); }
  double y_max() const { return values_.y.back(); }

private:
  struct Gsl;
  GridValues values_;
  std::vector<double> za_; // GSL's layout: za[j * nx + i]
  Interpolation kind_;
  std::string fallback_;
  std::unique_ptr<Gsl> gsl_;
};

// The surface evaluated on an nx x ny lattice spanning its rectangle, endpoints included.
GridValues sample(const Surface& s, std::size_t nx, std::size_t ny);

} // namespace bijam
