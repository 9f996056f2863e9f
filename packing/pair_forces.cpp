#include "packing/pair_forces.hpp"

#include <algorithm>

namespace bijam {

ForceSummary elastic_forces(const Packing& p, const NeighbourList& list, const ContactLaw& law,
                            std::vector<double>& force) {
  return std::visit([&](const auto& l) { return elastic_forces(p, list, l, force); }, law);
}

ForceSummary pair_summary_of(const PairScratch& scratch, std::size_t begin, std::size_t end) {
  ForceSummary s;
  for (std::size_t k = begin; k < end; ++k) {
    s.energy += scratch.energy[k];
    s.virial += scratch.virial[k];
    s.contacts += scratch.overlap[k] >= 0.0 ? 1 : 0;
    s.max_overlap = scratch.overlap[k] > s.max_overlap ? scratch.overlap[k] : s.max_overlap;
  }
  return s;
}

ForceSummary add_summaries(ForceSummary total, const ForceSummary& chunk) {
  total.energy += chunk.energy;
  total.virial += chunk.virial;
  total.contacts += chunk.contacts;
  total.max_overlap = chunk.max_overlap > total.max_overlap ? chunk.max_overlap : total.max_overlap;
  return total;
}

namespace detail {

// The plan is the parts' bounds and their crossing pairs, found by each part in its own pairs.
void plan_threaded_scatter(std::size_t disks, std::size_t parts, const NeighbourList& list,
                           ThreadedScatterPlan& plan) {
  if (plan.list_build_id == list.build_id() && plan.parts == parts && plan.disks == disks)
    return;
  const std::vector<PairIndex>& pairs = list.pairs();
  plan.parts = parts;
  plan.disks = disks;
  plan.disk_begin.resize(parts + 1);
  plan.pair_begin.resize(parts + 1);
  for (std::size_t t = 0; t <= parts; ++t) {
    plan.disk_begin[t] = t == parts ? disks : part_of(disks, t, parts).begin;
    const auto first_pair =
        std::lower_bound(pairs.begin(), pairs.end(), plan.disk_begin[t],
                         [](const PairIndex& pr, std::size_t disk) { return pr.i < disk; });
    plan.pair_begin[t] = static_cast<std::size_t>(first_pair - pairs.begin());
  }
  plan.crossing.resize(parts * parts);
  on_threads(parts, [&](std::size_t s, std::size_t) {
    for (std::size_t t = 0; t < parts; ++t)
      plan.crossing[s * parts + t].clear();
    for (std::size_t k = plan.pair_begin[s]; k < plan.pair_begin[s + 1]; ++k) {
      const std::size_t j = pairs[k].j;
      if (j >= plan.disk_begin[s] && j < plan.disk_begin[s + 1])
        continue;
      const auto owner = static_cast<std::size_t>(
          std::upper_bound(plan.disk_begin.begin(), plan.disk_begin.end(), j) -
          plan.disk_begin.begin() - 1);
      plan.crossing[s * parts + owner].push_back(static_cast<std::uint32_t>(k));
    }
  });
  plan.list_build_id = list.build_id();
}

} // namespace detail

} // namespace bijam
