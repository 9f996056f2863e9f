#include "app/unknown_option.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace bijam::app {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> option_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    for (const std::string& l : o->get_lnames())
      names.push_back("--" + l);
    for (const std::string& s : o->get_snames())
      names.push_back("-" + s);
  }
  return names;
}

} // namespace

std::string unknown_option_message(const CLI::App& command, const std::vector<std::string>& args,
                                   const std::string& command_name) {
  const std::vector<std::string> names = option_names(command);
  for (const std::string& arg : args) {
    if (arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9') || arg[1] == '.')
      continue; // a value, such as -0.5
    const std::string name = arg.substr(0, arg.find('='));
    if (std::find(names.begin(), names.end(), name) != names.end())
      continue;
    std::string best;
    std::size_t best_distance = 4; // beyond three edits a guess misleads more than it helps
    for (const std::string& n : names) {
      const std::size_t d = edit_distance(name, n);
      if (d < best_distance) {
        best_distance = d;
        best = n;
      }
    }
    return fmt::format("unknown option '{}' for '{}'{}; see '{} --help' for the options", name,
                       command_name, best.empty() ? "" : fmt::format(" (did you mean {}?)", best),
                       command_name);
  }
  return {};
}

} // namespace bijam::app
