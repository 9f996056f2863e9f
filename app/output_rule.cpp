#include "app/output_rule.hpp"

#include "compare/convergence_file.hpp"
#include "io/analysis_file.hpp"
#include "io/atomic_file.hpp"
#include "io/configuration_io.hpp"
#include "io/file_ends.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"
#include "scaling/scaling_file.hpp"
#include "sweeps/sweep_file.hpp"

#include <cstring>
#include <filesystem>
#include <fmt/format.h>

namespace bijam::app {

namespace {

namespace fs = std::filesystem;

bool is_run_file(const std::string& path) {
  try {
    (void)read_run_file(path);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The first lines bijam's configuration writers produce (configuration_io.cpp).
bool is_configuration_file(const std::string& path) {
  return is_bijam_configuration(head_of(path, 4096));
}

bool is_bijam_script(const std::string& path) {
  return head_of(path, 512).find("\n# Written by bijam") != std::string::npos;
}

const char* kind_name(OutputKind kind) {
  switch (kind) {
  case OutputKind::Run:
    return "run file";
  case OutputKind::Sweep:
    return "sweep file";
  case OutputKind::Convergence:
    return "convergence file";
  case OutputKind::Scaling:
    return "scaling file";
  case OutputKind::Configuration:
    return "configuration export";
  case OutputKind::Picture:
    return "picture";
  case OutputKind::Analysis:
    return "analysis file";
  }
  return "file";
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec))
    return fs::equivalent(a, b, ec);
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

} // namespace

bool is_bijam_output(const std::string& path, OutputKind kind) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return false;
  switch (kind) {
  case OutputKind::Run:
    return is_run_file(path);
  case OutputKind::Sweep:
    return is_sweep_file(path);
  case OutputKind::Convergence:
    return is_convergence_file(path);
  case OutputKind::Scaling:
    return is_scaling_file(path);
  case OutputKind::Configuration:
    return is_configuration_file(path);
  case OutputKind::Analysis:
    return is_analysis_file(path);
  case OutputKind::Picture: {
    const std::string script = fs::path(path).replace_extension(".gp").string();
    if (path == script)
      return is_bijam_script(path);
    const std::string sig = head_of(path, 8);
    const bool png = sig.size() == 8 && std::memcmp(sig.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
    const bool dat = fs::path(path).extension() == ".dat";
    return (png || dat) && is_bijam_script(script);
  }
  }
  return false;
}

void check_output(const std::string& output, OutputKind kind,
                  const std::vector<std::string>& inputs, bool force) {
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(output, in))
      throw InputError(fmt::format("the output {} is also an input: a command never replaces "
                                   "what it reads; choose another output",
                                   output));
  std::error_code ec;
  // A link to nothing is the user's, not a file bijam wrote: writing would replace the link.
  if (fs::is_symlink(fs::symlink_status(output, ec)) && !fs::exists(output, ec) && !force)
    throw InputError(fmt::format("{} is a symbolic link to nothing: it is replaced only with "
                                 "--force; choose another output",
                                 output));
  if (fs::exists(output, ec) && fs::is_regular_file(output, ec) && !force &&
      !is_bijam_output(output, kind))
    throw InputError(fmt::format("{} exists and is not a bijam {}: it is replaced only with "
                                 "--force; choose another output",
                                 output, kind_name(kind)));
  check_output_writable(output);
}

void add_force_flag(CLI::App& command, bool& force) {
  command.add_flag("--force", force,
                   "replace an existing output even if it is not a bijam file of the same kind "
                   "(never an input)");
}

} // namespace bijam::app
