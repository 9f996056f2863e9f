#include "app/run_command.hpp"

#include "app/interrupt_handler.hpp"
#include "app/output_rule.hpp"
#include "app/plain_numbers.hpp"
#include "app/progress_printer.hpp"
#include "app/summary.hpp"
#include "app/threads_option.hpp"
#include "app/unknown_option.hpp"
#include "backends/backend_registry.hpp"
#include "io/atomic_file.hpp"
#include "io/configuration_io.hpp"
#include "io/run_record.hpp"
#include "packing/coincident_disks.hpp"
#include "packing/composition.hpp"
#include "packing/contact_law.hpp"
#include "packing/error.hpp"
#include "packing/provenance.hpp"
#include "packing/sha256.hpp"
#include "protocol/protocol_run.hpp"

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace bijam::app {

namespace {

[[noreturn]] void bad(const std::string& what) {
  throw InputError(what);
}

// ---- interruption -------------------------------------------------------------

// The temporary an interrupted write would leave; a fixed buffer because a signal
// handler may touch nothing that allocates.
char pending_temp[4096] = {0};

extern "C" void on_signal(int sig) {
  if (pending_temp[0])
    ::unlink(pending_temp);
  const char* msg = sig == SIGINT ? "bijam: interrupted (SIGINT); no output written\n"
                                  : "bijam: terminated (SIGTERM); no output written\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, std::strlen(msg));
  (void)ignored;
  ::_exit(128 + sig);
}

// Nothing reaches `output` before the run has finished (write_run_file builds a
// temporary and renames it), so a signal only has the temporary to clean up.
void guard_output(const std::string& output) {
  const std::string tmp = output.empty() ? std::string() : temporary_path(output);
  if (tmp.size() >= sizeof pending_temp)
    bad(fmt::format("the output path is too long ({} characters)", output.size()));
  std::memcpy(pending_temp, tmp.c_str(), tmp.size() + 1);
  on_interrupt(on_signal);
}

void release_output() {
  pending_temp[0] = '\0';
}

// "fire (quasi-static ...), dem (...)" and "1 for fire, 3 for dem", for --help.
std::string backends_help() {
  std::string out;
  for (const Backend* b : backends())
    out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", b->name, b->summary);
  return out;
}

std::string default_persistences() {
  std::string out;
  for (const Backend* b : backends())
    out += fmt::format("{}{} for {}", out.empty() ? "" : ", ", b->default_persistence, b->name);
  return out;
}

} // namespace

// ---- options ------------------------------------------------------------------

RunOptions::RunOptions(CLI::App& cmd) {
  RunRequest& rq = defaults_;
  ns_fraction_ = ns_normalisation_names.name(rq.locator.ns_of_all);

  const char* composition = "Composition";
  const char* protocol = "Protocol";
  const char* analysis = "Backbone and transitions";

  dimension_opt_ = cmd.add_option("--dimension", dimension_,
                                  "2: disks in a periodic square, 3: spheres in a periodic cube "
                                  "(X_S then by volume, N_S delta^3 / (N_L + N_S delta^3))")
                       ->capture_default_str()
                       ->group(composition);
  delta_opt_ = cmd.add_option("--delta", delta_, "size ratio r_S / r_L, in (0, 1]; required")
                   ->group(composition);
  xs_opt_ = cmd.add_option("--xs", xs_,
                           "small-particle area fraction X_S = N_S delta^2 / (N_L + N_S delta^2) "
                           "(volume fraction, delta^3, for spheres), in [0, 1]; give exactly one "
                           "of --xs, --fn")
                ->group(composition);
  fn_opt_ = cmd.add_option("--fn", fn_, "small-particle number fraction f_n = N_S / N, in [0, 1]")
                ->group(composition);
  n_opt_ = cmd.add_option("-N", n_, "number of disks (spheres in 3D), at least 2")
               ->capture_default_str()
               ->group(composition);
  init_opt_ = cmd.add_option("--init", init_,
                             "start from this configuration instead of a random one: extended "
                             "XYZ, LAMMPS data (atom_style sphere) or LAMMPS dump; its box, "
                             "positions and two radii give delta and the composition (so no "
                             "--delta, --xs, --fn, -N), lengths are rescaled to d_L = 1 and the "
                             "packing affinely to --phi-init")
                  ->group(composition);
  seed_ = std::to_string(rq.seed);
  cmd.add_option("--seed", seed_, "seed of the random initial configuration, 0 to 2^64 - 1")
      ->type_name("UINT")
      ->capture_default_str()
      ->group(composition);

  cmd.add_option("--backend", backend_, backends_help())->capture_default_str()->group(protocol);
  cmd.add_option("--contact", contact_, "contact law: " + ContactLaws::names_text())
      ->capture_default_str()
      ->group(protocol);
  cmd.add_option("--phi-init", rq.phi_init,
                 "packing fraction of the random start (overlaps allowed)")
      ->capture_default_str()
      ->group(protocol);
  phi0_opt_ = cmd.add_option("--phi0", rq.phi0,
                             fmt::format("packing fraction the branches start from ({} for "
                                         "--dimension 3)",
                                         RunRequest::sphere_phi0))
                  ->capture_default_str()
                  ->group(protocol);
  phi_max_opt_ = cmd.add_option("--phi-max", rq.phi_max,
                                fmt::format("densest packing fraction ({} for --dimension 3); "
                                            "needs 0 < phi-init < phi0 < phi-max < 1",
                                            RunRequest::sphere_phi_max))
                     ->capture_default_str()
                     ->group(protocol);
  cmd.add_option("--skin", rq.skin, "Verlet skin in d_L (0: a quarter of the small diameter)")
      ->capture_default_str()
      ->group(protocol);

  cmd.add_option(
         "--backbone", backbone_,
         "backbone rule: pruned (iterative removal of Z < 3 for disks, Z < 4 for spheres: the "
         "rigid cluster) or paper (Z >= 4 for disks, Z >= 5 for spheres)")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--ns-threshold", rq.locator.ns_threshold,
                 "n_S* that marks the second transition, in (0, 1]")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--ns-fraction", ns_fraction_,
                 "the n_S that --ns-threshold applies to: species (N_S^c / N_S) or all "
                 "(N_S^c / N, as the paper's SM writes it)")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--contact-floor", rq.network.contact_energy_floor,
                 "a pair counts as a contact only above this elastic energy (>= 0)")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--min-gap", rq.locator.min_gap,
                 "phi_J2 must lie this far above phi_J1 to count as a second transition (>= 0)")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--min-rise", rq.locator.min_rise,
                 "n_S (as --ns-fraction) must rise this much from phi_J1 to phi_J2 for a second "
                 "transition, in [0, 1]")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--min-nl", rq.locator.min_nl,
                 "rigid only when at least this fraction of the large particles is in the "
                 "backbone (the midpoint of the n_L jump; small ones without large ones), "
                 "in [0, 1]")
      ->capture_default_str()
      ->group(analysis);
  cmd.add_option("--ns1-window", rq.locator.ns1_window,
                 "n_S at phi_J1 (for the second-transition rule) is the median over [phi_J1, "
                 "phi_J1 + this], in [0, 0.05]")
      ->capture_default_str()
      ->group(analysis);
  persistence_opt_ =
      cmd.add_option("--persistence", persistence_,
                     fmt::format("consecutive unjammed states that end the rigid stretch (>= 1; "
                                 "default {})",
                                 default_persistences()))
          ->group(analysis);

  // Each backend's own options, in its own group.
  for (const Backend* b : backends())
    backends_.push_back({b, b->add_options ? b->add_options(cmd) : nullptr});
}

std::string RunOptions::backend_of(const CLI::Option* o) const {
  for (const auto& [backend, options] : backends_)
    if (options)
      for (const CLI::Option* own : options->options())
        if (own == o)
          return backend->name;
  return {};
}

RunSpec RunOptions::spec() const {
  RunSpec s;
  s.request = defaults_;
  RunRequest& rq = s.request;

  const Backend& chosen = find_backend(backend_);
  s.backend = chosen.name;
  const BackendOptions* own = nullptr;
  for (const auto& [backend, options] : backends_) {
    if (backend == &chosen) {
      own = options.get();
      continue;
    }
    if (options)
      for (const CLI::Option* o : options->options())
        if (o->count() > 0)
          bad(fmt::format("{} applies to --backend {} only, not to --backend {}", o->get_name(),
                          backend->name, backend_));
  }

  rq.contact = contact_law_from_name(contact_);
  rq.network.rule = backbone_rule_names.parse(backbone_, "backbone rule");
  rq.locator.ns_of_all = ns_normalisation_names.parse(ns_fraction_, "--ns-fraction");

  if (!valid_dimension(dimension_))
    bad(fmt::format("--dimension = {} is not allowed: 2 (disks) or 3 (spheres)", dimension_));
  const bool from_file = init_opt_->count() > 0;
  if (from_file)
    for (const CLI::Option* o : {delta_opt_, xs_opt_, fn_opt_, n_opt_, dimension_opt_})
      if (o->count() > 0)
        bad(fmt::format("{} and --init both given: with --init the composition comes from the "
                        "file's disks",
                        o->get_name()));
  if (delta_opt_->count() == 0 && !from_file)
    bad("--delta is required: the size ratio r_S / r_L, in (0, 1]");
  if (xs_opt_->count() > 0 && fn_opt_->count() > 0)
    bad("--xs and --fn both given: give the composition as exactly one of them");
  if (xs_opt_->count() == 0 && fn_opt_->count() == 0 && !from_file)
    bad("no composition given: give exactly one of --xs (small-disk area fraction X_S) or --fn "
        "(number fraction N_S / N)");
  {
    // CLI11 would wrap "-1" round to 2^64 - 1 for an unsigned option; a seed
    // that is not what was typed must not pass.
    std::uint64_t seed = 0;
    const char* end = seed_.data() + seed_.size();
    const auto [ptr, ec] = std::from_chars(seed_.data(), end, seed);
    if (seed_.empty() || ec != std::errc() || ptr != end)
      bad(fmt::format("--seed '{}' is not a whole number from 0 to 2^64 - 1", seed_));
    rq.seed = seed;
  }
  if (n_ < 2)
    bad(fmt::format("N = {} is too small: N must be at least 2", n_));
  if (n_ > static_cast<std::int64_t>(max_disks))
    bad(fmt::format("N = {} is more disks than bijam allocates: N must be at most {}", n_,
                    max_disks));
  const auto n = static_cast<std::size_t>(n_);
  init_note_.clear();
  if (from_file) {
    // A device or fifo (/dev/zero) never ends; a configuration is a file.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(init_, ec))
      bad(fmt::format("--init {}: {}", init_,
                      std::filesystem::exists(init_, ec)
                          ? "not a regular file; give an extended XYZ, LAMMPS data or dump file"
                          : "no such file"));
    ReadConfiguration c = read_configuration_file(init_);
    {
      std::ifstream in(init_, std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      record_input_file(std::filesystem::absolute(init_).string(), sha256_hex(bytes.str()));
    }
    rq.composition = composition_of(c.packing);
    if (rq.composition.total() < 2)
      bad(fmt::format("{} holds {} {}: a packing needs at least 2", init_, rq.composition.total(),
                      particle_noun(c.packing.dimension)));
    if (rq.composition.total() > max_disks)
      bad(fmt::format("{} holds {} {}: bijam allocates at most {}", init_, rq.composition.total(),
                      particle_noun(c.packing.dimension), max_disks));
    if (const auto pair = coincident_disks(c.packing, coincidence_distance))
      bad(fmt::format("{}: {} {} and {} sit at the same point (centres closer than {} d_L): "
                      "the force between them has no direction; give distinct centres",
                      init_, particle_noun(c.packing.dimension), pair->first + 1, pair->second + 1,
                      coincidence_distance));
    if (c.length_scale != 1.0)
      init_note_ = fmt::format("{}: large diameter {}, lengths rescaled by {} to d_L = 1", init_,
                               1.0 / c.length_scale, c.length_scale);
    rq.initial = std::move(c.packing);
  } else {
    rq.composition = xs_opt_->count() > 0 ? composition_from_xs(delta_, xs_, n, dimension_)
                                          : composition_from_fn(delta_, fn_, n, dimension_);
  }

  if (rq.composition.dimension == 3) {
    if (phi0_opt_->count() == 0)
      rq.phi0 = RunRequest::sphere_phi0;
    if (phi_max_opt_->count() == 0)
      rq.phi_max = RunRequest::sphere_phi_max;
  }
  check_phi_order(rq); // --phi-init, --phi0, --phi-max
  // The Verlet skin is a fraction of a diameter; beyond one the list holds the box.
  if (!(rq.skin >= 0.0 && rq.skin <= 1.0))
    bad(fmt::format("--skin = {} must lie in [0, 1] d_L (0 chooses it)", rq.skin));
  if (!(rq.locator.ns_threshold > 0.0 && rq.locator.ns_threshold <= 1.0))
    bad(fmt::format("--ns-threshold = {} is outside (0, 1]", rq.locator.ns_threshold));
  if (!(rq.network.contact_energy_floor >= 0.0))
    bad(fmt::format("--contact-floor = {} must be at least 0", rq.network.contact_energy_floor));
  if (!(rq.locator.min_gap >= 0.0))
    bad(fmt::format("--min-gap = {} must be at least 0", rq.locator.min_gap));
  if (!(rq.locator.min_rise >= 0.0 && rq.locator.min_rise <= 1.0))
    bad(fmt::format("--min-rise = {} must lie in [0, 1]", rq.locator.min_rise));
  if (!(rq.locator.min_nl >= 0.0 && rq.locator.min_nl <= 1.0))
    bad(fmt::format("--min-nl = {} must lie in [0, 1]", rq.locator.min_nl));
  if (!(rq.locator.ns1_window >= 0.0 && rq.locator.ns1_window <= 0.05))
    bad(fmt::format("--ns1-window = {} must lie in [0, 0.05]", rq.locator.ns1_window));
  if (persistence_opt_->count() > 0 && (persistence_ < 1 || persistence_ > 1'000'000))
    bad(fmt::format("--persistence = {} must lie in [1, 1000000]", persistence_));

  std::optional<std::size_t> persistence;
  if (persistence_opt_->count() > 0)
    persistence = static_cast<std::size_t>(persistence_);
  if (own)
    s.settings = own->settings(rq, persistence);
  else if (persistence)
    rq.locator.persistence = *persistence;
  return s;
}

RunSpec run_spec_from_arguments(const std::vector<std::string>& arguments) {
  // The threads of a run are not what it computes: a grid's [options] (hashed into the grid's
  // identity) or a study's run options (hashed into its part names) may not carry them.
  for (const std::string& a : arguments)
    if (a == "--threads" || a.rfind("--threads=", 0) == 0)
      throw InputError("--threads is not a run option here: it sets how each run is executed, "
                       "not what it computes, so it stays out of grid files and run options; "
                       "pass --threads to bijam sweep, converge or scaling instead");
  CLI::App parser("bijam run options", "bijam run");
  RunOptions options(parser);
  require_plain_numbers(parser);
  // CLI11 consumes a vector from the back.
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try {
    parser.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      const std::string m = unknown_option_message(parser, arguments, "bijam run");
      if (!m.empty())
        throw InputError(m);
    }
    throw InputError(fmt::format("{}; see 'bijam run --help' for the options", e.what()));
  }
  return options.spec();
}

// ---- bijam run ----------------------------------------------------------------

RunCommand::RunCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "run", "Locate the jamming transitions of one packing (fire: quasi-static compress and "
             "minimise; dem: the paper's four-stage dynamic protocol).");
  options_ = std::make_unique<RunOptions>(*command_);
  // How the run is executed, not what it computes: not a RunOptions option, so a grid's
  // [options] and a study's pass-through options cannot give it (run_spec_from_arguments).
  add_threads_option(*command_, threads_, "this one run")->group("Execution");
  const char* output_group = "Output";
  output_opt_ =
      command_
          ->add_option("-o,--output", output_,
                       "write the run to this HDF5 file (nothing is written unless given)")
          ->group(output_group);
  command_->add_flag("--json", json_, "print one JSON object on stdout instead of the summary")
      ->group(output_group);
  command_->add_flag("--quiet", quiet_, "no progress lines on stderr")->group(output_group);
  add_force_flag(*command_, force_);
  command_->footer(
      "Exit status: 0 done; 2 bad input (one line on stderr, nothing written); 3 done, but some "
      "minimisation or stage did not converge (said so in the summary, JSON and file); 1 any "
      "other failure; 130 / 143 interrupted by SIGINT / SIGTERM (nothing written).");
}

int RunCommand::execute() const {
  RunSpec spec = options_->spec();
  check_run_threads(threads_);
  spec.threads = threads_;
  if (!quiet_ && !options_->init_note().empty())
    std::cerr << options_->init_note() << std::endl;
  if (output_opt_->count() > 0)
    check_output(output_, OutputKind::Run, {options_->init_path()}, force_);
  if (!quiet_)
    spec.request.progress = progress_printer();
  guard_output(output_);

  const RunResult result = bijam::execute(spec);
  if (!output_.empty())
    write_run_file(output_, result);
  release_output();

  if (json_)
    std::cout << json_summary(result, output_, {{"threads", threads_}}) << std::endl;
  else
    std::cout << human_summary(result, output_) << std::flush;
  return result.converged ? 0 : 3;
}

} // namespace bijam::app
