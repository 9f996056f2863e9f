#include "sweeps/merge.hpp"

#include "packing/error.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/sweep_runner.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <map>

namespace bijam {

MergeReport merge_sweeps(const std::string& output, const std::vector<std::string>& inputs) {
  if (inputs.empty())
    throw InputError("merge needs at least one input sweep file");
  for (const auto& in : inputs)
    if (std::filesystem::exists(output) && std::filesystem::equivalent(in, output))
      throw InputError(fmt::format("the output {} is also an input", output));
  SweepHeader header;
  std::map<std::size_t, std::pair<TableRow, std::string>> rows;
  for (const auto& in : inputs) {
    const SweepContents c = read_sweep_file(in);
    if (std::filesystem::exists(sweep_parts_dir(in)))
      throw InputError(fmt::format("{} is a sweep still in progress (its parts folder exists): "
                                   "finish it with --resume first",
                                   in));
    if (header.grid_hash.empty())
      header = c.header;
    else if (c.header.grid_hash != header.grid_hash)
      throw InputError(fmt::format("{} comes from another grid (hash {}) than {} (hash {}): only "
                                   "shards of one grid merge",
                                   in, c.header.grid_hash, inputs.front(), header.grid_hash));
    const bool has_runs = hdf5::File::open(in).has_group("runs");
    for (const TableRow& r : c.rows) {
      if (rows.count(r.task))
        throw InputError(
            fmt::format("task {} is in {} and in {}: the inputs overlap", r.task,
                        rows.at(r.task).second.substr(0, rows.at(r.task).second.rfind('#')), in));
      rows.emplace(r.task, std::make_pair(r, has_runs && r.status != "failed"
                                                 ? fmt::format("{}#{}", in, r.task)
                                                 : fmt::format("{}#", in)));
    }
  }
  MergeReport report;
  for (std::size_t t = 0; t < header.grid_tasks; ++t)
    if (!rows.count(t))
      report.missing.push_back(t);
  std::vector<TableRow> table;
  std::vector<std::string> sources;
  for (const auto& [task, rs] : rows) {
    table.push_back(rs.first);
    sources.push_back(rs.second.back() == '#' ? std::string() : rs.second);
  }
  header.shard = report.missing.empty() ? "all" : "merged";
  const bool any = std::any_of(sources.begin(), sources.end(), [](auto& s) { return !s.empty(); });
  write_sweep_file(output, header, table, any ? sources : std::vector<std::string>{});
  report.rows = table.size();
  return report;
}

} // namespace bijam
