#include "app/analyse_command.hpp"
#include "app/compare_command.hpp"
#include "app/converge_command.hpp"
#include "app/diagram_command.hpp"
#include "app/equivalence_command.hpp"
#include "app/export_command.hpp"
#include "app/plain_numbers.hpp"
#include "app/reanalyse_command.hpp"
#include "app/render_command.hpp"
#include "app/run_command.hpp"
#include "app/scaling_command.hpp"
#include "app/sweep_commands.hpp"
#include "app/unknown_option.hpp"
#include "dem/instability.hpp"
#include "packing/error.hpp"
#include "packing/provenance.hpp"
#include "packing/version.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <new>
#include <string>
#include <vector>

namespace {

// Every failure is one line, so scripts and sweeps can log it as one record.
std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r')
      ch = ' ';
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

int fail(int status, const std::string& what) {
  std::fprintf(stderr, "bijam: %s\n", one_line(what).c_str());
  return status;
}

} // namespace

int main(int argc, char** argv) {
  bijam::record_command_line(argc, argv);
  CLI::App app("bijam: both jamming transitions of 2D bidisperse disk packings", "bijam");
  app.set_version_flag("--version", bijam::version);
  app.require_subcommand(1);
  app.footer("Run 'bijam <command> --help' for a command's options. Exit status: 0 done, 1 "
             "failure, 2 bad input, 3 done but not converged.");
  bijam::app::RunCommand run(app);
  bijam::app::SweepCommand sweep(app);
  bijam::app::MergeCommand merge(app);
  bijam::app::TableCommand table(app);
  bijam::app::DiagramCommand diagram(app);
  bijam::app::ExportCommand export_command(app);
  bijam::app::RenderCommand render(app);
  bijam::app::ConvergeCommand converge(app);
  bijam::app::ScalingCommand scaling(app);
  bijam::app::CompareCommand compare(app);
  bijam::app::ReanalyseCommand reanalyse(app);
  bijam::app::EquivalenceCommand equivalence(app);
  bijam::app::AnalyseCommand analyse(app);
  // After every command, so that none of their numeric options escapes the rule.
  bijam::app::require_plain_numbers(app);

  std::string commands;
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
    known = known || sub->get_name() == argv[1];
  }
  // CLI11 would call an unknown command a missing one.
  if (!known)
    return fail(2, std::string("unknown command '") + argv[1] + "'; commands are: " + commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive as "errors" with exit code 0.
    if (e.get_exit_code() == 0)
      return app.exit(e);
    std::string what = e.what();
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) && !parsed.empty()) {
      const std::string m = bijam::app::unknown_option_message(
          *parsed.front(), std::vector<std::string>(argv + 2, argv + argc),
          "bijam " + parsed.front()->get_name());
      if (!m.empty())
        return fail(2, m);
    }
    if (parsed.empty())
      what += "; commands are: " + commands;
    return fail(2, what + "; see 'bijam --help' and 'bijam run --help' for what is allowed");
  }

  try {
    if (run.command()->parsed())
      return run.execute();
    if (sweep.command()->parsed())
      return sweep.execute();
    if (merge.command()->parsed())
      return merge.execute();
    if (table.command()->parsed())
      return table.execute();
    if (diagram.command()->parsed())
      return diagram.execute();
    if (export_command.command()->parsed())
      return export_command.execute();
    if (render.command()->parsed())
      return render.execute();
    if (converge.command()->parsed())
      return converge.execute();
    if (scaling.command()->parsed())
      return scaling.execute();
    if (compare.command()->parsed())
      return compare.execute();
    if (reanalyse.command()->parsed())
      return reanalyse.execute();
    if (analyse.command()->parsed())
      return analyse.execute();
    if (equivalence.command()->parsed())
      return equivalence.execute();
    return fail(2, "no command given; commands are: " + commands);
  } catch (const bijam::InputError& e) {
    return fail(2, e.what());
  } catch (const bijam::DemInstability& e) {
    // The message already names the stage and phi.
    return fail(1, fmt::format("{}; a larger --dt-factor or a lower --rate may help", e.what()));
  } catch (const std::bad_alloc&) {
    return fail(1, "out of memory: the run needs more memory than this process may use (a "
                   "smaller -N, or fewer --jobs)");
  } catch (const std::filesystem::filesystem_error& e) {
    // One line naming the path and the reason, not the library's "filesystem error: ...".
    return fail(1, fmt::format("cannot use '{}': {}", e.path1().string(), e.code().message()));
  } catch (const std::exception& e) {
    return fail(1, std::string("error: ") + e.what());
  }
}
