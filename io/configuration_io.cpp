#include "io/configuration_io.hpp"

#include "io/atomic_file.hpp"
#include "io/configuration_formats.hpp"
#include "io/configuration_text.hpp"
#include "io/input_file.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace bijam {

using namespace configuration_text;

namespace {

void check_labels(const Packing& p, const DiskLabels& labels) {
  if ((!labels.z.empty() && labels.z.size() != p.size()) ||
      (!labels.cls.empty() && labels.cls.size() != p.size()))
    throw InputError(fmt::format("per-disk labels for {} / {} disks, the packing has {}",
                                 labels.z.size(), labels.cls.size(), p.size()));
}

// The format of a file no extension names: the first format that recognises its first
// non-blank line, else the one assumed otherwise. Leaves `in` at its start.
std::string format_from_content(std::istream& in, const std::string& path) {
  std::string first;
  while (std::getline(in, first) && blank(first)) {
  }
  in.clear();
  in.seekg(0);
  const auto entries = configuration_formats().entries();
  for (const auto& [name, entry] : entries)
    if (!entry->assumed_otherwise && entry->recognises && entry->recognises(first))
      return name;
  for (const auto& [name, entry] : entries)
    if (entry->assumed_otherwise)
      return name;
  throw InputError(fmt::format("cannot tell the format of configuration '{}' from its content: "
                               "give it one of the extensions {}",
                               path, configuration_extensions_text()));
}

} // namespace

std::string configuration_format_name(ConfigurationFormat format) {
  return configuration_format_names.name(format);
}

std::string configuration_format_from_name(std::string_view name) {
  configuration_formats().find(name);
  return std::string(name);
}

std::optional<std::string> configuration_format_from_extension(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  for (const auto& [name, entry] : configuration_formats().entries())
    if (std::find(entry->extensions.begin(), entry->extensions.end(), ext) !=
        entry->extensions.end())
      return name;
  return std::nullopt;
}

std::string configuration_extensions_text() {
  std::string out;
  for (const auto& [name, entry] : configuration_formats().entries()) {
    if (entry->extensions.empty())
      continue;
    std::string own;
    for (const std::string& ext : entry->extensions)
      own += (own.empty() ? "" : " ") + ext;
    out += (out.empty() ? "" : ", ") + own;
  }
  return out;
}

bool is_bijam_configuration(const std::string& head) {
  for (const auto& [name, entry] : configuration_formats().entries())
    if (entry->is_bijam_export && entry->is_bijam_export(head))
      return true;
  return false;
}

void write_configuration(std::ostream& out, const Packing& p, const ConfigurationFormatName& format,
                         const DiskLabels& labels) {
  const ConfigurationFormatEntry& entry = configuration_formats().find(format.name);
  check_labels(p, labels);
  entry.write(out, p, labels);
}

void write_configuration_file(const std::string& path, const Packing& p,
                              const ConfigurationFormatName& format, const DiskLabels& labels) {
  configuration_formats().find(format.name);
  check_labels(p, labels);
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw_open_failure(path, errno);
    errno = 0;
    write_configuration(out, p, format, labels);
    out.flush();
    if (!out)
      throw WriteError(write_failure_text(path, errno));
  });
}

ReadConfiguration read_configuration(std::istream& in, const ConfigurationFormatName& format,
                                     const std::string& name) {
  return configuration_formats().find(format.name).read(in, name);
}

ReadConfiguration read_configuration_file(const std::string& path) {
  require_regular_file(path, "configuration");
  if (has_hdf5_signature(path))
    throw InputError(fmt::format(
        "configuration '{}' is an HDF5 file (a bijam run?); --init reads LAMMPS data or dump "
        "and extended XYZ files: write one of its states first, e.g. bijam export {} --state "
        "J1 --format xyz -o start.xyz, then --init start.xyz",
        path, path));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot read configuration '{}': {}", path, std::strerror(errno)));
  const std::optional<std::string> by_extension = configuration_format_from_extension(path);
  const std::string format = by_extension ? *by_extension : format_from_content(in, path);
  return read_configuration(in, format, path);
}

} // namespace bijam
