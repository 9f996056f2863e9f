#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace bijam::detail {

// One option of a backend's own: in the backend's help group, its default shown.
template <class T>
CLI::Option* backend_option(CLI::App& cmd, const std::string& group, const std::string& name,
                            T& value, const std::string& help) {
  return cmd.add_option(name, value, help)->capture_default_str()->group(group);
}

} // namespace bijam::detail
