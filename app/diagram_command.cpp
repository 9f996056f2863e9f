#include "app/diagram_command.hpp"

#include "compare/diagram_report.hpp"
#include "io/hdf5_file.hpp"
#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/table_average.hpp"

#include <fmt/format.h>
#include <iostream>

namespace bijam::app {

DiagramCommand::DiagramCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "diagram", "The jamming diagram of a sweep: interpolated phi_J surface, maps, the "
                 "emerging point, minima, Furnas limits and f_n table, as report.md with "
                 "gnuplot figures (PNG), data files and scripts.");
  command_->add_option("sweep", input_, "a sweep file (bijam sweep / bijam merge)")->required();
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
  command_->footer("Exit status: 0 report written; 2 bad input or gnuplot missing or failing, "
                   "nothing written; 1 other failure.");
}

int DiagramCommand::execute() const {
  const SweepContents c = read_sweep_file(input_);
  DiagramInput in;
  in.source = input_;
  in.header = c.header;
  in.rows = c.rows.size();
  in.points = average_over_realisations(c.rows);
  try {
    const Grid grid = parse_grid(c.header.grid_text, c.header.grid_path);
    in.axis = grid.composition_key == "fn" ? CompositionAxis::Fn : CompositionAxis::Xs;
    for (const auto& [key, value] : grid.options)
      if (key == "backbone" && value == "paper")
        in.backbone = "backbone (Z >= 4)";
  } catch (const InputError&) {
    in.axis = infer_axis(in.points);
  }
  {
    // The stored runs, re-analysed under every definition for the sensitivity table.
    std::vector<RunResult> runs;
    try {
      for (const TableRow& row : c.rows)
        if (row.status != "failed")
          runs.push_back(read_sweep_run(input_, row.task));
    } catch (const InputError& e) {
      // A sweep written with --no-traces keeps only its table; say so, and say it
      // for any other reason the runs cannot be read, rather than drop the table.
      runs.clear();
      std::cerr << "diagram: no definition-sensitivity table: the sweep's runs cannot be read ("
                << e.what() << ")\n";
    }
    if (!runs.empty())
      in.sensitivity = definition_sensitivity(runs, in.axis);
  }
  {
    const hdf5::File f = hdf5::File::open(input_);
    if (f.has_attribute("version"))
      in.sweep_version = f.get_string("version");
  }

  DiagramOptions opt;
  opt.output = output_;
  opt.phi_mono = phi_mono_;
  opt.gnuplot = gnuplot_;
  opt.resolution = resolution_;
  const DiagramSummary s = write_diagram_report(in, opt);
  std::cout << fmt::format("{}: report.md and {} figures ({} interpolation)\n", s.folder,
                           s.figures.size(), s.interpolation);
  for (const std::string& line : s.lines)
    std::cout << "  " << line << '\n';
  return 0;
}

} // namespace bijam::app
