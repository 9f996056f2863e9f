#include "app/export_command.hpp"

#include "app/output_flags.hpp"
#include "app/output_rule.hpp"
#include "io/atomic_file.hpp"
#include "io/configuration_formats.hpp"
#include "io/configuration_io.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"

#include <fmt/format.h>
#include <iostream>

namespace bijam::app {

ExportCommand::ExportCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "export", "Write a stored state of a run (J1 or J2) as a LAMMPS dump, a LAMMPS data file "
                "or extended XYZ, with radius, Z and class columns (OVITO reads them all).");
  command_
      ->add_option("run", input_,
                   "the run's HDF5 file (bijam run -o), a sweep file with --task, or an "
                   "analysis file (bijam analyse -o)")
      ->required();
  task_opt_ = add_task_option(*command_, task_);
  command_->add_option("--state", state_,
                       "the state: J1 or J2 of a run (default J1); input or minimised of an "
                       "analysis file (bijam analyse -o; default: its last)");
  command_->add_option(
      "--format", format_,
      configuration_formats().names_text() +
          " (default: from the extension of -o: " + configuration_extensions_text() + ")");
  command_->add_option("-o,--output", output_, "the configuration file to write")->required();
  add_force_flag(*command_, force_);
  add_output_flags(*command_, output_flags_);
  command_->footer("Exit status: 0 written; 2 bad input (one line on stderr, nothing written).");
}

int ExportCommand::execute() const {
  std::string format;
  if (!format_.empty())
    format = configuration_format_from_name(format_);
  else if (const auto by_extension = configuration_format_from_extension(output_))
    format = *by_extension;
  else
    throw InputError(fmt::format("no --format given and the extension of '{}' names none: give "
                                 "--format {}",
                                 output_, configuration_formats().names_text()));
  check_output(output_, OutputKind::Configuration, {input_}, force_);
  const NamedState named = read_named_state(input_, state_, task_opt_, task_);
  const FullState& s = named.state;

  DiskLabels labels;
  labels.z = s.z;
  for (ParticleClass c : s.cls)
    labels.cls.push_back(static_cast<int>(c));
  labels.state = named.name;
  write_configuration_file(output_, s.packing, format, labels);
  print_result(output_flags_,
               fmt::format("wrote state {} of {} (N = {}, phi = {:.6f}) to {} as {}\n", named.name,
                           input_, s.packing.size(), s.packing.phi(), output_, format),
               {{"output", output_},
                {"format", format},
                {"input", input_},
                {"state", named.name},
                {"N", s.packing.size()},
                {"phi", s.packing.phi()}});
  return 0;
}

} // namespace bijam::app
