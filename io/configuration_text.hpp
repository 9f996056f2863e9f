#pragma once

#include "io/configuration_io.hpp"

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

// What the three configuration formats (extended_xyz.cpp, lammps_data.cpp,
// lammps_dump.cpp) share: reading text line by line with messages that name the
// file and line, strict number parsing, the configuration as a file states it,
// its conversion to a packing in bijam's units, and the writers' conventions.
namespace bijam::configuration_text {

// The thickness of the 3D box the 2D packing is written in, in d_L.
inline constexpr double z_thickness = 1.0;

std::string lower(std::string_view s);
std::vector<std::string_view> split(std::string_view s);
std::string_view trim(std::string_view s);
bool blank(std::string_view s);
// The whole token as a finite double (a leading '+' allowed; "nan", "inf" refused).
bool to_double(std::string_view t, double& x);
bool to_integer(std::string_view t, long long& v);

// Reads a text file line by line and knows where it is, for messages.
class Lines {
public:
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  bool next();
  // The next line that holds more than blanks (or a comment, for LAMMPS data).
  bool next_nonblank(bool strip_comments);
  const std::string& line() const { return line_; }
  // The line without a '#' comment.
  std::string_view content() const;
  std::size_t number() const { return number_; }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at_end(const std::string& what) const;

  double number_field(std::string_view token, std::string_view what) const;
  long long integer_field(std::string_view token, std::string_view what) const;
  double radius_field(std::string_view token, std::string_view what) const;

private:
  std::istream& in_;
  std::string name_;
  std::string line_;
  std::size_t number_ = 0;
};

[[noreturn]] void fail_at(const std::string& name, std::size_t line, const std::string& what);
// Throws an InputError at that line unless hi > lo.
void check_box_side(const std::string& name, std::size_t line, char axis, double lo, double hi);

// A configuration as the file states it, before bijam's units are applied.
struct RawDisk {
  double x = 0.0, y = 0.0, r = 0.0;
  long long id = 0;
  std::size_t line = 0;
};

struct RawConfiguration {
  double xlo = 0.0, ylo = 0.0, lx = 0.0, ly = 0.0;
  std::size_t box_line = 0;
  bool has_ids = false;
  std::vector<RawDisk> disks;
};

// A square box, at most two radii, ids unique: the packing in units of d_L.
ReadConfiguration finish(RawConfiguration raw, const std::string& name);

// x wrapped into [0, box).
double wrapped(double x, double box);
// The shortest text that reads back to the same double.
std::string exact(double x);
// Coordinate `axis` (0 x, 1 y) of disk i, wrapped into the box, as exact text.
std::string coordinate(const Packing& p, std::size_t i, int axis);
// " Z class" of disk i, each only where the labels hold it.
std::string label_columns(const DiskLabels& labels, std::size_t i);
int lammps_type(Species s);

} // namespace bijam::configuration_text
