#include "packing/packing.hpp"

#include <cmath>
#include <numbers>

namespace bijam {

double Packing::disk_area() const {
  double a = 0.0;
  for (double r : radius)
    a += r * r;
  return std::numbers::pi * a;
}

double Packing::phi() const {
  return disk_area() / (box * box);
}

double box_for_phi(double disk_area, double phi) {
  return std::sqrt(disk_area / phi);
}

void Packing::set_phi(double phi) {
  const double new_box = box_for_phi(disk_area(), phi);
  const double scale = new_box / box;
  for (double& x : pos)
    x *= scale;
  box = new_box;
}

void Packing::wrap() {
  for (double& x : pos)
    x -= box * std::floor(x / box);
}

Packing empty_packing(const Composition& c, double phi) {
  Packing p;
  const std::size_t n = c.total();
  p.radius.reserve(n);
  p.species.reserve(n);
  for (std::size_t i = 0; i < c.n_large; ++i) {
    p.radius.push_back(c.radius_large());
    p.species.push_back(Species::Large);
  }
  for (std::size_t i = 0; i < c.n_small; ++i) {
    p.radius.push_back(c.radius_small());
    p.species.push_back(Species::Small);
  }
  p.pos.assign(2 * n, 0.0);
  p.box = box_for_phi(p.disk_area(), phi);
  return p;
}

} // namespace bijam
