#pragma once

#include "io/configuration_io.hpp"

#include <iosfwd>
#include <string>

// One reader and one writer per format, each pair in its own file; dispatched by
// configuration_io.cpp. A new format is one file here plus a ConfigurationFormat
// entry. Writers get labels already checked against the packing's size.
namespace bijam {

ReadConfiguration read_extended_xyz(std::istream& in, const std::string& name);
void write_extended_xyz(std::ostream& out, const Packing& p, const DiskLabels& labels);

ReadConfiguration read_lammps_data(std::istream& in, const std::string& name);
void write_lammps_data(std::ostream& out, const Packing& p);

ReadConfiguration read_lammps_dump(std::istream& in, const std::string& name);
void write_lammps_dump(std::ostream& out, const Packing& p, const DiskLabels& labels);

} // namespace bijam
