#include "diagram/definition_sensitivity.hpp"

#include "backbone/reanalysis.hpp"
#include "packing/error.hpp"
#include "sweeps/results_table.hpp"
#include "sweeps/table_average.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace {

DefinitionOutcome outcome_of(const std::vector<RunResult>& runs, CompositionAxis axis,
                             BackboneRule rule, bool of_all) {
  DefinitionOutcome o;
  o.rule = rule;
  o.of_all = of_all;
  o.dimension = runs.empty() ? 2 : runs.front().composition.dimension;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  o.max_delta_two = o.max_xs_two = nan;
  ReanalysisChoice choice;
  choice.rule = rule;
  choice.ns_of_all = of_all;
  std::vector<TableRow> rows;
  try {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const RunResult& run = runs[k];
      if (k == 0) {
        o.is_default = network_from_parameters(run.parameters).rule == rule &&
                       locator_from_parameters(run.parameters).ns_of_all == of_all;
      }
      const RunResult re = reanalyse_run(run, choice);
      Task task;
      task.index = k;
      rows.push_back(row_from_result(task, re));
      ++o.runs;
      o.two += re.transitions.count == 2;
    }
  } catch (const InputError& e) {
    o.error = e.what();
    return o;
  }
  o.averages = average_over_realisations(rows);
  const std::vector<PointAverage>& points = o.averages;
  o.points = points.size();
  for (const PointAverage& p : points)
    if (majority_two(p)) {
      ++o.points_two;
      o.max_delta_two = std::isnan(o.max_delta_two) ? p.delta : std::max(o.max_delta_two, p.delta);
      o.max_xs_two = std::isnan(o.max_xs_two) ? p.xs : std::max(o.max_xs_two, p.xs);
    }
  try {
    o.emerging = find_emerging_point(arrange_grid(points, axis, o.dimension));
  } catch (const InputError&) {
    // A grid too small for a diagram still has its counts.
  }
  return o;
}

// The paper rule's name at the runs' dimension: its classes are those of d + 2 contacts.
std::string rule_label(const DefinitionOutcome& o) {
  return o.rule == BackboneRule::Paper ? fmt::format("Z >= {}", paper_min_contacts(o.dimension))
                                       : std::string("pruned");
}

} // namespace

std::vector<DefinitionOutcome> definition_sensitivity(const std::vector<RunResult>& runs,
                                                      CompositionAxis axis) {
  std::vector<DefinitionOutcome> out;
  for (BackboneRule rule : {BackboneRule::Pruned, BackboneRule::Paper})
    for (bool of_all : {false, true})
      out.push_back(outcome_of(runs, axis, rule, of_all));
  return out;
}

std::string definition_name(const DefinitionOutcome& o) {
  return fmt::format("{}, {}", rule_label(o), o.of_all ? "N_S^c / N" : "N_S^c / N_S");
}

std::string definition_sensitivity_markdown(const std::vector<DefinitionOutcome>& outcomes) {
  const bool spheres = !outcomes.empty() && outcomes.front().dimension == 3;
  std::string s = "### Definition sensitivity of the second transition\n\n"
                  "The same stored runs, their transitions re-located (`bijam reanalyse`) under "
                  "each backbone rule and n_S normalisation; phi_J2 then has the resolution of "
                  "the stored points. The paper";
  if (spheres)
    s += fmt::format(" (on disks; these runs are of spheres, whose backbone rules are the "
                     "pruned k = {} core and Z >= {})",
                     pruned_min_contacts(3), paper_min_contacts(3));
  s += ": two transitions for delta <~ 0.25 and X_S <~ 0.21, emerging point (X_S*, delta*) = "
       "(0.21, 0.25).";
  // The 3D paper's point is the reference a sphere diagram is read against (issue 26); how it
  // was located (criterion, backbone rule, grid) is not known
  // (docs/three-dimensions-literature.md).
  if (spheres)
    s += " Spheres (Petit, Kumar, Luding & Sperl, PRL 2020, linear contacts): "
         "emerging point (X_S*, delta*) ~ (0.21, 0.22).";
  s += "\n\n"
       "| backbone | n_S | runs with two transitions | grid points with two (of) | "
       "largest delta, X_S with two | emerging point (X_S*, delta*) |\n"
       "| --- | --- | --- | --- | --- | --- |\n";
  for (const DefinitionOutcome& o : outcomes) {
    const std::string name = fmt::format("{}{}", rule_label(o), o.is_default ? " (the runs')" : "");
    const std::string norm = o.of_all ? "N_S^c / N" : "N_S^c / N_S";
    if (!o.error.empty()) {
      s += fmt::format("| {} | {} | – | – | – | not applicable: {} |\n", name, norm, o.error);
      continue;
    }
    const std::string largest =
        o.points_two ? fmt::format("{:.3g}, {:.3g}", o.max_delta_two, o.max_xs_two) : "–";
    const std::string emerging =
        o.emerging.found
            ? fmt::format(
                  "({:.3g} ± {:.2g}, {:.3g} ± {:.2g}){}", o.emerging.xs, o.emerging.xs_error,
                  o.emerging.delta, o.emerging.delta_error,
                  o.emerging.xs_at_edge || o.emerging.delta_at_edge ? " (at the grid's edge)" : "")
            : "none";
    s += fmt::format("| {} | {} | {} of {} | {} of {} | {} | {} |\n", name, norm, o.two, o.runs,
                     o.points_two, o.points, largest, emerging);
  }
  return s + "\n";
}

} // namespace bijam
