#include "stats/diagram_surface.hpp"

#include "packing/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gsl/gsl_interp2d.h>

namespace bijam {

const char* interpolation_name(Interpolation kind) {
  return kind == Interpolation::Bicubic ? "bicubic" : "bilinear";
}

FilledGrid fill_missing(const GridValues& values) {
  const std::size_t nx = values.x.size(), ny = values.y.size();
  if (values.z.size() != nx * ny)
    throw InputError("a grid's values do not match its axes");
  FilledGrid out{values, {}};
  double sum = 0.0;
  std::size_t known = 0;
  for (std::size_t k = 0; k < values.z.size(); ++k) {
    if (std::isfinite(values.z[k])) {
      sum += values.z[k];
      ++known;
    } else {
      out.filled.push_back(k);
    }
  }
  if (known == 0)
    throw InputError("no grid point has a value to interpolate");
  if (out.filled.empty())
    return out;
  for (std::size_t k : out.filled)
    out.grid.z[k] = sum / static_cast<double>(known);

  // Gauss-Seidel on the few missing nodes; a diagram's grid is small, so plain
  // iteration converges in well under a second even for a large hole.
  GridValues& g = out.grid;
  for (int sweep = 0; sweep < 200000; ++sweep) {
    double change = 0.0;
    for (std::size_t k : out.filled) {
      const std::size_t i = k / ny, j = k % ny;
      double s = 0.0;
      int n = 0;
      auto add = [&](std::size_t a, std::size_t b) {
        s += g.at(a, b);
        ++n;
      };
      if (i > 0)
        add(i - 1, j);
      if (i + 1 < nx)
        add(i + 1, j);
      if (j > 0)
        add(i, j - 1);
      if (j + 1 < ny)
        add(i, j + 1);
      if (n == 0)
        continue;
      const double v = s / n;
      change = std::max(change, std::abs(v - g.z[k]));
      g.z[k] = v;
    }
    if (change <= 1e-15 * std::max(1.0, std::abs(sum / static_cast<double>(known))))
      break;
  }
  return out;
}

struct Surface::Gsl {
  gsl_interp2d* interp = nullptr;
  ~Gsl() {
    if (interp)
      gsl_interp2d_free(interp);
  }
};

Surface::Surface(const GridValues& values, Interpolation wanted)
    : values_(values), kind_(wanted), gsl_(std::make_unique<Gsl>()) {
  const std::size_t nx = values_.x.size(), ny = values_.y.size();
  if (nx < 2 || ny < 2)
    throw InputError(fmt::format("an interpolated surface needs at least 2 grid values along "
                                 "each axis; this grid has {} x {}",
                                 nx, ny));
  if (values_.z.size() != nx * ny)
    throw InputError("a grid's values do not match its axes");
  for (const auto* axis : {&values_.x, &values_.y})
    for (std::size_t k = 1; k < axis->size(); ++k)
      if (!((*axis)[k] > (*axis)[k - 1]))
        throw InputError("an interpolation grid's axis must be strictly increasing");
  for (double v : values_.z)
    if (!std::isfinite(v))
      throw InputError("an interpolation grid has a node without a value; fill it first");

  const gsl_interp2d_type* type = gsl_interp2d_bicubic;
  if (kind_ == Interpolation::Bicubic &&
      (nx < gsl_interp2d_type_min_size(type) || ny < gsl_interp2d_type_min_size(type))) {
    fallback_ = fmt::format("bicubic interpolation needs at least {} grid values along each "
                            "axis and this grid has {} x {}, so the surface is bilinear",
                            gsl_interp2d_type_min_size(type), nx, ny);
    kind_ = Interpolation::Bilinear;
  }
  if (kind_ == Interpolation::Bilinear)
    type = gsl_interp2d_bilinear;

  za_.resize(nx * ny);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      za_[j * nx + i] = values_.at(i, j);
  gsl_->interp = gsl_interp2d_alloc(type, nx, ny);
  if (!gsl_->interp)
    throw std::bad_alloc();
  gsl_interp2d_init(gsl_->interp, values_.x.data(), values_.y.data(), za_.data(), nx, ny);
}

Surface::~Surface() = default;
Surface::Surface(Surface&&) noexcept = default;
Surface& Surface::operator=(Surface&&) noexcept = default;

double Surface::operator()(double x, double y) const {
  x = std::clamp(x, x_min(), x_max());
  y = std::clamp(y, y_min(), y_max());
  // No accelerators: they hold search state, and a surface is read from several places.
  return gsl_interp2d_eval(gsl_->interp, values_.x.data(), values_.y.data(), za_.data(), x, y,
                           nullptr, nullptr);
}

GridValues sample(const Surface& s, std::size_t nx, std::size_t ny) {
  nx = std::max<std::size_t>(nx, 2);
  ny = std::max<std::size_t>(ny, 2);
  GridValues out;
  for (std::size_t i = 0; i < nx; ++i)
    out.x.push_back(s.x_min() +
                    (s.x_max() - s.x_min()) * static_cast<double>(i) / static_cast<double>(nx - 1));
  for (std::size_t j = 0; j < ny; ++j)
    out.y.push_back(s.y_min() +
                    (s.y_max() - s.y_min()) * static_cast<double>(j) / static_cast<double>(ny - 1));
  out.x.back() = s.x_max();
  out.y.back() = s.y_max();
  out.z.resize(nx * ny);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      out.at(i, j) = s(out.x[i], out.y[j]);
  return out;
}

} // namespace bijam
