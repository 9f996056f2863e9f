#include "app/diagram_command.hpp"

#include "app/figure_format_option.hpp"
#include "app/output_rule.hpp"
#include "backbone/contact_network.hpp"
#include "diagram/diagram_report.hpp"
#include "io/hdf5_file.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/table_average.hpp"

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

namespace bijam::app {

DiagramCommand::DiagramCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "diagram", "The jamming diagram of a sweep: interpolated phi_J surface, maps, the "
                 "emerging point, minima, Furnas limits and f_n table, as report.md with "
                 "gnuplot figures (PNG, PDF or SVG), data files and scripts.");
  command_
      ->add_option("sweeps", inputs_,
                   "one or more sweep files (bijam sweep / bijam merge) of the same backend, "
                   "contact law and N; later files add realisations (other seeds) or points")
      ->required();
  command_
      ->add_option("-o,--output", output_,
                   "the report's folder (absent, or a previous diagram report, which is "
                   "replaced)")
      ->required();
  command_->add_option("--phi-mono", phi_mono_,
                       "phi_J of a monodisperse packing for the Furnas limits (default: from "
                       "the data, X_S = 0 or 1 or the size ratio closest to 1)");
  command_->add_option("--gnuplot", gnuplot_, "the gnuplot program that renders the figures")
      ->capture_default_str();
  command_
      ->add_option("--resolution", resolution_,
                   "lattice points per axis of the interpolated surface")
      ->check(CLI::Range(21, 2001))
      ->capture_default_str();
  CLI::Option* json = command_->add_flag(
      "--json", json_, "print the findings and the paper's claims as one JSON object on stdout");
  command_->add_flag("--quiet", quiet_, "print nothing but errors")->excludes(json);
  add_force_flag(*command_, force_);
  add_figure_format_option(*command_, format_);
  command_->footer("Exit status: 0 report written; 2 bad input or gnuplot missing or failing, "
                   "nothing written; 1 other failure.");
}

namespace {

// A sweep's dimension: its grid's [options] say what every run was asked to be; a grid that
// cannot be read back leaves the table's own column (3D tables only) to say it.
int sweep_dimension(const SweepContents& c) {
  try {
    for (const auto& [key, value] : parse_grid(c.header.grid_text, c.header.grid_path).options)
      if (key == "dimension")
        return value == "3" ? 3 : 2;
  } catch (const InputError&) {
    return table_dimension(c.rows);
  }
  return table_dimension(c.rows);
}

// The rows of every input, refusing a packing (backend, N, point, seed) given twice and
// sweeps of disks beside sweeps of spheres, whose phi_J no one surface can hold.
std::vector<TableRow> pooled_rows(const std::vector<std::string>& inputs,
                                  std::vector<SweepContents>& contents) {
  std::vector<TableRow> rows;
  std::set<std::tuple<std::string, double, double, double, std::uint64_t>> seen;
  for (const std::string& path : inputs) {
    contents.push_back(read_sweep_file(path));
    if (const int d = sweep_dimension(contents.back()), d0 = sweep_dimension(contents.front());
        d != d0)
      throw InputError(fmt::format("diagram: {} holds {}D runs ({}) but {} holds {}D runs ({}): "
                                   "only sweeps of one dimension can be pooled",
                                   inputs.front(), d0, particle_noun(d0), path, d,
                                   particle_noun(d)));
    if (!contents.back().header.gathered)
      std::cerr << fmt::format("diagram: note: {} is the running table of a sweep that did not "
                               "finish (its runs were never gathered: bijam sweep GRID -o {} "
                               "--resume gathers them)\n",
                               path, path);
    for (const TableRow& row : contents.back().rows) {
      const double composition =
          std::isfinite(row.number("xs_requested")) ? row.number("xs_requested") : row.number("fn");
      if (!seen.emplace(row.text("backend"), row.number("N"), row.number("delta"), composition,
                        row.unsigned_number("seed"))
               .second)
        throw InputError(fmt::format(
            "diagram: {} holds delta {}, composition {}, seed {} again (an earlier input has "
            "it): give each packing once",
            path, row.number("delta"), composition, row.unsigned_number("seed")));
      rows.push_back(row);
    }
  }
  return rows;
}

nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json claim_json(const ClaimCheck& c) {
  return {{"id", c.id},
          {"statement", c.statement},
          {"test", c.test},
          {"measured", c.measured},
          {"verdict", claim_verdict_name(c.verdict)}};
}

nlohmann::json summary_json(const DiagramSummary& s, const std::vector<std::string>& inputs) {
  const EmergingPoint& e = s.emerging;
  nlohmann::json claims = nlohmann::json::array(), changes = nlohmann::json::array();
  for (const ClaimCheck& c : s.claims)
    claims.push_back(claim_json(c));
  for (const ClaimChange& c : s.claim_changes) {
    nlohmann::json j = claim_json(c.check);
    j["definition"] = c.definition;
    j["runs_verdict"] = claim_verdict_name(c.default_verdict);
    changes.push_back(j);
  }
  return {{"inputs", inputs},
          {"report", s.folder},
          {"figures", s.figures},
          {"interpolation", s.interpolation},
          {"emerging_point", e.found ? nlohmann::json{{"xs", e.xs},
                                                      {"xs_error", e.xs_error},
                                                      {"delta", e.delta},
                                                      {"delta_error", e.delta_error},
                                                      {"fn", number_or_null(e.fn)},
                                                      {"xs_at_edge", e.xs_at_edge},
                                                      {"delta_at_edge", e.delta_at_edge},
                                                      {"region_points", e.region.size()}}
                                     : nlohmann::json(nullptr)},
          {"findings", s.lines},
          {"paper_claims", claims},
          {"other_definitions", s.other_definitions},
          {"claims_changed_by_definition", changes}};
}

} // namespace

int DiagramCommand::execute() const {
  const FigureFormat format = figure_format_option(format_);
  std::vector<SweepContents> contents;
  const std::vector<TableRow> rows = pooled_rows(inputs_, contents);
  const std::string& first = inputs_.front();
  DiagramInput in;
  in.source = first;
  for (std::size_t k = 1; k < inputs_.size(); ++k)
    in.more_sources.push_back({inputs_[k], contents[k].header});
  in.header = contents.front().header;
  in.rows = rows.size();
  in.points = average_over_realisations(rows);
  in.dimension = sweep_dimension(contents.front());
  try {
    const Grid grid = parse_grid(in.header.grid_text, in.header.grid_path);
    in.axis = grid.composition_key == "fn" ? CompositionAxis::Fn : CompositionAxis::Xs;
    for (const auto& [key, value] : grid.options)
      if (key == "backbone" && value == "paper")
        // The paper's classes at the sweep's dimension: Z >= 4 for disks, Z >= 5 for spheres.
        in.backbone = fmt::format("backbone (Z >= {})", paper_min_contacts(in.dimension));
  } catch (const InputError&) {
    in.axis = infer_axis(in.points);
  }
  {
    // The stored runs, re-analysed under every definition for the sensitivity table.
    std::vector<RunResult> runs;
    try {
      for (std::size_t k = 0; k < inputs_.size(); ++k)
        for (const TableRow& row : contents[k].rows)
          if (row.status != "failed")
            runs.push_back(read_sweep_run(inputs_[k], row.task));
    } catch (const NoStoredRun& e) {
      // A sweep written with --no-traces keeps only its table; say so. A damaged run is an
      // error (it propagates), never a quiet gap in the sensitivity table.
      runs.clear();
      std::cerr << "diagram: no definition-sensitivity table: the sweep's runs cannot be read ("
                << e.what() << ")\n";
    }
    if (!runs.empty())
      in.sensitivity = definition_sensitivity(runs, in.axis);
  }
  {
    const hdf5::File f = hdf5::File::open(first);
    if (f.has_attribute("version"))
      in.sweep_version = f.get_string("version");
  }

  DiagramOptions opt;
  opt.output = output_;
  opt.phi_mono = phi_mono_;
  opt.gnuplot = gnuplot_;
  opt.resolution = resolution_;
  opt.format = format;
  opt.force = force_;
  const DiagramSummary s = write_diagram_report(in, opt);
  if (quiet_)
    return 0;
  if (json_) {
    std::cout << summary_json(s, inputs_).dump(2) << '\n';
    return 0;
  }
  std::cout << fmt::format("{}: report.md and {} figures ({} interpolation)\n", s.folder,
                           s.figures.size(), s.interpolation);
  for (const std::string& line : s.lines)
    std::cout << "  " << line << '\n';
  std::size_t holds = 0, fails = 0, untestable = 0;
  for (const ClaimCheck& c : s.claims)
    (c.verdict == ClaimVerdict::Holds         ? holds
     : c.verdict == ClaimVerdict::DoesNotHold ? fails
                                              : untestable)++;
  std::cout << fmt::format("  the paper's claims: {} hold, {} do not, {} not testable on this grid "
                           "(report.md, \"The paper's claims\")\n",
                           holds, fails, untestable);
  return 0;
}

} // namespace bijam::app
