#include "sweeps/sweep_file.hpp"

#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <filesystem>
#include <fmt/format.h>

namespace bijam {

std::string run_group_name(std::size_t task) {
  return fmt::format("task-{:06d}", task);
}

namespace {

// A run source is either a part file (a run file of its own) or "FILE#task" for a
// run already stored in a sweep file.
RunResult read_source(const std::string& source) {
  const auto hash = source.rfind('#');
  if (hash != std::string::npos)
    return read_sweep_run(source.substr(0, hash), std::stoul(source.substr(hash + 1)));
  return read_run_file(source);
}

} // namespace

void write_sweep_file(const std::string& path, const SweepHeader& header,
                      const std::vector<TableRow>& rows, const SweepRunSource& run_of_row) {
  write_hdf5_atomically(path, [&](hdf5::File& f) {
    f.set_string("program", result_program);
    f.set_string("kind", sweep_kind);
    f.set_int64("schema", sweep_schema);
    f.set_string("version", version);
    write_build_provenance(f);
    f.set_string("grid_text", header.grid_text);
    f.set_string("grid_hash", header.grid_hash);
    f.set_string("grid_path", header.grid_path);
    f.set_string("backend", header.backend);
    f.set_string("shard", header.shard);
    f.set_int64("grid_tasks", static_cast<std::int64_t>(header.grid_tasks));
    f.set_bool("gathered", header.gathered);
    f.set_int64("rows", static_cast<std::int64_t>(rows.size()));
    hdf5::Group table = f.create_group("table");
    write_table(table, rows);
    if (!run_of_row)
      return;
    hdf5::Group runs = f.create_group("runs");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::optional<RunResult> run = run_of_row(k);
      if (!run)
        continue;
      hdf5::Group g = runs.create_group(run_group_name(rows[k].task));
      write_run(g, *run);
    }
  });
}

void write_sweep_file(const std::string& path, const SweepHeader& header,
                      const std::vector<TableRow>& rows,
                      const std::vector<std::string>& run_sources) {
  SweepRunSource source;
  if (!run_sources.empty())
    source = [&](std::size_t k) -> std::optional<RunResult> {
      if (k >= run_sources.size() || run_sources[k].empty())
        return std::nullopt;
      return read_source(run_sources[k]);
    };
  write_sweep_file(path, header, rows, source);
}

bool is_sweep_file(const std::string& path) {
  return hdf5::File::is_of_kind(path, sweep_kind);
}

SweepContents read_sweep_file(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(fmt::format("{} does not exist", path));
  if (!is_sweep_file(path))
    throw InputError(fmt::format("{} is not a bijam sweep file", path));
  try {
    const hdf5::File f = hdf5::File::open(path);
    if (f.get_int64("schema") != sweep_schema)
      throw InputError(fmt::format("{} has sweep schema {}; this bijam reads schema {}", path,
                                   f.get_int64("schema"), sweep_schema));
    SweepContents c;
    c.header.grid_text = f.get_string("grid_text");
    c.header.grid_hash = f.get_string("grid_hash");
    c.header.grid_path = f.get_string("grid_path");
    c.header.backend = f.get_string("backend");
    c.header.shard = f.get_string("shard");
    c.header.gathered = !f.has_attribute("gathered") || f.get_bool("gathered");
    const std::int64_t grid_tasks = f.get_int64("grid_tasks");
    if (grid_tasks < 0 || grid_tasks > static_cast<std::int64_t>(max_grid_tasks))
      throw hdf5::Error(
          fmt::format("grid_tasks = {} is outside [0, {}]", grid_tasks, max_grid_tasks));
    c.header.grid_tasks = static_cast<std::size_t>(grid_tasks);
    c.rows = read_table(f.open_group("table"));
    for (const TableRow& r : c.rows)
      if (r.task >= c.header.grid_tasks)
        throw hdf5::Error(
            fmt::format("the table holds task {} of a grid of {}", r.task, c.header.grid_tasks));
    return c;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{} is damaged: {}", path, e.what()));
  }
}

RunResult read_sweep_run(const std::string& path, std::size_t task) {
  (void)read_sweep_file(path); // what it is, and that its header and table are whole
  try {
    const hdf5::File f = hdf5::File::open(path);
    if (!f.has_group("runs") || !f.open_group("runs").has_group(run_group_name(task)))
      throw NoStoredRun(fmt::format("{} holds no stored run for task {}", path, task));
    return read_run(f.open_group("runs").open_group(run_group_name(task)));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{} is damaged (task {}): {}", path, task, e.what()));
  }
}

} // namespace bijam
