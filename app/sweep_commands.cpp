#include "app/sweep_commands.hpp"

#include "app/interrupt_handler.hpp"
#include "app/output_flags.hpp"
#include "app/output_rule.hpp"
#include "app/progress_printer.hpp"
#include "app/run_command.hpp"
#include "app/study_driver.hpp"
#include "app/threads_option.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/merge.hpp"
#include "sweeps/shard.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/sweep_runner.hpp"
#include "sweeps/table_average.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

namespace bijam::app {

namespace {

// A number for people: empty where absent, never "nan".
std::string cell(double x, int digits = 6) {
  return std::isfinite(x) ? fmt::format("{:.{}g}", x, digits) : std::string();
}

nlohmann::json json_number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

void print_aligned(const std::vector<std::string>& header,
                   const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& r : rows)
      width[c] = std::max(width[c], r[c].size());
  }
  auto line = [&](const std::vector<std::string>& r) {
    std::string s;
    for (std::size_t c = 0; c < r.size(); ++c)
      s += fmt::format("{:>{}}{}", r[c], width[c], c + 1 < r.size() ? "  " : "");
    std::cout << s << '\n';
  };
  line(header);
  for (const auto& r : rows)
    line(r);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos)
    return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void print_csv(const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& r) {
    std::string s;
    for (std::size_t c = 0; c < r.size(); ++c)
      s += (c ? "," : "") + csv_field(r[c]);
    std::cout << s << '\n';
  };
  line(header);
  for (const auto& r : rows)
    line(r);
}

} // namespace

SweepCommand::SweepCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "sweep", "Run every packing of a grid file (TOML; see sweeps/*.toml), in parallel, "
               "resumable, and shardable for a job array.");
  command_->add_option("grid", grid_, "the grid file")->required();
  command_->add_option("-o,--output", output_, "the sweep's HDF5 file")->required();
  command_
      ->add_option("--jobs", jobs_,
                   "packings run at a time, 1 to 1024 (default: the CPUs this process may use, "
                   "divided by --threads)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}));
  add_threads_option(*command_, threads_, "each packing");
  command_->add_flag("--resume", resume_,
                     "continue the sweep already in OUTPUT: run exactly the packings it lacks");
  shard_opt_ = command_->add_option(
      "--shard", shard_,
      "run only part K of N (K/N, 1 <= K <= N): task i belongs to part "
      "(i mod N) + 1, tasks numbered delta-major, then composition, then seed");
  command_->add_flag("--no-traces", no_traces_,
                     "store only the table, not each run's traces and transition states");
  command_->add_flag("--quiet", quiet_, "no progress lines on stderr");
  command_->add_flag("--json", json_,
                     "print the summary as one JSON object on stdout (progress stays on stderr)");
  add_force_flag(*command_, force_);
  command_->footer("Exit status: 0 all packings done (failed ones are recorded in the table); "
                   "2 bad input, nothing written; 1 other failure.");
}

int SweepCommand::execute() const {
  const std::size_t jobs = jobs_with_threads(jobs_, threads_);
  const Grid grid = load_grid(grid_);
  SweepOptions opt;
  opt.output = output_;
  opt.jobs = jobs;
  opt.threads = threads_;
  opt.resume = resume_;
  opt.replace = force_;
  if (shard_opt_->count() > 0)
    opt.shard = parse_shard(shard_);
  opt.traces = !no_traces_;
  if (!force_ && std::filesystem::is_regular_file(output_) && !is_sweep_file(output_))
    throw InputError(
        fmt::format("{} exists and is not a bijam sweep file; choose another output", output_));
  check_output(output_, OutputKind::Sweep, {grid_}, force_);
  if (!quiet_)
    opt.progress = progress_printer();
  opt.on_count = count_for_interrupt;
  report_counts_on_interrupt("packings");
  const SweepReport r = run_sweep(grid, opt, run_spec_from_arguments);
  OutputFlags flags;
  flags.json = json_;
  // --quiet has always meant the progress lines alone; the summary stays.
  print_result(flags,
               fmt::format("{}: {} packings ({} already done, {} run now, {} failed) in {:.1f} s\n",
                           output_, r.tasks, r.already_done, r.ran, r.failed, r.wall_seconds),
               {{"output", output_},
                {"packings", r.tasks},
                {"already_done", r.already_done},
                {"ran", r.ran},
                {"failed", r.failed},
                {"wall_s", r.wall_seconds}});
  return 0;
}

MergeCommand::MergeCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "merge", "Merge sweep files of one grid (the shards of a job array) into one file.");
  command_->add_option("output", output_, "the merged file")->required();
  command_->add_option("inputs", inputs_, "sweep files of the same grid")->required();
  add_force_flag(*command_, force_);
  add_output_flags(*command_, output_flags_);
  command_->footer("Exit status: 0 merged (missing grid tasks are listed, not an error); 2 bad "
                   "input (inputs of different grids, a packing twice), nothing written.");
}

int MergeCommand::execute() const {
  for (const std::string& in : inputs_) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec))
      throw InputError(fmt::format("merge input '{}' is a folder; give sweep files", in));
    if (in.empty() || !std::filesystem::exists(in, ec))
      throw InputError(fmt::format("merge input '{}': no such file", in));
  }
  check_output(output_, OutputKind::Sweep, inputs_, force_);
  const MergeReport r = merge_sweeps(output_, inputs_);
  std::string text =
      fmt::format("{}: {} packings from {} file(s)", output_, r.rows, inputs_.size());
  if (!r.missing.empty()) {
    std::string list;
    for (std::size_t k = 0; k < r.missing.size() && k < 20; ++k)
      list += (k ? "," : "") + std::to_string(r.missing[k]);
    text += fmt::format("; {} grid task(s) missing: {}{}", r.missing.size(), list,
                        r.missing.size() > 20 ? ",..." : "");
  }
  print_result(output_flags_, text + '\n',
               {{"output", output_},
                {"packings", r.rows},
                {"inputs", inputs_},
                {"missing_tasks", r.missing}});
  return 0;
}

TableCommand::TableCommand(CLI::App& parent) {
  command_ = parent.add_subcommand("table", "Print the table of a sweep file.");
  command_->add_option("file", input_, "a sweep file (bijam sweep / bijam merge)")->required();
  auto* csv = command_->add_flag("--csv", csv_, "comma-separated values");
  command_->add_flag("--json", json_, "one JSON array of row objects")->excludes(csv);
  command_->add_flag("--average", average_,
                     "mean and standard deviation over the realisations of each grid point");
  command_->footer("Columns are the run summary's keys (bijam run --json), their units in the "
                   "sweep file's /table; a note on stderr counts the grid tasks missing. Exit "
                   "status: 0 printed; 2 bad input (not a sweep file, damaged).");
}

int TableCommand::execute() const {
  const SweepContents c = read_sweep_file(input_);
  {
    // On stderr, so the table itself stays what scripts parse.
    std::size_t expected = c.header.grid_tasks;
    if (c.header.shard.find('/') != std::string::npos) {
      const Shard shard = parse_shard(c.header.shard);
      expected = 0;
      for (std::size_t t = 0; t < c.header.grid_tasks; ++t)
        expected += shard.holds(t);
    }
    if (c.rows.size() < expected)
      std::cerr << fmt::format(
          "note: {} is incomplete: {} of its {} tasks{} missing; finish it "
          "with 'bijam sweep GRID -o {} --resume'{}\n",
          input_, expected - c.rows.size(), expected,
          c.header.shard == "all" || c.header.shard == "merged" ? std::string()
                                                                : " (shard " + c.header.shard + ")",
          input_, c.header.shard == "merged" ? " on each shard, then merge" : "");
    else if (!c.header.gathered)
      std::cerr << fmt::format(
          "note: {} is the running table of a sweep that did not finish: its runs were never "
          "gathered into it (the sweep was stopped, or its final write failed); they wait in "
          "{}.parts/, and 'bijam sweep GRID -o {} --resume' gathers them\n",
          input_, input_, input_);
  }
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  nlohmann::json array = nlohmann::json::array();
  if (average_) {
    header = {"backend", "contact", "N",      "delta",      "xs",     "fn",         "runs",
              "failed",  "two",     "phi_J1", "phi_J1_std", "phi_J2", "phi_J2_std", "n_L1",
              "n_S1",    "n_S2",    "dn_S",   "alpha1",     "alpha2"};
    for (const PointAverage& p : average_over_realisations(c.rows)) {
      rows.push_back(
          {p.backend, p.contact, std::to_string(p.n), cell(p.delta), cell(p.xs), cell(p.fn),
           std::to_string(p.runs), std::to_string(p.failed), std::to_string(p.two),
           p.phi_j1.count ? cell(p.phi_j1.mean, 7) : "",
           p.phi_j1.count > 1 ? cell(p.phi_j1.std, 3) : "",
           p.phi_j2.count ? cell(p.phi_j2.mean, 7) : "",
           p.phi_j2.count > 1 ? cell(p.phi_j2.std, 3) : "",
           p.n_l1.count ? cell(p.n_l1.mean, 4) : "", p.n_s1.count ? cell(p.n_s1.mean, 4) : "",
           p.n_s2.count ? cell(p.n_s2.mean, 4) : "", p.dn_s.count ? cell(p.dn_s.mean, 4) : "",
           p.alpha1.count ? cell(p.alpha1.mean, 3) : "",
           p.alpha2.count ? cell(p.alpha2.mean, 3) : ""});
      // One value has no spread: its std is absent (empty, null), not 0.
      auto stat = [](const PointAverage::Stat& s) {
        return s.count ? nlohmann::json{{"mean", s.mean},
                                        {"std", s.count > 1 ? nlohmann::json(s.std)
                                                            : nlohmann::json(nullptr)},
                                        {"count", s.count}}
                       : nlohmann::json(nullptr);
      };
      array.push_back({{"backend", p.backend},
                       {"contact", p.contact},
                       {"N", p.n},
                       {"delta", p.delta},
                       {"xs_requested", p.xs_requested},
                       {"xs", json_number(p.xs)},
                       {"fn", json_number(p.fn)},
                       {"runs", p.runs},
                       {"failed", p.failed},
                       {"two_transitions", p.two},
                       {"phi_J1", stat(p.phi_j1)},
                       {"phi_J2", stat(p.phi_j2)},
                       {"n_L1", stat(p.n_l1)},
                       {"n_S1", stat(p.n_s1)},
                       {"n_S2", stat(p.n_s2)},
                       {"dn_S", stat(p.dn_s)},
                       {"alpha1", stat(p.alpha1)},
                       {"alpha2", stat(p.alpha2)}});
    }
  } else {
    // A table of spheres has its `dimension` column; one of disks prints as before 3D.
    const std::vector<Column>& columns = table_columns(table_dimension(c.rows));
    for (const Column& col : columns)
      header.emplace_back(col.name);
    for (const TableRow& r : c.rows) {
      std::vector<std::string> line;
      nlohmann::json obj;
      for (const Column& col : columns) {
        const std::string name = col.name;
        if (name == "task") {
          line.push_back(std::to_string(r.task));
          obj[name] = r.task;
        } else if (name == "status" || name == "error") {
          const std::string& v = name == "status" ? r.status : r.error;
          line.push_back(v);
          obj[name] = v;
        } else if (col.kind == ColumnKind::UInt) {
          line.push_back(r.text(name));
          obj[name] = r.unsigned_number(name);
        } else if (col.kind == ColumnKind::Text) {
          line.push_back(r.text(name));
          obj[name] = r.find(name) && *r.find(name) ? nlohmann::json(r.text(name))
                                                    : nlohmann::json(nullptr);
        } else {
          const double x = r.number(name);
          line.push_back(col.kind == ColumnKind::Int && std::isfinite(x)
                             ? std::to_string(std::llround(x))
                             : cell(x, col.kind == ColumnKind::Double ? 10 : 6));
          obj[name] = col.kind == ColumnKind::Int && std::isfinite(x)
                          ? nlohmann::json(std::llround(x))
                          : json_number(x);
        }
      }
      rows.push_back(std::move(line));
      array.push_back(std::move(obj));
    }
  }
  if (json_)
    std::cout << array.dump() << '\n';
  else if (csv_)
    print_csv(header, rows);
  else
    print_aligned(header, rows);
  return 0;
}

} // namespace bijam::app
