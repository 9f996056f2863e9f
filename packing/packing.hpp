#pragma once

#include "packing/composition.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bijam {

enum class Species : std::uint8_t { Large = 0, Small = 1 };

// A periodic square box of side `box` holding disks. Positions are stored
// interleaved (x0, y0, x1, y1, ...) and need not be wrapped into the box:
// every distance is taken with the minimum-image convention.
struct Packing {
  double box = 1.0;
  std::vector<double> pos;
  std::vector<double> radius;
  std::vector<Species> species;

  std::size_t size() const { return radius.size(); }
  double disk_area() const;
  double phi() const;
  // Affine compression or decompression: rescales the box and every position.
  void set_phi(double phi);
  void wrap();
};

double box_for_phi(double disk_area, double phi);

// Rounds by truncation rather than nearbyint, which without SSE4.1 is a library
// call and was a tenth of the force loop's time. Truncating to 32 bits (cvttpd2dq)
// lets SSE2 and AVX2 do it for two or four pairs at once; packed 64-bit conversions
// need AVX-512. Exact while |d| < 2^31 boxes, which no separation comes near.
inline double minimum_image(double d, double box, double inv_box) {
  const double s = d * inv_box;
  return d - box * static_cast<double>(static_cast<std::int32_t>(s + (s >= 0.0 ? 0.5 : -0.5)));
}

// Disks of each species laid out in a box of packing fraction phi, without positions.
Packing empty_packing(const Composition& c, double phi);

} // namespace bijam
