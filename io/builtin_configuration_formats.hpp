#pragma once

#include "io/configuration_formats.hpp"

namespace bijam::detail {

// The configuration formats bijam ships with, each an entry in its own file. The table calls
// these itself on first use (a self-registering static in a static library is dropped by the
// linker when nothing else in its object file is referenced).
using NamedConfigurationFormat = NamedRegistry<ConfigurationFormatEntry>::Named;
NamedConfigurationFormat lammps_dump_format();  // io/lammps_dump.cpp
NamedConfigurationFormat lammps_data_format();  // io/lammps_data.cpp
NamedConfigurationFormat extended_xyz_format(); // io/extended_xyz.cpp

// In the order help texts and messages list them, and content is sniffed in.
inline constexpr NamedConfigurationFormat (*builtin_configuration_formats[])() = {
    &lammps_dump_format,
    &lammps_data_format,
    &extended_xyz_format,
};

} // namespace bijam::detail
