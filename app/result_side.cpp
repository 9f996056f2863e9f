#include "app/result_side.hpp"

#include "compare/convergence_file.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/results_table.hpp"
#include "sweeps/sweep_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>

namespace bijam::app {

namespace {

namespace fs = std::filesystem;

CrosscheckRun run_of(const TableRow& r) {
  CrosscheckRun c;
  c.delta = r.number("delta");
  // A failed task of an f_n grid records the f_n it asked for, not X_S.
  c.xs_requested = std::isfinite(r.number("xs_requested")) ? r.number("xs_requested")
                                                           : xs_from_fn(r.number("fn"), c.delta);
  c.xs = r.number("xs");
  c.fn = r.number("fn");
  c.n = static_cast<std::size_t>(std::max(0.0, r.number("N")));
  c.seed = r.unsigned_number("seed");
  c.finished = r.status != "failed";
  c.transitions = std::isfinite(r.number("transitions"))
                      ? static_cast<int>(std::lround(r.number("transitions")))
                      : 0;
  c.phi_j1 = r.number("phi_J1");
  c.phi_j2 = r.number("phi_J2");
  // Files written before the window median store only the state's own n_S1.
  c.n_s1 = std::isfinite(r.number("n_S1_window")) ? r.number("n_S1_window") : r.number("n_S1");
  return c;
}

std::string with_options(std::string label,
                         const std::vector<std::pair<std::string, std::string>>& o) {
  for (const char* key : {"minimiser", "rate", "damping"})
    for (const auto& [k, v] : o)
      if (k == key) {
        // TOML numbers arrive as their exact decimal expansion; show them as typed.
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        label += end && *end == '\0' && !v.empty() ? fmt::format(", {} {:g}", k, x)
                                                   : fmt::format(", {} {}", k, v);
      }
  return label;
}

// A sweep's dimension: its grid's [options] (its table has no dimension column), or, where the
// grid text cannot be parsed, its first stored run's.
int sweep_dimension(const std::string& path, const SweepContents& c) {
  try {
    const Grid grid = parse_grid(c.header.grid_text, c.header.grid_path);
    for (const auto& [key, value] : grid.options)
      if (key == "dimension")
        return value == "3" ? 3 : 2;
    return 2;
  } catch (const InputError&) {
  }
  for (const TableRow& r : c.rows)
    if (r.status != "failed") {
      try {
        return read_sweep_run(path, r.task).composition.dimension;
      } catch (const NoStoredRun&) {
      }
      break;
    }
  return 2;
}

} // namespace

CrosscheckSide read_side(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(fmt::format("cannot read '{}': no such file", path));
  CrosscheckSide s;
  s.source = path;
  if (is_sweep_file(path)) {
    const SweepContents c = read_sweep_file(path);
    s.kind = "sweep";
    for (const TableRow& r : c.rows)
      s.runs.push_back(run_of(r));
    std::string contact;
    for (const TableRow& r : c.rows)
      if (contact.empty())
        contact = r.text("contact");
    s.label = fmt::format("{}{}{}", c.header.backend, contact.empty() ? "" : ", ", contact);
    s.backend = c.header.backend;
    s.dimension = sweep_dimension(path, c);
    try {
      const Grid grid = parse_grid(c.header.grid_text, c.header.grid_path);
      s.label = with_options(s.label, grid.options);
      if (s.backend == "dem") {
        s.damping = "paper"; // the DEM backend's default regime
        for (const auto& [key, value] : grid.options)
          if (key == "damping")
            s.damping = value;
      }
    } catch (const InputError&) {
      // The grid text is only used for the label and the role here.
    }
    return s;
  }
  if (is_convergence_file(path))
    throw InputError(fmt::format("{} is a bijam convergence study (bijam converge), not a sweep "
                                 "or run file; compare takes two sweep or run files",
                                 path));
  const RunResult run = read_run_file(path);
  s.kind = "run";
  s.dimension = run.composition.dimension;
  s.runs.push_back(run_of(row_from_result(Task{}, run)));
  s.label = fmt::format("{}, {}", run.backend, run.contact);
  s.backend = run.backend;
  if (const ParameterValue* v = run.parameters.find("damping"))
    if (const auto* text = std::get_if<std::string>(v))
      s.damping = *text;
  if (!run.minimiser.empty())
    s.label += ", minimiser " + run.minimiser;
  for (const char* key : {"rate", "damping"})
    if (const ParameterValue* v = run.parameters.find(key))
      s.label += std::visit(
          [&](const auto& x) -> std::string {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::string>)
              return fmt::format(", {} {}", key, x);
            else if constexpr (std::is_same_v<T, double>)
              return fmt::format(", {} {:g}", key, x);
            else
              return "";
          },
          *v);
  return s;
}

} // namespace bijam::app
