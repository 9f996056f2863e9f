#include "app/command_line.hpp"

#include "app/plain_numbers.hpp"
#include "app/unknown_option.hpp"
#include "dem/instability.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <new>
#include <string>
#include <vector>

namespace bijam::app {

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

// The parse error as one line: an unknown option named as typed, with the closest one.
int parse_failure(const CLI::App& app, const CLI::ParseError& e, int argc, const char* const* argv,
                  const std::string& commands) {
  std::string what = e.what();
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) && !parsed.empty()) {
    const std::string m =
        unknown_option_message(*parsed.front(), std::vector<std::string>(argv + 2, argv + argc),
                               "bijam " + parsed.front()->get_name());
    if (!m.empty())
      return fail(2, m);
  }
  if (parsed.empty())
    what += "; commands are: " + commands;
  return fail(2, what + "; see 'bijam --help' and 'bijam run --help' for what is allowed");
}

int execute_chosen(const std::vector<std::unique_ptr<Command>>& built,
                   const std::string& commands) {
  try {
    for (const std::unique_ptr<Command>& c : built)
      if (c->command()->parsed())
        return c->execute();
    return fail(2, "no command given; commands are: " + commands);
  } catch (const InputError& e) {
    return fail(2, e.what());
  } catch (const DemInstability& e) {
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

} // namespace

int run_command_line(int argc, const char* const* argv, std::span<const CommandFactory> commands) {
  CLI::App app(
      "bijam: both jamming transitions of bidisperse packings, disks in 2D and spheres in 3D",
      "bijam");
  app.set_version_flag("--version", version);
  app.require_subcommand(1);
  app.footer("Run 'bijam <command> --help' for a command's options. Exit status: 0 done, 1 "
             "failure, 2 bad input, 3 done but not converged.");
  std::vector<std::unique_ptr<Command>> built;
  for (CommandFactory make : commands)
    built.push_back(make(app));
  // Once every command is built, so that none of their numeric options escapes the rule.
  require_plain_numbers(app);

  std::string names;
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || sub->get_name() == argv[1];
  }
  // CLI11 would call an unknown command a missing one.
  if (!known)
    return fail(2, std::string("unknown command '") + argv[1] + "'; commands are: " + names);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive as "errors" with exit code 0.
    if (e.get_exit_code() == 0)
      return app.exit(e);
    return parse_failure(app, e, argc, argv, names);
  }
  return execute_chosen(built, names);
}

} // namespace bijam::app
