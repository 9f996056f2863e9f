#include "app/reanalyse_command.hpp"

#include "app/count_trends_json.hpp"
#include "app/output_rule.hpp"
#include "app/summary.hpp"
#include "backbone/reanalysis.hpp"
#include "compare/convergence.hpp"
#include "compare/convergence_file.hpp"
#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/sweep_file.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace bijam::app {

namespace {

nlohmann::ordered_json row_json(const TableRow& row) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["task"] = row.task;
  j["status"] = row.status;
  add_summary_values(j, row.values);
  return j;
}

} // namespace

ReanalyseCommand::ReanalyseCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "reanalyse",
      "Locate the transitions of a stored run or sweep again under other definitions "
      "(backbone rule, n_S normalisation, thresholds), on its stored trace states: nothing is "
      "simulated, so phi_J1 and phi_J2 have the resolution of the stored points.");
  command_
      ->add_option("input", input_,
                   "a run file (bijam run -o), a sweep file (bijam sweep) or a convergence "
                   "file (bijam converge -o; its rate fits and verdicts are made again)")
      ->required();
  command_->add_option("-o,--output", output_, "the re-analysed file to write (never the input)")
      ->required();
  command_->add_option("--backbone", backbone_,
                       "backbone rule: pruned (the rigid cluster) or paper (Z >= 4 for disks, "
                       "Z >= 5 for spheres); default: the run's own");
  command_->add_option("--ns-fraction", ns_fraction_,
                       "n_S that --ns-threshold applies to: species (N_S^c / N_S) or all "
                       "(N_S^c / N); default: the run's own");
  ns_threshold_opt_ =
      command_->add_option("--ns-threshold", ns_threshold_, "n_S*, in (0, 1]; default: the run's");
  min_gap_opt_ = command_->add_option("--min-gap", min_gap_,
                                      "least phi_J2 - phi_J1, >= 0; default: the run's");
  min_rise_opt_ = command_->add_option("--min-rise", min_rise_,
                                       "least rise of n_S from J1 to J2, in [0, 1]; default: "
                                       "the run's");
  min_nl_opt_ = command_->add_option("--min-nl", min_nl_,
                                     "least n_L of a rigid state, in [0, 1]; default: the "
                                     "run's");
  ns1_window_opt_ = command_->add_option("--ns1-window", ns1_window_,
                                         "n_S1 is the median over [phi_J1, phi_J1 + this], in [0, "
                                         "0.05]; default: the run's");
  command_->add_flag("--json", json_,
                     "print the re-analysed summary as JSON (a run: one object; a sweep: an "
                     "array of rows)");
  add_force_flag(*command_, force_);
  command_->add_flag("--quiet", quiet_, "print nothing but errors")->excludes("--json");
  command_->footer("Exit status: 0 written; 2 bad input (one line on stderr, nothing written).");
}

int ReanalyseCommand::execute() const {
  ReanalysisChoice choice;
  if (!backbone_.empty())
    choice.rule = backbone_rule_names.parse(backbone_, "--backbone");
  if (!ns_fraction_.empty())
    choice.ns_of_all = ns_normalisation_names.parse(ns_fraction_, "--ns-fraction");
  if (ns_threshold_opt_->count()) {
    if (!(ns_threshold_ > 0.0 && ns_threshold_ <= 1.0))
      throw InputError(fmt::format("--ns-threshold = {} is outside (0, 1]", ns_threshold_));
    choice.ns_threshold = ns_threshold_;
  }
  if (min_gap_opt_->count()) {
    if (!(min_gap_ >= 0.0 && min_gap_ <= 1.0))
      throw InputError(fmt::format("--min-gap = {} must lie in [0, 1]", min_gap_));
    choice.min_gap = min_gap_;
  }
  if (min_rise_opt_->count()) {
    if (!(min_rise_ >= 0.0 && min_rise_ <= 1.0))
      throw InputError(fmt::format("--min-rise = {} must lie in [0, 1]", min_rise_));
    choice.min_rise = min_rise_;
  }
  if (min_nl_opt_->count()) {
    if (!(min_nl_ >= 0.0 && min_nl_ <= 1.0))
      throw InputError(fmt::format("--min-nl = {} must lie in [0, 1]", min_nl_));
    choice.min_nl = min_nl_;
  }
  if (ns1_window_opt_->count()) {
    if (!(ns1_window_ >= 0.0 && ns1_window_ <= 0.05))
      throw InputError(fmt::format("--ns1-window = {} must lie in [0, 0.05]", ns1_window_));
    choice.ns1_window = ns1_window_;
  }
  std::error_code ec;
  if (!std::filesystem::exists(input_, ec))
    throw InputError(fmt::format("input '{}' does not exist", input_));
  if (is_convergence_file(input_)) {
    check_output(output_, OutputKind::Convergence, {input_}, force_);
    return reanalyse_convergence(choice);
  }
  check_output(output_, is_sweep_file(input_) ? OutputKind::Sweep : OutputKind::Run, {input_},
               force_);

  if (!is_sweep_file(input_)) {
    const RunResult run = reanalyse_run(read_run_file(input_), choice);
    write_run_file(output_, run);
    if (quiet_)
      return 0;
    if (json_)
      std::cout << json_summary(run, output_) << std::endl;
    else
      std::cout << human_summary(run, output_);
    return 0;
  }

  const SweepContents sweep = read_sweep_file(input_);
  const Grid grid = parse_grid(sweep.header.grid_text, sweep.header.grid_path);
  const std::vector<Task> tasks = grid_tasks(grid);
  std::vector<TableRow> rows;
  std::vector<RunResult> runs;
  std::vector<std::size_t> run_of_row;
  std::size_t missing = 0;
  for (const TableRow& old : sweep.rows) {
    if (old.status == "failed" || old.task >= tasks.size()) {
      rows.push_back(old);
      run_of_row.push_back(SIZE_MAX);
      continue;
    }
    RunResult run;
    try {
      run = read_sweep_run(input_, old.task);
    } catch (const NoStoredRun&) {
      // A sweep written without its runs keeps only the table, which cannot be re-analysed.
      ++missing;
      rows.push_back(old);
      run_of_row.push_back(SIZE_MAX);
      continue;
    }
    runs.push_back(reanalyse_run(run, choice));
    rows.push_back(row_from_result(tasks[old.task], runs.back()));
    run_of_row.push_back(runs.size() - 1);
  }
  if (runs.empty())
    throw InputError(fmt::format("{} stores no runs to re-analyse", input_));
  SweepHeader header = sweep.header;
  const std::string note = reanalysis_note(network_from_parameters(runs.front().parameters).rule,
                                           locator_from_parameters(runs.front().parameters),
                                           runs.front().composition.dimension);
  header.grid_text += "\n# " + note + "\n";
  write_sweep_file(output_, header, rows, [&](std::size_t k) -> std::optional<RunResult> {
    if (run_of_row[k] == SIZE_MAX)
      return std::nullopt;
    return runs[run_of_row[k]];
  });
  if (quiet_)
    return 0;
  if (json_) {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (const TableRow& row : rows)
      array.push_back(row_json(row));
    std::cout << array.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << std::endl;
  } else {
    std::size_t two = 0;
    for (const RunResult& r : runs)
      two += r.transitions.count == 2;
    std::cout << fmt::format("re-analysed {} of {} runs of {} ({} with two transitions){} -> "
                             "{}\n{}\n",
                             runs.size(), rows.size(), input_, two,
                             missing ? fmt::format("; {} rows had no stored run", missing) : "",
                             output_, note);
  }
  return 0;
}

int ReanalyseCommand::reanalyse_convergence(const ReanalysisChoice& choice) const {
  ConvergenceContents c = read_convergence_file(input_);
  std::size_t done = 0;
  std::string note;
  for (ConvergenceRun& r : c.runs) {
    if (!r.result)
      continue;
    r.result = reanalyse_run(*r.result, choice);
    r.summary = run_summary(*r.result);
    if (note.empty())
      note = reanalysis_note(network_from_parameters(r.result->parameters).rule,
                             locator_from_parameters(r.result->parameters),
                             r.result->composition.dimension);
    ++done;
  }
  if (done == 0)
    throw InputError(fmt::format("{} stores no runs to re-analyse", input_));
  c.study.command += " # " + note;
  // The rate fits and the DEM - FIRE verdicts are made again on the re-located runs.
  const ConvergenceAnalysis analysis = analyse_convergence(c.study, c.runs, c.options);
  write_convergence_file(output_, c.study, c.runs, analysis, c.options);
  if (quiet_)
    return 0;
  if (json_) {
    nlohmann::ordered_json lines = nlohmann::ordered_json::array();
    for (const ConvergenceLine& l : analysis.lines)
      lines.push_back({{"regime", l.regime},
                       {"transition", l.transition},
                       {"agreement", agreement_name(l.agreement)},
                       {"verdict", l.verdict}});
    std::cout << nlohmann::ordered_json{{"output", output_},
                                        {"runs", done},
                                        {"counts", count_trends_json(analysis.counts)},
                                        {"lines", lines}}
                     .dump()
              << std::endl;
  } else {
    std::cout << fmt::format("re-analysed {} of {} runs of {} -> {}\n{}\n", done, c.runs.size(),
                             input_, output_, note);
    for (const ConvergenceLine& l : analysis.lines)
      std::cout << fmt::format("  {} J{}: {}\n", l.regime, l.transition, l.verdict);
    for (const std::string& line : count_trend_lines(analysis.counts))
      std::cout << "  " << line << '\n';
  }
  return 0;
}

} // namespace bijam::app
