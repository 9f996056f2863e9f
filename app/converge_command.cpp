#include "app/converge_command.hpp"

#include "app/count_trends_json.hpp"
#include "app/figure_format_option.hpp"
#include "app/output_rule.hpp"
#include "app/plain_numbers.hpp"
#include "app/run_command.hpp"
#include "app/study_arguments.hpp"
#include "app/study_driver.hpp"
#include "app/threads_option.hpp"
#include "app/unknown_option.hpp"
#include "compare/convergence.hpp"
#include "compare/convergence_file.hpp"
#include "compare/convergence_report.hpp"
#include "dem/damping_regime.hpp"
#include "dem/dem_backend.hpp"
#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "fire/fire_backend.hpp"
#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/batch_runner.hpp"
#include "sweeps/output_lock.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

namespace bijam::app {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void bad(const std::string& what) {
  throw InputError(what);
}

struct Rate {
  double value;
  std::string text; // as typed, handed to `bijam run --rate`
};

std::vector<Rate> parse_rates(const std::string& text) {
  std::vector<Rate> rates;
  for (const std::string& item : split_list(text, ',')) {
    double v = 0.0;
    const char* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, v);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(v) || !(v > 0.0))
      bad(fmt::format("--rates '{}': '{}' is not a positive number; give the DEM peak strain "
                      "rates eps_dot t_c as a comma-separated list, e.g. 1e-3,3e-4,1e-4",
                      text, item));
    for (const Rate& r : rates)
      if (r.value == v)
        bad(fmt::format("--rates '{}' names the rate {} twice", text, item));
    rates.push_back({v, item});
  }
  return rates;
}

std::vector<std::string> parse_dampings(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& item : split_list(text, ',')) {
    if (!damping_regime_names.contains(item))
      bad(fmt::format("--damping '{}': unknown regime '{}'; allowed are {}, or both as {},{}", text,
                      item, damping_regime_names.names_text(),
                      damping_regime_names.name(DampingRegime::Paper),
                      damping_regime_names.name(DampingRegime::Overdamped)));
    if (std::find(out.begin(), out.end(), item) != out.end())
      bad(fmt::format("--damping '{}' names {} twice", text, item));
    out.push_back(item);
  }
  return out;
}

// The `bijam run` options given to converge, split by the backend they apply to, so
// the FIRE runs get no DEM option and the other way round.
struct PassThrough {
  std::vector<std::string> common, fire, dem;
};

PassThrough split_run_options(const std::vector<std::string>& extras) {
  CLI::App probe("bijam run options", "bijam converge");
  RunOptions options(probe);
  require_plain_numbers(probe);
  std::vector<std::string> reversed(extras.rbegin(), extras.rend());
  try {
    probe.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      const std::string m = unknown_option_message(probe, extras, "bijam converge");
      if (!m.empty())
        bad(m + " and 'bijam run --help'");
    }
    bad(fmt::format("{}; converge takes its own options (bijam converge --help) and any 'bijam "
                    "run' option (bijam run --help)",
                    e.what()));
  }
  PassThrough p;
  for (const CLI::Option* o : probe.get_options()) {
    if (o->count() == 0)
      continue;
    const std::string name = o->get_name();
    if (name == "--backend")
      bad("--backend: converge runs both backends, FIRE once per seed and DEM at every rate");
    if (name == "--seed")
      bad("--seed: give the seeds of a study with --seeds, e.g. --seeds 1-3");
    if (name == "--rate")
      bad("--rate: give the DEM rates of a study with --rates, e.g. --rates 1e-3,3e-4,1e-4");
    // A study of both backends: FIRE's own options go to its runs, DEM's to its.
    const std::string owner = options.backend_of(o);
    std::vector<std::string>& to = owner == "fire" ? p.fire : owner == "dem" ? p.dem : p.common;
    for (const std::string& v : o->results()) {
      to.push_back(name);
      to.push_back(v);
    }
  }
  return p;
}

struct TaskInfo {
  std::uint64_t seed;
  std::string backend, damping;
  double rate;
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : " ") + x;
  return s;
}

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json line_json(const ConvergenceLine& l) {
  const RateFit& f = l.fit;
  const bool compared = l.agreement != Agreement::Unknown;
  auto stat = [](const SeedStat& s) {
    return s.count ? nlohmann::json{{"mean", s.mean}, {"std", s.std}, {"count", s.count}}
                   : nlohmann::json(nullptr);
  };
  nlohmann::json rates = nlohmann::json::array();
  for (const RateRow& r : l.rates)
    rates.push_back({{"rate", r.rate},
                     {"runs", r.runs},
                     {"found", r.found},
                     {"mean", r.found ? number(r.stat.mean) : nlohmann::json(nullptr)},
                     {"std", r.found ? number(r.stat.std) : nlohmann::json(nullptr)},
                     {"fit_error", r.found ? number(r.fit_error) : nlohmann::json(nullptr)}});
  return {{"transition", l.transition},
          {"regime", l.regime},
          {"rates", rates},
          {"slowest_rate", l.dem.count ? number(l.slowest_rate) : nlohmann::json(nullptr)},
          {"dem", stat(l.dem)},
          {"fire", stat(l.fire)},
          {"difference", compared ? number(l.difference) : nlohmann::json(nullptr)},
          {"difference_error", compared ? number(l.difference_error) : nlohmann::json(nullptr)},
          {"pairs", l.pairs},
          {"agreement", agreement_name(l.agreement)},
          {"fit",
           {{"outcome", rate_outcome_name(f.outcome)},
            {"established", f.established},
            {"limit", f.established ? number(f.limit) : nlohmann::json(nullptr)},
            {"limit_error", f.established ? number(l.limit_error) : nlohmann::json(nullptr)},
            {"exponent", f.power_law ? number(f.exponent) : nlohmann::json(nullptr)},
            {"drift_per_decade", f.points >= 2 ? number(f.drift_per_decade) : nlohmann::json()},
            {"drift_error", f.points >= 2 ? number(f.drift_error) : nlohmann::json()},
            {"reason", f.reason}}},
          {"limit_difference",
           compared && f.established ? number(l.limit_difference) : nlohmann::json(nullptr)},
          {"limit_difference_error",
           compared && f.established ? number(l.limit_difference_error) : nlohmann::json(nullptr)},
          {"verdict", l.verdict}};
}

// The study's runs in the order they are started, with what each is (seed, backend, regime,
// rate) in `info`, index for index.
struct ConvergeTasks {
  std::vector<BatchTask> tasks;
  std::vector<TaskInfo> info;
};

// One run: the common options, its backend's own, then what converge sets for it.
BatchTask converge_task(const PassThrough& pass, const TaskInfo& t, const std::string& rate_text) {
  BatchTask b;
  b.arguments = pass.common;
  const bool fire = t.backend == "fire";
  const auto& own = fire ? pass.fire : pass.dem;
  b.arguments.insert(b.arguments.end(), own.begin(), own.end());
  b.arguments.insert(b.arguments.end(), {"--backend", t.backend, "--seed", std::to_string(t.seed)});
  if (!fire)
    b.arguments.insert(b.arguments.end(), {"--rate", rate_text, "--damping", t.damping});
  b.name = fire ? fmt::format("fire-seed{}", t.seed)
                : fmt::format("dem-{}-rate{:g}-seed{}", t.damping, t.rate, t.seed);
  try {
    b.spec = run_spec_from_arguments(b.arguments);
  } catch (const InputError& e) {
    bad(fmt::format("{}: {}", fire ? "the FIRE runs" : fmt::format("DEM at rate {}", rate_text),
                    e.what()));
  }
  b.cost_class = t.backend;
  b.cost = fire ? 1.0 : 1.0 / t.rate;
  return b;
}

ConvergeTasks converge_tasks(const PassThrough& pass, const std::vector<std::uint64_t>& seeds,
                             const std::vector<Rate>& rates,
                             const std::vector<std::string>& dampings) {
  ConvergeTasks out;
  auto add = [&](const TaskInfo& t, const std::string& rate_text) {
    out.tasks.push_back(converge_task(pass, t, rate_text));
    out.info.push_back(t);
  };
  // FIRE first, the quasi-static reference; then DEM slowest first, so that parallel
  // jobs do not end waiting for one long run.
  for (std::uint64_t s : seeds)
    add({s, "fire", "", std::nan("")}, "");
  std::vector<Rate> slowest_first = rates;
  std::sort(slowest_first.begin(), slowest_first.end(),
            [](const Rate& a, const Rate& b) { return a.value < b.value; });
  for (const Rate& r : slowest_first)
    for (const std::string& d : dampings)
      for (std::uint64_t s : seeds)
        add({s, "dem", d, r.value}, r.text);
  return out;
}

// Every run option given: the common ones, then FIRE's, then DEM's.
std::vector<std::string> run_arguments(const PassThrough& pass) {
  std::vector<std::string> args = pass.common;
  args.insert(args.end(), pass.fire.begin(), pass.fire.end());
  args.insert(args.end(), pass.dem.begin(), pass.dem.end());
  return args;
}

std::vector<double> rate_values(const std::vector<Rate>& rates) {
  std::vector<double> out;
  for (const Rate& r : rates)
    out.push_back(r.value);
  return out;
}

StudyIdentity convergence_identity(const Composition& c, const std::string& contact,
                                   const std::vector<std::string>& args,
                                   const std::vector<std::uint64_t>& seed_list,
                                   const std::vector<double>& rate_list,
                                   const std::vector<std::string>& damping_list) {
  StudyIdentity id;
  id.fixed = {{"the composition",
               fmt::format("delta {} with N_L = {}, N_S = {}", c.delta, c.n_large, c.n_small)},
              {"contact", contact},
              {"run options", fmt::format("'{}'", joined(args))}};
  std::vector<std::string> s, r;
  for (std::uint64_t x : seed_list)
    s.push_back(std::to_string(x));
  for (double x : rate_list)
    r.push_back(fmt::format("{:g}", x));
  id.growing = {{"seed", s}, {"rate", r}, {"damping regime", damping_list}};
  return id;
}

// --resume of an existing convergence file continues that study, never another.
void check_convergence_resume(const std::string& output, const PassThrough& pass,
                              const RunRequest& rq, const std::vector<std::uint64_t>& seeds,
                              const std::vector<Rate>& rates,
                              const std::vector<std::string>& dampings) {
  const ConvergenceContents old = read_convergence_file(output);
  check_resume_matches(
      output,
      convergence_identity(old.study.composition, old.study.contact, old.study.run_arguments,
                           old.study.seeds, old.study.rates, old.study.dampings),
      convergence_identity(rq.composition, contact_law_name(rq.contact), run_arguments(pass), seeds,
                           rate_values(rates), dampings));
}

std::vector<ConvergenceRun> convergence_runs(const ConvergeTasks& batch,
                                             const BatchOutcome& outcome) {
  return study_runs(
      outcome,
      [&](std::size_t k, const std::string& part) {
        const TaskInfo& t = batch.info[k];
        return finished_run(read_run_file(part), t.damping, t.rate, part);
      },
      [&](std::size_t k, const std::string& error) {
        const TaskInfo& t = batch.info[k];
        return failed_run(t.seed, t.backend, t.damping, t.rate, error);
      });
}

// `command` is the command line up to the run options, which this appends.
ConvergenceStudy convergence_study(const ConvergeTasks& batch, const PassThrough& pass,
                                   const std::vector<std::uint64_t>& seeds,
                                   const std::vector<Rate>& rates,
                                   const std::vector<std::string>& dampings,
                                   const std::string& command) {
  ConvergenceStudy study;
  const RunSpec& first = batch.tasks.front().spec;
  study.composition = first.request.composition;
  study.contact = contact_law_name(first.request.contact);
  study.seeds = seeds;
  study.rates = rate_values(rates);
  study.dampings = dampings;
  study.run_arguments = run_arguments(pass);
  study.command = fmt::format("{}{}{}", command, study.run_arguments.empty() ? "" : " ",
                              joined(study.run_arguments));
  study.fire_resolution = first.settings_of<FireSettings>().j1_resolution;
  study.dem_resolution = batch.tasks.back().spec.settings_of<DemSettings>().sample_dphi;
  return study;
}

void print_convergence(bool json, const std::string& output, const fs::path& folder,
                       const ConvergenceAnalysis& analysis, const BatchOutcome& outcome) {
  nlohmann::json lines = nlohmann::json::array();
  std::vector<std::string> table;
  if (json) {
    for (const ConvergenceLine& l : analysis.lines)
      lines.push_back(line_json(l));
  } else {
    table = convergence_table(analysis);
    for (const std::string& line : count_trend_lines(analysis.counts))
      table.push_back(line);
    for (const std::string& n : analysis.notes)
      table.push_back("note: " + n);
  }
  print_study_result(json, output, folder,
                     {analysis.runs, analysis.failed, analysis.unconverged, analysis.notes},
                     outcome, lines, table, {{"counts", count_trends_json(analysis.counts)}});
}

} // namespace

ConvergeCommand::ConvergeCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "converge",
      "Strain-rate convergence: DEM at several rates (in one or both damping "
      "regimes) and FIRE, per seed on the same initial disks (spheres in 3D); fits phi_J(rate) "
      "towards a rate-zero limit and states DEM against FIRE per transition.");
  command_->allow_extras();
  command_->add_option("--seeds", seeds_, "seeds as numbers and ranges, e.g. 1-3 or 1,4,7-9")
      ->capture_default_str();
  command_
      ->add_option("--rates", rates_,
                   "DEM peak strain rates eps_dot t_c, comma-separated, each in (0, 0.1]")
      ->capture_default_str();
  command_->add_option("--damping", damping_, "DEM damping regimes: paper, overdamped or both")
      ->capture_default_str();
  command_
      ->add_option("-o,--output", output_,
                   "the study's HDF5 file; finished runs are kept in OUTPUT.parts/")
      ->required();
  command_->add_option("--report", report_,
                       "the report folder (default: OUTPUT without its extension, e.g. conv/ "
                       "for conv.h5)");
  command_
      ->add_option("--jobs", jobs_,
                   "runs at a time, 1 to 1024 (default: the CPUs this process may use, divided "
                   "by --threads)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}));
  add_threads_option(*command_, threads_, "each run");
  add_force_flag(*command_, force_);
  command_->add_flag("--resume", resume_,
                     "reuse the finished runs in OUTPUT.parts/ (and replace OUTPUT): "
                     "run only what is missing");
  command_
      ->add_option("--tolerance", tolerance_,
                   "|DEM - FIRE| below this counts as agreement even where the seed errors are "
                   "smaller (> 0)")
      ->capture_default_str();
  command_->add_flag("--json", json_, "print one JSON object on stdout instead of the table");
  command_->add_flag("--quiet", quiet_, "no progress lines on stderr");
  add_figure_format_option(*command_, format_);
  command_->footer(
      "Every other option is a 'bijam run' option (bijam run --help): the composition "
      "(--delta and --xs or --fn, -N, or --init), --contact, branch limits, thresholds; FIRE "
      "options go to the FIRE runs only and DEM options to the DEM runs only. Exit status: 0 "
      "done; 2 bad input (one line on stderr, nothing written); 3 done, but some run failed or "
      "did not converge (said in the table, OUTPUT and the report); 1 any other failure.");
}

int ConvergeCommand::execute() const {
  // Everything is checked before the first run starts.
  const FigureFormat format = figure_format_option(format_);
  const std::vector<std::uint64_t> seeds = parse_seeds(seeds_);
  const std::vector<Rate> rates = parse_rates(rates_);
  const std::vector<std::string> dampings = parse_dampings(damping_);
  if (!(tolerance_ > 0.0) || !std::isfinite(tolerance_))
    bad(fmt::format("--tolerance = {} must be a positive number", tolerance_));
  const std::size_t jobs = jobs_with_threads(jobs_, threads_);
  const PassThrough pass = split_run_options(command_->remaining());
  ConvergeTasks batch = converge_tasks(pass, seeds, rates, dampings);
  // Not in a task's arguments: the part names (their hash) and the study stay the same for any T.
  for (BatchTask& t : batch.tasks)
    t.spec.threads = threads_;

  const std::vector<std::string> inputs = option_values(pass.common, "--init");
  if (resume_ && is_convergence_file(output_))
    check_convergence_resume(output_, pass, batch.tasks.front().spec.request, seeds, rates,
                             dampings);
  // Held to the end: a second converge (or --resume) of this output is refused.
  const StudyDriver driver({output_, OutputKind::Convergence, inputs, force_, resume_, report_,
                            convergence_report_marker});
  const fs::path& folder = driver.report_folder();
  const BatchOutcome outcome = driver.run(batch.tasks, jobs, "converge", quiet_);

  const std::vector<ConvergenceRun> runs = convergence_runs(batch, outcome);
  const ConvergenceStudy study =
      convergence_study(batch, pass, seeds, rates, dampings,
                        fmt::format("bijam converge --seeds {} --rates {} --damping {} -o {}",
                                    seeds_, rates_, damping_, output_));
  ConvergenceOptions options;
  options.tolerance = tolerance_;
  const ConvergenceAnalysis analysis = analyse_convergence(study, runs, options);
  write_convergence_file(output_, study, runs, analysis, options);
  write_convergence_report(folder, output_, study, analysis, options, format);
  print_convergence(json_, output_, folder, analysis, outcome);
  return analysis.failed + analysis.unconverged > 0 ? 3 : 0;
}

} // namespace bijam::app
