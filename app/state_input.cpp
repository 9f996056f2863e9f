#include "app/state_input.hpp"

#include "io/analysis_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "sweeps/sweep_file.hpp"

#include <fmt/format.h>

namespace bijam::app {

const FullState& stored_state(const RunResult& run, const std::string& name,
                              const std::string& path) {
  // Names are exact, as every other name bijam takes (--contact hertz, not Hertz).
  const bool j1 = name == "J1", j2 = name == "J2";
  if (!j1 && !j2)
    throw InputError(fmt::format("unknown state '{}': allowed are J1, J2", name));
  const std::optional<FullState>& s = j1 ? run.state_j1 : run.state_j2;
  if (s)
    return *s;
  std::string held;
  if (run.state_j1)
    held += "J1";
  if (run.state_j2)
    held += held.empty() ? "J2" : ", J2";
  throw InputError(
      held.empty()
          ? fmt::format("{} holds no state {}: it holds no states at all (the packing never "
                        "jammed)",
                        path, j1 ? "J1" : "J2")
          : fmt::format("{} holds no state {}: the states it holds are {}", path, j1 ? "J1" : "J2",
                        held));
}

RunResult read_run_input(const std::string& path, const CLI::Option* task_opt, std::size_t task) {
  const bool sweep = is_sweep_file(path);
  if (task_opt->count() == 0) {
    if (sweep)
      throw InputError(fmt::format("{} is a sweep file: give --task K for the run of task K "
                                   "(bijam table {} lists the tasks)",
                                   path, path));
    return read_run_file(path);
  }
  if (!sweep)
    throw InputError(fmt::format("--task applies to a sweep file; {} is not one", path));
  return read_sweep_run(path, task);
}

CLI::Option* add_task_option(CLI::App& command, std::size_t& task) {
  return command.add_option("--task", task,
                            "the run of task K inside a sweep file (bijam sweep / merge, stored "
                            "unless --no-traces; bijam table lists the tasks)");
}

NamedState read_named_state(const std::string& path, const std::string& name,
                            const CLI::Option* task_opt, std::size_t task) {
  if (!is_analysis_file(path)) {
    const RunResult run = read_run_input(path, task_opt, task);
    const std::string n = name.empty() ? "J1" : name;
    const ParameterValue* rule = run.parameters.find("backbone_rule");
    return {n, run.contact,
            rule && std::holds_alternative<std::string>(*rule) ? std::get<std::string>(*rule) : "",
            stored_state(run, n, path)};
  }
  if (task_opt->count() != 0)
    throw InputError(fmt::format("--task applies to a sweep file; {} is an analysis file", path));
  StoredAnalysis stored = read_analysis_file(path);
  auto& states = stored.states;
  if (states.empty())
    throw InputError(fmt::format("{} holds no states", path));
  std::string held;
  for (auto& [n, s] : states) {
    held += (held.empty() ? "" : ", ") + n;
    if (n == name)
      return {n, stored.contact, stored.rule, std::move(s)};
  }
  if (name.empty())
    return {states.back().first, stored.contact, stored.rule, std::move(states.back().second)};
  throw InputError(
      fmt::format("{} holds no state {}: the states it holds are {}", path, name, held));
}

} // namespace bijam::app
