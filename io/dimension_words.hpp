#pragma once

#include <string>
#include <string_view>

// The words and units of the `units` and `description` attributes that change with the packing's
// dimension. The files' tables hold one wording each, with placeholders in fmt's named-argument
// form, so a 2D and a 3D file say the same thing in their own words and no string has a branch
// per dimension:
//
//   {disk} {disks}      disk, disks            / sphere, spheres
//   {area} {areas}      area, areas            / volume, volumes (a particle's and the box's)
//   {square}            square                 / cubic (the periodic box)
//   {xy}                (x, y)                 / (x, y, z)
//   {delta_d}           delta^2                / delta^3 (a small particle's volume over a large)
//   {pressure}          F_0/d_L                / F_0/d_L^2 (a force per (d - 1)-area)
//   {core}              3                      / 4 (the pruned rule's k = d + 1: removes Z < k)
//   {marginal}          3                      / 4 (the paper's marginal Z = d + 1)
//   {rigid}             4                      / 5 (the paper's backbone Z >= d + 2)
//   {isostatic}         2 N' - 1               / 3 N' - 2 (Maxwell's count, d (N' - 1) + 1)
//
// A 2D file's strings are exactly those of the tables before 3D (tests/test_units_3d.cpp).
namespace bijam {

struct DimensionWords {
  int dimension = 2;
  std::string disk, disks, area, areas, square, xy, delta_d, pressure;
  int core = 3, marginal = 3, rigid = 4;
  std::string isostatic;
};

// The words of d = 2 or 3, built once per dimension; throws InputError for another d.
const DimensionWords& dimension_words(int dimension);

// The wording with its placeholders filled in; a wording without any comes back as it is.
std::string in_words(std::string_view wording, const DimensionWords& words);

} // namespace bijam
