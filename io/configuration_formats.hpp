#pragma once

#include "io/configuration_io.hpp"
#include "packing/named_registry.hpp"

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

// The table of configuration formats: what `bijam export --format NAME`, an output's
// extension, `--init FILE` and `bijam analyse FILE` find a format by. A new format is its own
// file in io/ with its entry (as io/extended_xyz.cpp), sharing io/configuration_text.*, and
// one line in io/builtin_configuration_formats.hpp, or a configuration_formats().add() call.
namespace bijam {

struct ConfigurationFormatEntry {
  // Lower case, with the dot (".xyz"): a path ending so is in this format.
  std::vector<std::string> extensions;
  // Whether a file of no known extension is in this format, told from its first non-blank
  // line; empty: never told by content.
  std::function<bool(std::string_view first_line)> recognises;
  // Read as this format when no format recognises the content (LAMMPS data, whose header has
  // no fixed first line); one format is.
  bool assumed_otherwise = false;
  // `name` is what messages call the input (a path).
  std::function<ReadConfiguration(std::istream&, const std::string& name)> read;
  // The labels are already checked against the packing's size.
  std::function<void(std::ostream&, const Packing&, const DiskLabels&)> write;
  // Whether a file's first 4096 bytes begin an export of bijam's in this format, which an
  // export may replace (app/output_rule.cpp); empty: none is recognised.
  std::function<bool(const std::string& head)> is_bijam_export;
};

// Built on first use from the built-in entries; find() throws InputError "unknown
// configuration format 'x': allowed are lammps-dump, lammps-data or xyz" (and any added).
NamedRegistry<ConfigurationFormatEntry>& configuration_formats();

} // namespace bijam
