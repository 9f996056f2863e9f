#include "app/equivalence_command.hpp"

#include "app/figure_format_option.hpp"
#include "app/output_flags.hpp"
#include "app/output_rule.hpp"
#include "app/result_side.hpp"
#include "compare/equivalence.hpp"
#include "compare/equivalence_report.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "packing/error.hpp"

#include <fmt/format.h>
#include <iostream>

namespace bijam::app {

EquivalenceCommand::EquivalenceCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "equivalence",
      "The equivalence map: overdamped (and paper-damped) DEM against FIRE at every common "
      "grid point, paired by seed, with a verdict per point and overall (grids: "
      "sweeps/crosscheck/*.toml).");
  command_->add_option("fire", fire_, "the FIRE sweep (or run) file: the reference")->required();
  command_->add_option("overdamped", overdamped_, "the overdamped DEM sweep (or run) file")
      ->required();
  command_->add_option("paper", paper_, "the paper-damped DEM sweep (or run) file (optional)");
  command_
      ->add_option("-o,--output", output_,
                   "the report's folder (absent, or a previous equivalence report, which is "
                   "replaced)")
      ->required();
  command_->add_option("--tolerance", tolerance_, "|DEM - FIRE| of phi_J1 that agrees, in [0, 0.1]")
      ->capture_default_str();
  command_
      ->add_option("--sigmas", sigmas_,
                   "a difference within this many standard errors agrees too, in [0, 10]")
      ->capture_default_str();
  command_->add_flag("--point-errors", point_errors_,
                     "each point's standard error from its own seeds, not the scatter pooled "
                     "over all points (with two seeds: one degree of freedom)");
  command_
      ->add_option("--count-rule", count_rule_,
                   "when a point's transition counts agree: " + count_rule_names.names_text() +
                       " (every seed the same count, or no significant excess of one side's "
                       "second transitions by an exact sign test at 0.05, at the point and over "
                       "the map); the report gives both")
      ->capture_default_str();
  command_->add_flag("--control", control_,
                     "allow files outside their roles (a control: FIRE against FIRE at another "
                     "step, say); without it each file must be FIRE, overdamped DEM and "
                     "paper-damped DEM in order");
  command_->add_option("--add-fire", more_fire_,
                       "another FIRE file with more seeds of the same points (repeatable)");
  command_->add_option("--add-overdamped", more_overdamped_,
                       "another overdamped DEM file with more seeds (repeatable)");
  command_->add_option("--add-paper", more_paper_,
                       "another paper-damped DEM file with more seeds (repeatable)");
  add_figure_format_option(*command_, format_);
  add_force_flag(*command_, force_);
  add_output_flags(*command_, output_flags_);
  command_->footer("Exit status: 0 report written; 2 bad input, nothing written; 1 other "
                   "failure.");
}

int EquivalenceCommand::execute() const {
  const FigureFormat format = figure_format_option(format_);
  if (!(tolerance_ >= 0.0 && tolerance_ <= 0.1))
    throw InputError(fmt::format("--tolerance = {} must lie in [0, 0.1]", tolerance_));
  if (!(sigmas_ >= 0.0 && sigmas_ <= 10.0))
    throw InputError(fmt::format("--sigmas = {} must lie in [0, 10]", sigmas_));
  const CountRule count_rule = count_rule_names.parse(count_rule_, "--count-rule");
  const auto folder = check_report_folder(output_, equivalence_report_marker, force_);
  if (paper_.empty() && !more_paper_.empty())
    throw InputError("--add-paper needs the paper-damped DEM file as the third argument");
  auto side = [](const std::string& first, const std::vector<std::string>& more) {
    std::vector<std::string> paths{first};
    paths.insert(paths.end(), more.begin(), more.end());
    std::vector<CrosscheckSide> parts;
    for (const std::string& path : paths) {
      parts.push_back(read_side(path));
    }
    return pooled_side(parts);
  };
  const CrosscheckSide fire = side(fire_, more_fire_);
  const CrosscheckSide overdamped = side(overdamped_, more_overdamped_);
  std::optional<CrosscheckSide> paper;
  if (!paper_.empty())
    paper = side(paper_, more_paper_);
  // Each file in its role: a DEM sweep in the FIRE place would turn the map into something
  // else without a word. A deliberate control (FIRE against FIRE) says so with --control.
  if (!control_) {
    const auto role = [](const CrosscheckSide& s, const char* backend, const char* damping,
                         const char* place) {
      const bool ok = s.backend == backend && (!*damping || s.damping == damping);
      if (!ok)
        throw InputError(fmt::format(
            "{} holds {} runs{}, not {}: give FIRE, overdamped DEM and paper-damped DEM in that "
            "order, or pass --control for a deliberate comparison (such as FIRE against FIRE)",
            s.source, s.backend.empty() ? "unknown" : s.backend,
            s.damping.empty() ? "" : " (" + s.damping + " damping)", place));
    };
    role(fire, "fire", "", "FIRE runs (the reference, first)");
    role(overdamped, "dem", "overdamped", "overdamped DEM (second)");
    if (paper)
      role(*paper, "dem", "paper", "paper-damped DEM (third)");
  }
  EquivalenceOptions options;
  options.phi_tolerance = tolerance_;
  options.sigmas = sigmas_;
  options.pooled_errors = !point_errors_;
  options.count_rule = count_rule;
  const Equivalence e = equivalence(fire, overdamped, paper ? &*paper : nullptr, options);
  if (find_gnuplot().empty())
    throw InputError("gnuplot is not installed (not found on PATH); the report's maps need it "
                     "(Debian: apt-get install gnuplot-nox)");
  write_equivalence_report(folder, {&fire, &overdamped, paper ? &*paper : nullptr}, e, format);
  const std::string picture = picture_name("maps", format);
  std::string text = fmt::format("{}: report.md, {} and maps.dat\n", folder.string(), picture);
  const std::vector<std::string> lines = equivalence_summary(e);
  for (const std::string& line : lines)
    text += "  " + line + '\n';
  print_result(output_flags_, text,
               {{"output", folder.string()},
                {"files", {"report.md", picture, "maps.dat"}},
                {"summary", lines}});
  return 0;
}

} // namespace bijam::app
