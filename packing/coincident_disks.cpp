#include "packing/coincident_disks.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace bijam {

std::optional<std::pair<std::size_t, std::size_t>> coincident_disks(const Packing& p,
                                                                    double distance) {
  const std::size_t n = p.size();
  if (n < 2 || !(distance > 0.0) || !(p.box > 0.0))
    return std::nullopt;
  const double inv_box = 1.0 / p.box;
  const auto cells = static_cast<std::int64_t>(std::max(1.0, std::floor(p.box / distance)));
  const double cell = p.box / static_cast<double>(cells);
  auto index = [&](double x) {
    const double w = x - p.box * std::floor(x * inv_box);
    return std::min(cells - 1, static_cast<std::int64_t>(w / cell));
  };
  auto key = [&](std::int64_t cx, std::int64_t cy) {
    cx = ((cx % cells) + cells) % cells;
    cy = ((cy % cells) + cells) % cells;
    return static_cast<std::uint64_t>(cx) * static_cast<std::uint64_t>(cells) +
           static_cast<std::uint64_t>(cy);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  grid.reserve(n);
  const double d2 = distance * distance;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = index(p.pos[2 * i]), cy = index(p.pos[2 * i + 1]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end())
          continue;
        for (std::size_t j : it->second) {
          const double rx = minimum_image(p.pos[2 * i] - p.pos[2 * j], p.box, inv_box);
          const double ry = minimum_image(p.pos[2 * i + 1] - p.pos[2 * j + 1], p.box, inv_box);
          if (rx * rx + ry * ry <= d2)
            return std::make_pair(j, i);
        }
      }
    grid[key(cx, cy)].push_back(i);
  }
  return std::nullopt;
}

} // namespace bijam
