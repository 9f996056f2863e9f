#pragma once

#include "packing/composition.hpp"
#include "packing/name_table.hpp"
#include "packing/packing.hpp"

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

// Configurations in the formats particle viewers and other codes read (OVITO,
// LAMMPS, ASE), and back, so that a packing can be set against another code's
// result on identical disks.
//
// Written: every disk with its position wrapped into [0, L)^2, radius, species
// (type 1 / "L" large, type 2 / "S" small) and, when given, its contact number Z
// and class; 2D as a 3D box one large diameter thick with every disk at z = 0.
//   lammps-dump  ITEM: ATOMS id type x y z radius z_contacts class
//   lammps-data  atom_style sphere: id type diameter density x y z
//   xyz          extended XYZ, Lattice="L 0 0 0 L 0 0 0 1",
//                Properties=species:S:1:pos:R:3:radius:R:1:Z:I:1:class:I:1
//
// Read (extended XYZ, LAMMPS data, LAMMPS dump): the box, positions and radii;
// every other column is checked for its count only. The larger radius is the
// large species and the smaller the small one, so delta = r_S / r_L whatever the
// file's types or species say. Lengths are rescaled so that the large diameter
// is 1, as bijam's units require; ReadConfiguration::length_scale says by how
// much. Anything that is not a valid square periodic configuration of one or two
// disk sizes is an InputError naming the file and line.
namespace bijam {

enum class ConfigurationFormat { LammpsDump, LammpsData, ExtendedXyz };
inline constexpr NameTable<ConfigurationFormat, 3> configuration_format_names{
    {{{ConfigurationFormat::LammpsDump, "lammps-dump"},
      {ConfigurationFormat::LammpsData, "lammps-data"},
      {ConfigurationFormat::ExtendedXyz, "xyz"}}}};

// "lammps-dump", "lammps-data", "xyz".
std::string configuration_format_name(ConfigurationFormat format);
// Throws InputError, listing the names, for anything else.
ConfigurationFormat configuration_format_from_name(std::string_view name);
// From the extension: .dump .lammpstrj, .data .lmp, .xyz .extxyz; false if none fits.
bool configuration_format_from_extension(const std::string& path, ConfigurationFormat& format);

// Per-disk columns beyond the packing: the contact number Z and the class code of
// backbone's ParticleClass (0 rattler, 1 marginal, 2 backbone), as plain integers
// because packing/ sits below backbone/. Empty vectors leave the columns out.
struct DiskLabels {
  std::vector<int> z;   // per-disk contact number, written as the column "coordination"
  std::vector<int> cls; // 0 rattler, 1 marginal, 2 backbone
  std::string state;    // e.g. "J1": named on the extended XYZ comment line when given
};

// Throws InputError if labels are given for a different number of disks.
void write_configuration(std::ostream& out, const Packing& p, ConfigurationFormat format,
                         const DiskLabels& labels = {});
// Builds the file under a temporary name beside path and renames it, so path
// never holds a partial file; throws InputError if it cannot be written.
void write_configuration_file(const std::string& path, const Packing& p, ConfigurationFormat format,
                              const DiskLabels& labels = {});

struct ReadConfiguration {
  Packing packing;           // d_L = 1: radii exactly 1/2 and delta/2, positions in [0, L)
  double length_scale = 1.0; // the file's lengths were multiplied by this (1 / its d_L)
  double delta = 1.0;        // r_S / r_L; 1 when the file holds one size only
};

// `name` is what messages call the input (a path).
ReadConfiguration read_configuration(std::istream& in, ConfigurationFormat format,
                                     const std::string& name);
// The format from the extension, else from the content (ITEM: first for a dump,
// an atom count then Lattice= for XYZ, a LAMMPS data file otherwise).
ReadConfiguration read_configuration_file(const std::string& path);

} // namespace bijam
