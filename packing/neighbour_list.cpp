#include "packing/neighbour_list.hpp"

#include "packing/error.hpp"
#include "packing/loop_threads.hpp"
#include "packing/magnitude_key.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fmt/format.h>

namespace bijam {

NeighbourList::NeighbourList(double skin, double near_fraction)
    : skin_(skin), near_fraction_(near_fraction) {
  if (!(skin > 0.0))
    throw InputError(fmt::format("neighbour skin = {} must be positive", skin));
  if (!(near_fraction > 0.0 && near_fraction <= 1.0))
    throw InputError(
        fmt::format("near-pair fraction of the skin = {} must be in (0, 1]", near_fraction));
}

namespace {

std::uint64_t next_list_id() {
  static std::atomic<std::uint64_t> last_id{0};
  return ++last_id;
}

// How far (in box units: positions / box) a disk may move from the reference
// positions before a pair then at least a + range apart (a = r_i + r_j <=
// max_pair_range) could be closer than a: after rescaling by s and moves of at
// most m it is at least s (a + range) - 2 L m apart. Zero or less: no move is safe.
double move_allowance(const Packing& p, double box_ref, double range, double max_pair_range) {
  const double s = p.box / box_ref;
  const double margin = s * range + std::min(0.0, (s - 1.0) * max_pair_range);
  return margin / (2.0 * p.box);
}

// At least the largest squared displacement of a disk from the reference (reduced
// positions), in box units, and above it by a millionth at most (magnitude_key):
// a max of integer keys leaves a loop without exits that the compiler vectorises.
template <int D>
double largest_squared_move_in(const Packing& p, const std::vector<double>& reduced_ref) {
  const double inv_box = 1.0 / p.box;
  const std::size_t n = p.size();
  const double* x = p.pos.data();
  const double* x0 = reduced_ref.data();
  const std::int32_t largest =
      parallel_max(n, std::int32_t{0}, [=](std::size_t begin, std::size_t end) {
        std::int32_t part = 0;
        for (std::size_t i = begin; i < end; ++i) {
          const double du = minimum_image(x[D * i] * inv_box - x0[D * i], 1.0, 1.0);
          const double dv = minimum_image(x[D * i + 1] * inv_box - x0[D * i + 1], 1.0, 1.0);
          double moved2 = du * du + dv * dv;
          if constexpr (D == 3) {
            const double dw = minimum_image(x[D * i + 2] * inv_box - x0[D * i + 2], 1.0, 1.0);
            moved2 += dw * dw;
          }
          part = std::max(part, magnitude_key(moved2));
        }
        return part;
      });
  return above_magnitude_key(largest);
}

double largest_squared_move(const Packing& p, const std::vector<double>& reduced_ref) {
  return visit_dimension(p.dimension, [&](auto d) {
    return largest_squared_move_in<decltype(d)::value>(p, reduced_ref);
  });
}

bool beyond_allowance(double moved2, double allowance) {
  return allowance <= 0.0 || moved2 > allowance * allowance;
}

bool moved_too_far(const Packing& p, const std::vector<double>& reduced_ref, double box_ref,
                   double range, double max_pair_range) {
  return beyond_allowance(largest_squared_move(p, reduced_ref),
                          move_allowance(p, box_ref, range, max_pair_range));
}

struct SpeciesGroup {
  std::vector<std::uint32_t> members;
  double radius = 0.0;
  int cells = 0; // per side; 0 means sweep all members
};

} // namespace

// One function of four passes (wrap, bin per size group, sweep the cells, order the pairs),
// longer than the rest on purpose: the passes share the scratch arrays of the last build and
// the sweep is the hot loop of every rebuild, tuned as it stands (bench_force_loop measures
// the list's cost per disk, bench/PERFORMANCE.md); a split would need that benchmark first.
void NeighbourList::build(const Packing& p) {
  check_dimension(p.dimension);
  visit_dimension(p.dimension, [&](auto d) { build_in<decltype(d)::value>(p); });
}

template <int D> void NeighbourList::build_in(const Packing& p) {
  const std::size_t n = p.size();
  const double box = p.box;
  const double inv_box = 1.0 / box;
  wrapped_.resize(D * n);
  for (std::size_t k = 0; k < D * n; ++k)
    wrapped_[k] = p.pos[k] - box * std::floor(p.pos[k] * inv_box);

  std::array<SpeciesGroup, 2> groups;
  double r_max = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    auto& g = groups[static_cast<std::size_t>(p.species[i])];
    g.members.push_back(i);
    g.radius = std::max(g.radius, p.radius[i]);
    r_max = std::max(r_max, p.radius[i]);
  }
  // Few large particles among many small ones (a small delta at a large X_S) make a box only a
  // couple of large diameters wide: say how many large ones there are, since that is the cause.
  if (box < 2.0 * (2.0 * r_max + skin_))
    throw InputError(fmt::format(
        "the periodic box (side {:.4g}) is smaller than twice the interaction range {:.4g} ({} "
        "large {} of {}): use more {} or a lower packing fraction",
        box, 2.0 * r_max + skin_, groups[0].members.size(), particle_noun(D), n, particle_noun(D)));

  // Bin each group into its own grid; cell_start_ holds all grids back to back.
  std::array<std::size_t, 2> grid_offset{};
  cell_start_.clear();
  cell_members_.resize(n);
  cell_of_.resize(n);
  for (std::size_t s = 0; s < groups.size(); ++s) {
    auto& g = groups[s];
    grid_offset[s] = cell_start_.size();
    const int cells = static_cast<int>(std::floor(box / (2.0 * g.radius + skin_)));
    g.cells = (g.members.empty() || cells < 3) ? 0 : cells;
    if (g.cells == 0)
      continue;
    std::size_t ncell = static_cast<std::size_t>(g.cells) * g.cells;
    if constexpr (D == 3)
      ncell *= static_cast<std::size_t>(g.cells);
    const std::size_t base = cell_start_.size();
    cell_start_.resize(base + ncell + 1, 0);
    const double per_cell = g.cells * inv_box;
    for (std::uint32_t i : g.members) {
      const int cx = std::min(static_cast<int>(wrapped_[D * i] * per_cell), g.cells - 1);
      const int cy = std::min(static_cast<int>(wrapped_[D * i + 1] * per_cell), g.cells - 1);
      int cell = cy * g.cells + cx;
      if constexpr (D == 3) {
        const int cz = std::min(static_cast<int>(wrapped_[D * i + 2] * per_cell), g.cells - 1);
        cell += cz * g.cells * g.cells;
      }
      cell_of_[i] = static_cast<std::uint32_t>(cell);
      ++cell_start_[base + cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c)
      cell_start_[base + c + 1] += cell_start_[base + c];
    // The members of group s fill a contiguous stretch of cell_members_.
    std::vector<std::uint32_t> fill(cell_start_.begin() + static_cast<std::ptrdiff_t>(base),
                                    cell_start_.begin() +
                                        static_cast<std::ptrdiff_t>(base + ncell));
    const std::uint32_t member_base =
        s == 0 ? 0 : static_cast<std::uint32_t>(groups[0].members.size());
    for (std::uint32_t i : g.members)
      cell_members_[member_base + fill[cell_of_[i]]++] = i;
  }

  // The searching disks of each group are split into parts, one per thread, each with its
  // own candidates: a disk searches in one part only, so the parts' pairs are disjoint in i.
  const std::size_t parts = threads_for(n);
  if (found_by_part_.size() < parts)
    found_by_part_.resize(parts);
  found_count_.assign(parts, 0);
  on_threads(parts, [&](std::size_t part, std::size_t n_parts) {
    std::vector<PairIndex>& found_pairs = found_by_part_[part];
    // Each candidate is written and kept only if in range: whether it is, is a coin
    // flip a branch would mispredict about every other time. `room` makes sure a
    // disk's candidates fit before its cells are swept.
    std::size_t found = 0;
    auto room = [&](std::size_t candidates) {
      if (found_pairs.size() < found + candidates)
        found_pairs.resize(2 * (found + candidates));
    };
    // Within one group each pair is met from both ends: it is kept from its lower label.
    auto consider = [&](std::uint32_t i, std::uint32_t j, bool same) {
      double dx = minimum_image(p.pos[D * i] - p.pos[D * j], box, inv_box);
      double dy = minimum_image(p.pos[D * i + 1] - p.pos[D * j + 1], box, inv_box);
      double d2 = dx * dx + dy * dy;
      if constexpr (D == 3) {
        const double dz = minimum_image(p.pos[D * i + 2] - p.pos[D * j + 2], box, inv_box);
        d2 += dz * dz;
      }
      const double range = p.radius[i] + p.radius[j] + skin_;
      found_pairs[found] = {i, j};
      found += d2 < range * range && (!same || j > i) ? 1 : 0;
    };

    for (std::size_t b = 0; b < groups.size(); ++b) {
      for (std::size_t a = 0; a < groups.size(); ++a) {
        const auto& ga = groups[a];
        const auto& gb = groups[b];
        // Each unordered pair of groups is handled once, from the smaller disks.
        const bool searches = ga.radius > gb.radius || (ga.radius == gb.radius && a <= b);
        if (!searches || ga.members.empty() || gb.members.empty())
          continue;
        const bool same = a == b;
        const std::uint32_t member_base =
            a == 0 ? 0 : static_cast<std::uint32_t>(groups[0].members.size());
        const IndexRange mine = part_of(gb.members.size(), part, n_parts);
        for (std::size_t q = mine.begin; q < mine.end; ++q) {
          const std::uint32_t i = gb.members[q];
          if (ga.cells == 0) {
            room(ga.members.size());
            for (std::uint32_t j : ga.members)
              consider(i, j, same);
            continue;
          }
          const double per_cell = ga.cells * inv_box;
          const int cx = std::min(static_cast<int>(wrapped_[D * i] * per_cell), ga.cells - 1);
          const int cy = std::min(static_cast<int>(wrapped_[D * i + 1] * per_cell), ga.cells - 1);
          int cz = 0;
          if constexpr (D == 3)
            cz = std::min(static_cast<int>(wrapped_[D * i + 2] * per_cell), ga.cells - 1);
          // The three cells of a row are adjacent in cell_members_ unless the row wraps:
          // one stretch a row (two at the edge), not 3^D short loops whose exits a
          // branch predictor misses.
          std::array<std::pair<std::uint32_t, std::uint32_t>, D == 3 ? 18 : 6> stretch;
          std::size_t stretches = 0, candidates = 0;
          auto add = [&](int row_index, int x_from, int x_to) {
            const std::size_t row = grid_offset[a] + static_cast<std::size_t>(row_index) *
                                                         static_cast<std::size_t>(ga.cells);
            stretch[stretches++] = {cell_start_[row + static_cast<std::size_t>(x_from)],
                                    cell_start_[row + static_cast<std::size_t>(x_to) + 1]};
            candidates += stretch[stretches - 1].second - stretch[stretches - 1].first;
          };
          constexpr int reach_z = D == 3 ? 1 : 0;
          for (int oz = -reach_z; oz <= reach_z; ++oz) {
            const int z = (cz + oz + ga.cells) % ga.cells;
            for (int oy = -1; oy <= 1; ++oy) {
              const int row_index = z * ga.cells + (cy + oy + ga.cells) % ga.cells;
              if (cx == 0) {
                add(row_index, 0, 1);
                add(row_index, ga.cells - 1, ga.cells - 1);
              } else if (cx == ga.cells - 1) {
                add(row_index, cx - 1, cx);
                add(row_index, 0, 0);
              } else {
                add(row_index, cx - 1, cx + 1);
              }
            }
          }
          room(candidates);
          for (std::size_t r = 0; r < stretches; ++r)
            for (std::uint32_t k = stretch[r].first; k < stretch[r].second; ++k)
              consider(i, cell_members_[member_base + k], same);
        }
      }
    }
    found_count_[part] = found;
  });
  // Ordered by (i, j): a counting sort on i, then each i's few partners by j. The order is
  // the pairs' own, whatever the parts were; the parts' i are disjoint, so each counts and
  // places its own.
  first_of_.assign(n + 1, 0);
  on_threads(parts, [&](std::size_t part, std::size_t) {
    const PairIndex* found = found_by_part_[part].data();
    for (std::size_t k = 0; k < found_count_[part]; ++k)
      ++first_of_[found[k].i + 1];
  });
  for (std::size_t i = 0; i < n; ++i)
    first_of_[i + 1] += first_of_[i];
  pairs_.resize(first_of_[n]);
  on_threads(parts, [&](std::size_t part, std::size_t) {
    const PairIndex* found = found_by_part_[part].data();
    for (std::size_t k = 0; k < found_count_[part]; ++k)
      pairs_[first_of_[found[k].i]++] = found[k];
  });
  // After the placement first_of_[i] is where i's partners end.
  parallel_ranges(n, [&](std::size_t from_disk, std::size_t to_disk) {
    for (std::size_t i = from_disk; i < to_disk; ++i) {
      const auto from = pairs_.begin() + static_cast<std::ptrdiff_t>(i == 0 ? 0 : first_of_[i - 1]);
      const auto to = pairs_.begin() + static_cast<std::ptrdiff_t>(first_of_[i]);
      std::sort(from, to, [](const PairIndex& l, const PairIndex& r) { return l.j < r.j; });
    }
  });

  box_at_build_ = box;
  max_pair_range_ = 2.0 * r_max;
  size_at_build_ = n;
  ++builds_;
  stale_ = false;
  build_id_ = next_list_id();
  refresh_near(p);
  reduced_at_build_ = reduced_at_near_; // the same positions / box
}

void NeighbourList::refresh_near(const Packing& p) {
  visit_dimension(p.dimension, [&](auto d) { refresh_near_in<decltype(d)::value>(p); });
}

template <int D> void NeighbourList::refresh_near_in(const Packing& p) {
  const std::size_t m = pairs_.size();
  const double box = p.box;
  const double inv_box = 1.0 / box;
  const double reach = near_reach();
  const double* x = p.pos.data();
  const double* r = p.radius.data();
  // Pairs [begin, end) that are near, written from out and source on; returns how many.
  // Branch-free, as in build: whether a pair is near is a coin flip.
  auto keep_near = [&](std::size_t begin, std::size_t end, PairIndex* out, std::uint32_t* source) {
    std::size_t kept = 0;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t i = pairs_[k].i, j = pairs_[k].j;
      const double dx = minimum_image(x[D * i] - x[D * j], box, inv_box);
      const double dy = minimum_image(x[D * i + 1] - x[D * j + 1], box, inv_box);
      double d2 = dx * dx + dy * dy;
      if constexpr (D == 3) {
        const double dz = minimum_image(x[D * i + 2] - x[D * j + 2], box, inv_box);
        d2 += dz * dz;
      }
      const double range = r[i] + r[j] + reach;
      out[kept] = pairs_[k];
      source[kept] = static_cast<std::uint32_t>(k);
      kept += d2 < range * range ? 1 : 0;
    }
    return kept;
  };
  const std::size_t parts = threads_for(m);
  if (parts <= 1) {
    near_.resize(m);
    near_source_.resize(m);
    const std::size_t kept = keep_near(0, m, near_.data(), near_source_.data());
    near_.resize(kept);
    near_source_.resize(kept);
  } else {
    // Each part keeps its near pairs in its own stretch of the spare arrays, then copies
    // them to their place (the parts' counts before it) in the pair order.
    spare_near_.resize(m);
    spare_source_.resize(m);
    std::vector<std::size_t> kept(parts + 1, 0);
    on_threads(parts, [&](std::size_t t, std::size_t n_parts) {
      const IndexRange part = part_of(m, t, n_parts);
      kept[t + 1] = keep_near(part.begin, part.end, spare_near_.data() + part.begin,
                              spare_source_.data() + part.begin);
    });
    for (std::size_t t = 0; t < parts; ++t)
      kept[t + 1] += kept[t];
    near_.resize(kept[parts]);
    near_source_.resize(kept[parts]);
    on_threads(parts, [&](std::size_t t, std::size_t n_parts) {
      const IndexRange part = part_of(m, t, n_parts);
      const auto from = static_cast<std::ptrdiff_t>(part.begin);
      const auto count = static_cast<std::ptrdiff_t>(kept[t + 1] - kept[t]);
      std::copy(spare_near_.begin() + from, spare_near_.begin() + from + count,
                near_.begin() + static_cast<std::ptrdiff_t>(kept[t]));
      std::copy(spare_source_.begin() + from, spare_source_.begin() + from + count,
                near_source_.begin() + static_cast<std::ptrdiff_t>(kept[t]));
    });
  }
  reduced_at_near_.resize(D * p.size());
  double* reduced = reduced_at_near_.data();
  parallel_ranges(D * p.size(), [=](std::size_t begin, std::size_t end) {
    const double scale = inv_box; // a local: the closure's copy would be reloaded per store
    for (std::size_t k = begin; k < end; ++k)
      reduced[k] = x[k] * scale;
  });
  box_at_near_ = box;
  moved_since_near_ = 0.0;
  ++near_refreshes_;
  near_id_ = next_list_id();
}

void NeighbourList::set_skin(double skin) {
  skin_ = skin;
  stale_ = true;
}

bool NeighbourList::needs_rebuild(const Packing& p, double reserve) const {
  if (builds_ == 0 || stale_ || p.size() != size_at_build_)
    return true;
  // Pairs outside the list were at least a + skin apart at the build; they must
  // stay at least a + reserve apart.
  const double s = p.box / box_at_build_;
  return moved_too_far(p, reduced_at_build_, box_at_build_, skin_ - reserve / s, max_pair_range_);
}

bool NeighbourList::near_pairs_usable(const Packing& p) const {
  return builds_ > 0 && !stale_ && p.size() == size_at_build_;
}

double NeighbourList::near_allowance(const Packing& p) const {
  return move_allowance(p, box_at_near_, near_reach(), max_pair_range_);
}

bool NeighbourList::near_pairs_stale(const Packing& p) const {
  return !near_pairs_usable(p) ||
         beyond_allowance(largest_squared_move(p, reduced_at_near_), near_allowance(p));
}

bool NeighbourList::update(const Packing& p) {
  if (near_pairs_usable(p)) {
    const double moved2 = largest_squared_move(p, reduced_at_near_);
    ++displacement_sweeps_;
    moved_since_near_ = std::sqrt(moved2);
    if (!beyond_allowance(moved2, near_allowance(p)))
      return false;
  }
  // The near pairs are picked from the Verlet list, so every pair outside that
  // list must be at least near_reach from contact now.
  if (needs_rebuild(p, near_reach()))
    build(p);
  else
    refresh_near(p);
  return true;
}

bool NeighbourList::update(const Packing& p, double moved) {
  moved_since_near_ += moved;
  if (near_pairs_usable(p)) {
    const double allowance = near_allowance(p);
    // The caller's bounds and the positions are rounded apart, by about 1e-16 of
    // a coordinate per step: a hundredth of the allowance covers that many times.
    if (moved_since_near_ < 0.99 * allowance)
      return false;
  }
  return update(p);
}

std::vector<PairIndex> brute_force_pairs(const Packing& p, double skin) {
  std::vector<PairIndex> out;
  const double inv_box = 1.0 / p.box;
  const auto d = static_cast<std::size_t>(p.dimension);
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      double d2 = 0.0;
      for (std::size_t a = 0; a < d; ++a) {
        const double da = minimum_image(p.pos[d * i + a] - p.pos[d * j + a], p.box, inv_box);
        d2 += da * da;
      }
      const double range = p.radius[i] + p.radius[j] + skin;
      if (d2 < range * range)
        out.push_back({i, j});
    }
  return out;
}

double default_skin(const Packing& p) {
  double r_min = p.radius.empty() ? 0.5 : p.radius.front();
  for (double r : p.radius)
    r_min = std::min(r_min, r);
  return 0.5 * r_min;
}

} // namespace bijam
