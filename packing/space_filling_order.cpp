#include "packing/space_filling_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace bijam {

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  const std::uint32_t n = std::uint32_t{1} << bits;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    // Rotate the quadrant so that the curve inside it starts and ends where the
    // curve of the whole square does.
    if (ry == 0) {
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

std::vector<std::uint32_t> hilbert_order(const Packing& p) {
  // 2^16 cells a side: far finer than a disk at any N bijam allows, so the order
  // within one cell (ties) does not matter for locality.
  constexpr int bits = 16;
  const double cells = static_cast<double>(std::uint32_t{1} << bits);
  const std::size_t n = p.size();
  std::vector<std::uint64_t> key(n);
  auto cell = [&](double x) {
    const double u = (x - p.box * std::floor(x / p.box)) / p.box;
    return static_cast<std::uint32_t>(std::clamp(u * cells, 0.0, cells - 1.0));
  };
  for (std::size_t i = 0; i < n; ++i)
    key[i] = hilbert_index(cell(p.pos[2 * i]), cell(p.pos[2 * i + 1]), bits);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

void relabel_disks(Packing& p, const std::vector<std::uint32_t>& order) {
  const Packing old = p;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t i = order[k];
    p.pos[2 * k] = old.pos[2 * i];
    p.pos[2 * k + 1] = old.pos[2 * i + 1];
    p.radius[k] = old.radius[i];
    p.species[k] = old.species[i];
  }
}

} // namespace bijam
