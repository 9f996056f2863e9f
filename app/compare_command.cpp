#include "app/compare_command.hpp"

#include "app/figure_format_option.hpp"
#include "app/output_flags.hpp"
#include "app/output_rule.hpp"
#include "app/result_side.hpp"
#include "compare/convergence_file.hpp"
#include "compare/crosscheck.hpp"
#include "compare/crosscheck_report.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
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
  add_figure_format_option(*command_, format_);
  add_force_flag(*command_, force_);
  add_output_flags(*command_, output_flags_);
  command_->footer("Differences are A - B. Exit status: 0 report written; 2 bad input (not a "
                   "bijam sweep or run file, an older schema, no grid point in common, gnuplot "
                   "missing), nothing written; 1 other failure.");
}

int CompareCommand::execute() const {
  const FigureFormat format = figure_format_option(format_);
  const fs::path folder = check_report_folder(output_, crosscheck_report_marker, force_);
  CrosscheckSide a = read_side(a_);
  CrosscheckSide b = read_side(b_);
  const Crosscheck c = crosscheck(a, b);
  if (c.compared_j1 == 0)
    throw InputError(fmt::format("nothing to compare: {} and {} share {} grid point(s), but at "
                                 "none did both find phi_J1 (failed or never-jammed packings)",
                                 a_, b_, c.points.size()));
  if (find_gnuplot().empty())
    throw InputError("gnuplot is not installed (not found on PATH); the report's figure needs "
                     "it (Debian: apt-get install gnuplot-nox)");
  write_crosscheck_report(folder, a, b, c, format);
  const std::string picture = picture_name("delta_phi", format);
  std::string text =
      fmt::format("{}: report.md, {} and crosscheck.dat\n", folder.string(), picture);
  const std::vector<std::string> lines = crosscheck_summary(a, b, c, worst_);
  for (const std::string& line : lines)
    text += "  " + line + '\n';
  print_result(output_flags_, text,
               {{"output", folder.string()},
                {"files", {"report.md", picture, "crosscheck.dat"}},
                {"points", c.points.size()},
                {"compared_J1", c.compared_j1},
                {"summary", lines}});
  return 0;
}

} // namespace bijam::app
