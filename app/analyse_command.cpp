#include "app/analyse_command.hpp"

#include "app/analysis_summary_text.hpp"
#include "app/output_flags.hpp"
#include "app/output_rule.hpp"
#include "app/state_input.hpp"
#include "app/summary.hpp"
#include "backbone/packing_analysis.hpp"
#include "backbone/transitions.hpp"
#include "fire/minimiser.hpp"
#include "fire/relax_packing.hpp"
#include "io/analysis_file.hpp"
#include "io/configuration_io.hpp"
#include "io/input_file.hpp"
#include "packing/coincident_disks.hpp"
#include "packing/composition.hpp"
#include "packing/contact_law.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "packing/provenance.hpp"
#include "packing/sha256.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bijam::app {

namespace {

struct Input {
  Packing packing;
  std::string format;        // what the file was read as
  std::string contact;       // the law it was made with, if a bijam state
  double length_scale = 1.0; // lengths were multiplied by this
};

std::string format_of(const std::string& path) {
  if (const auto by_extension = configuration_format_from_extension(path))
    return *by_extension;
  return "configuration (format read from its content)";
}

Input read_input(const std::string& path, const std::string& state, const CLI::Option* task_opt,
                 std::size_t task) {
  require_regular_file(path, "packing");
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    record_input_file(std::filesystem::absolute(path).string(), sha256_hex(bytes.str()));
  }
  Input in;
  if (has_hdf5_signature(path)) {
    NamedState s = read_named_state(path, state, task_opt, task);
    in.packing = std::move(s.state.packing);
    in.contact = s.contact;
    in.format = fmt::format("bijam state {}", s.name);
    return in;
  }
  if (!state.empty())
    throw InputError(fmt::format("--state applies to a bijam HDF5 file; {} is a configuration "
                                 "file, which holds one state",
                                 path));
  if (task_opt->count() != 0)
    throw InputError(fmt::format("--task applies to a sweep file; {} is not one", path));
  ReadConfiguration c = read_configuration_file(path);
  in.packing = std::move(c.packing);
  in.length_scale = c.length_scale;
  in.format = format_of(path);
  return in;
}

// Disks or spheres, as the file holds them.
void check_packing(const Packing& p, const std::string& path) {
  const std::string nouns = particle_noun(p.dimension);
  const std::string noun = nouns.substr(0, nouns.size() - 1);
  if (p.size() < 2)
    throw InputError(
        fmt::format("{} holds {} {}: a packing needs at least 2", path, p.size(), noun));
  if (p.size() > max_disks)
    throw InputError(fmt::format("{} holds {} {}: bijam allocates at most {}", path, p.size(),
                                 nouns, max_disks));
  if (const auto pair = coincident_disks(p, coincidence_distance))
    throw InputError(fmt::format("{}: {} {} and {} sit at the same point (centres closer than "
                                 "{} d_L): the force between them has no direction",
                                 path, nouns, pair->first + 1, pair->second + 1,
                                 coincidence_distance));
}

nlohmann::ordered_json summary_json(const Summary& summary) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  add_summary_values(j, summary);
  return j;
}

} // namespace

AnalyseCommand::AnalyseCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "analyse",
      "Analyse a packing you already have: contacts, Z, rattlers, the backbone under both "
      "rules with its classes, n_L and n_S (of each species and of all particles), the virial "
      "pressure and Maxwell's isostaticity count; nothing is moved unless --minimise.");
  command_
      ->add_option("input", input_,
                   "a LAMMPS data file or dump, an extended XYZ file (lengths are rescaled to "
                   "d_L = 1), or a bijam run, sweep (with --task) or analysis file")
      ->required();
  command_->add_option("--state", state_,
                       "for a bijam file: J1 or J2 of a run (default J1), input or minimised "
                       "of an analysis file (default: its last)");
  task_opt_ = add_task_option(*command_, task_);
  contact_opt_ =
      command_->add_option("--contact", contact_,
                           "contact law the forces follow: " + ContactLaws::names_text() +
                               " (default: a bijam state's own law, else " + contact_ + ")");
  command_
      ->add_option("--backbone", rule_,
                   "rule of the stored class and the first column: pruned (the rigid "
                   "cluster, k = 3 core for disks, k = 4 for spheres) or paper (Z >= 4 for "
                   "disks, Z >= 5 for spheres); both are always measured")
      ->capture_default_str();
  command_
      ->add_option("--energy-threshold", energy_threshold_,
                   "energy per particle above which the state counts as rigid (jammed), > 0")
      ->capture_default_str();
  command_->add_flag("--minimise", minimise_,
                     "relax the packing at fixed box first (the FIRE backend's minimisation) and "
                     "analyse both states, as read and minimised");
  minimiser_opt_ = command_
                       ->add_option("--minimiser", minimiser_,
                                    "minimiser of --minimise: " +
                                        fmt::format("{}", fmt::join(minimiser_names(), ", ")))
                       ->capture_default_str();
  add_output_flags(*command_, output_flags_);
  command_->add_option("-o,--output", output_,
                       "an HDF5 analysis file to write (bijam render and bijam export read it)");
  add_force_flag(*command_, force_);
  command_->footer("Exit status: 0 analysed; 2 bad input (one line on stderr, nothing written); "
                   "3 analysed, but the minimisation did not converge.");
}

int AnalyseCommand::execute() const {
  const BackboneRule rule = backbone_rule_names.parse(rule_, "--backbone");
  if (!(energy_threshold_ > 0.0 && std::isfinite(energy_threshold_)))
    throw InputError(
        fmt::format("--energy-threshold = {} must be a positive finite number", energy_threshold_));
  if (minimiser_opt_->count() && !minimise_)
    throw InputError("--minimiser applies with --minimise; add --minimise or leave it out");
  if (minimise_)
    (void)make_minimiser(minimiser_); // an unknown name fails before any work
  if (!output_.empty())
    check_output(output_, OutputKind::Analysis, {input_}, force_);

  Input in = read_input(input_, state_, task_opt_, task_);
  check_packing(in.packing, input_);
  const std::string contact = contact_opt_->count() || in.contact.empty() ? contact_ : in.contact;
  const ContactLaw law = contact_law_from_name(contact);
  NetworkOptions network;
  network.rule = rule;

  AnalysisRecord record;
  record.input = input_;
  record.input_format = in.format;
  record.contact = contact;
  record.rule = rule_;
  record.length_scale = in.length_scale;
  AnalysedState read;
  read.name = "input";
  read.analysis = analyse_packing(in.packing, law, network, energy_threshold_);
  record.states.push_back(std::move(read));
  bool converged = true;
  if (minimise_) {
    Packing relaxed = in.packing;
    const RelaxReport r = relax_packing(relaxed, law, minimiser_, energy_threshold_);
    AnalysedState m;
    m.name = "minimised";
    m.analysis = analyse_packing(relaxed, law, network, energy_threshold_);
    m.minimiser = minimiser_;
    m.minimiser_converged = r.converged;
    m.force_evaluations = r.force_evaluations;
    converged = r.converged;
    record.states.push_back(std::move(m));
  }
  if (!output_.empty())
    write_analysis_file(output_, record);

  {
    nlohmann::ordered_json j;
    j["input"] = record.input;
    j["input_format"] = record.input_format;
    j["length_scale"] = record.length_scale;
    j["contact"] = record.contact;
    j["output"] =
        output_.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(output_);
    nlohmann::ordered_json states = nlohmann::ordered_json::object();
    for (const AnalysedState& s : record.states)
      states[s.name] = summary_json(analysis_summary(s, contact));
    j["states"] = states;
    print_result(output_flags_,
                 analysis_summary_text(record) +
                     (output_.empty() ? "" : fmt::format("wrote {}\n", output_)),
                 j);
  }
  return converged ? 0 : 3;
}

} // namespace bijam::app
