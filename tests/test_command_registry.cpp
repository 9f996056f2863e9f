// A command is a class of one interface (app/command.hpp) and one line in the list the
// dispatcher builds (app/builtin_commands.hpp): a test-only command added to that list is
// parsed, checked by the plain-numbers rule, dispatched and its failures mapped to exit
// statuses as the built-in ones are, and every built-in command stays listed.
#include "in_process_support.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace bijam;
using namespace bijam::test;

namespace {

// `bijam echo-status --status K [--refuse]`: exits with status K, or refuses its input.
class EchoStatusCommand : public app::Command {
public:
  explicit EchoStatusCommand(CLI::App& parent) {
    command_ = parent.add_subcommand("echo-status", "Test only: exit with the status given.");
    command_->add_option("--status", status_, "the exit status")->required();
    command_->add_flag("--refuse", refuse_, "refuse the input instead, in two lines");
  }
  CLI::App* command() const override { return command_; }
  int execute() const override {
    if (refuse_)
      throw InputError("refused by the test command\nfor a reason");
    return status_;
  }

private:
  CLI::App* command_;
  int status_ = 0;
  bool refuse_ = false;
};

const std::vector<std::string> builtin_names = {
    "run",      "sweep",   "merge",   "table",     "diagram",     "export", "render",
    "converge", "scaling", "compare", "reanalyse", "equivalence", "analyse"};

std::vector<app::CommandFactory> with_test_command() {
  std::vector<app::CommandFactory> commands(std::begin(app::builtin_commands),
                                            std::end(app::builtin_commands));
  commands.push_back(&app::make_command<EchoStatusCommand>);
  return commands;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// What the built `bijam` prints for `args`, on stdout.
std::string executable_output(const std::string& args) {
  std::string out;
  if (FILE* p = ::popen(("'" BIJAM_EXECUTABLE "' " + args + " 2>/dev/null").c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;)
      out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

} // namespace

TEST_CASE("a test-only command added to the list is dispatched by name", "[commands]") {
  const std::vector<app::CommandFactory> commands = with_test_command();
  const InProcess seven = run_in_process({"echo-status", "--status", "7"}, commands);
  INFO(seven.err);
  CHECK(seven.status == 7);
  CHECK(seven.err.empty());
  CHECK(run_in_process({"echo-status", "--status", "0"}, commands).status == 0);

  // Its failures are the built-in commands' ones: an InputError is status 2 in one line.
  const InProcess refused = run_in_process({"echo-status", "--status", "0", "--refuse"}, commands);
  CHECK(refused.status == 2);
  CHECK(refused.err == "bijam: refused by the test command for a reason\n");

  // The plain-numbers rule reaches the options of a command added last.
  const InProcess hex = run_in_process({"echo-status", "--status", "0x7"}, commands);
  CHECK(hex.status == 2);
  CHECK_THAT(hex.err, Catch::StartsWith("bijam: --status: '0x7' is not a whole number"));

  const InProcess unknown = run_in_process({"echo-status", "--status", "1", "--statu"}, commands);
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown option '--statu' for 'bijam echo-status'"));
}

TEST_CASE("every built-in command is still listed beside the added one", "[commands]") {
  const std::vector<app::CommandFactory> commands = with_test_command();
  std::vector<std::string> all = builtin_names;
  all.push_back("echo-status");

  const InProcess unknown = run_in_process({"no-such-command"}, commands);
  CHECK(unknown.status == 2);
  CHECK(unknown.err ==
        "bijam: unknown command 'no-such-command'; commands are: " + joined(all) + "\n");

  const InProcess help = run_in_process({"--help"}, commands);
  CHECK(help.status == 0);
  for (const std::string& name : all) {
    INFO(name);
    CHECK_THAT(help.out, Catch::Contains("\n  " + name + " "));
  }
  CHECK_THAT(help.out, Catch::Contains("Test only: exit with the status given."));
}

TEST_CASE("the built-in list run in-process is the bijam executable", "[commands]") {
  const InProcess help = run_in_process({"--help"});
  CHECK(help.status == 0);
  CHECK(help.out == executable_output("--help"));
  CHECK(help.out.find("echo-status") == std::string::npos);
  for (const std::string& name : builtin_names) {
    INFO(name);
    const InProcess own = run_in_process({name, "--help"});
    CHECK(own.status == 0);
    CHECK(own.out == executable_output(name + " --help"));
  }
  const InProcess none = run_in_process({});
  CHECK(none.status == 2);
  CHECK_THAT(none.err, Catch::Contains("commands are: " + joined(builtin_names) + ";"));
}
