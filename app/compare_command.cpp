#include "app/compare_command.hpp"

#include "compare/convergence_file.hpp"
#include "compare/crosscheck.hpp"
#include "compare/crosscheck_report.hpp"
#include "compare/render.hpp"
#include "compare/report_folder.hpp"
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
#include <iostream>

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

// A sweep file's table, or one run file as a one-point input.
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
    try {
      s.label = with_options(s.label, parse_grid(c.header.grid_text, c.header.grid_path).options);
    } catch (const InputError&) {
      // The grid text is only used for the label here.
    }
    return s;
  }
  if (is_convergence_file(path))
    throw InputError(fmt::format("{} is a bijam convergence study (bijam converge), not a sweep "
                                 "or run file; compare takes two sweep or run files",
                                 path));
  const RunResult run = read_run_file(path);
  s.kind = "run";
  s.runs.push_back(run_of(row_from_result(Task{}, run)));
  s.label = fmt::format("{}, {}", run.backend, run.contact);
  if (run.backend == "fire")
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

} // namespace

CompareCommand::CompareCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "compare", "Cross-check two result files (sweeps or single runs, e.g. DEM against "
                 "FIRE) at their common grid points: phi_J1 and phi_J2 differences and "
                 "transition counts, worst points first, as report.md with a gnuplot figure.");
  command_->add_option("a", a_, "the first file (A): a sweep or run file")->required();
  command_->add_option("b", b_, "the second file (B): a sweep or run file")->required();
  command_
      ->add_option("-o,--output", output_,
                   "the report's folder (absent, or a previous compare report, which is "
                   "replaced)")
      ->required();
  command_->add_option("--worst", worst_, "points listed on stdout")->capture_default_str();
  command_->footer("Differences are A - B. Exit status: 0 report written; 2 bad input (not a "
                   "bijam sweep or run file, an older schema, no grid point in common, gnuplot "
                   "missing), nothing written; 1 other failure.");
}

int CompareCommand::execute() const {
  const fs::path folder = check_report_folder(output_, crosscheck_report_marker);
  const CrosscheckSide a = read_side(a_);
  const CrosscheckSide b = read_side(b_);
  const Crosscheck c = crosscheck(a, b);
  if (c.compared_j1 == 0)
    throw InputError(fmt::format("nothing to compare: {} and {} share {} grid point(s), but at "
                                 "none did both find phi_J1 (failed or never-jammed packings)",
                                 a_, b_, c.points.size()));
  if (find_gnuplot().empty())
    throw InputError("gnuplot is not installed (not found on PATH); the report's figure needs "
                     "it (Debian: apt-get install gnuplot-nox)");
  write_crosscheck_report(folder, a, b, c);
  std::cout << fmt::format("{}: report.md, delta_phi.png and crosscheck.dat\n", folder.string());
  for (const std::string& line : crosscheck_summary(a, b, c, worst_))
    std::cout << "  " << line << '\n';
  return 0;
}

} // namespace bijam::app
