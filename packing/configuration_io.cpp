#include "packing/configuration_io.hpp"

#include "packing/error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <istream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <unistd.h>

namespace bijam {

namespace {

// Two radii closer than this (relative) are one size: other codes print radii
// through decimal text, and a last-digit difference is not a third species.
constexpr double same_radius = 1e-9;
// How far from square (relative) a box may be and still be read as square.
constexpr double square_tolerance = 1e-9;
// The thickness of the 3D box the 2D packing is written in, in d_L.
constexpr double z_thickness = 1.0;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    if (i > start)
      out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

bool blank(std::string_view s) {
  return trim(s).empty();
}

// from_chars reads neither a leading '+' nor anything but the whole token
// here, and accepts "nan" and "inf", which must not pass as coordinates.
bool to_double(std::string_view t, double& x) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+')
    t.remove_prefix(1);
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(t.data(), end, x);
  return ec == std::errc() && ptr == end && std::isfinite(x);
}

bool to_integer(std::string_view t, long long& v) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+')
    t.remove_prefix(1);
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(t.data(), end, v);
  return ec == std::errc() && ptr == end;
}

// Reads a text file line by line and knows where it is, for messages.
class Lines {
public:
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  bool next() {
    if (!std::getline(in_, line_))
      return false;
    ++number_;
    if (!line_.empty() && line_.back() == '\r')
      line_.pop_back();
    return true;
  }
  // The next line that holds more than blanks (or a comment, for LAMMPS data).
  bool next_nonblank(bool strip_comments) {
    while (next())
      if (!blank(strip_comments ? content() : std::string_view(line_)))
        return true;
    return false;
  }
  const std::string& line() const { return line_; }
  // The line without a '#' comment.
  std::string_view content() const {
    const std::string_view s(line_);
    return s.substr(0, s.find('#'));
  }
  std::size_t number() const { return number_; }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{} line {}: {}", name_, number_, what));
  }
  [[noreturn]] void fail_at_end(const std::string& what) const {
    if (number_ == 0)
      throw InputError(fmt::format("{}: the file is empty; {}", name_, what));
    throw InputError(fmt::format("{}: the file ends after line {}: {}", name_, number_, what));
  }

  double number_field(std::string_view token, std::string_view what) const {
    double x = 0.0;
    if (!to_double(token, x))
      fail(fmt::format("{} '{}' is not a finite number", what, token));
    return x;
  }
  long long integer_field(std::string_view token, std::string_view what) const {
    long long v = 0;
    if (!to_integer(token, v))
      fail(fmt::format("{} '{}' is not a whole number", what, token));
    return v;
  }
  double radius_field(std::string_view token, std::string_view what) const {
    const double r = number_field(token, what);
    if (!(r > 0.0))
      fail(fmt::format("{} {} is not positive: every disk needs a radius above 0", what, token));
    return r;
  }

private:
  std::istream& in_;
  std::string name_;
  std::string line_;
  std::size_t number_ = 0;
};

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

[[noreturn]] void fail_at(const std::string& name, std::size_t line, const std::string& what) {
  throw InputError(fmt::format("{} line {}: {}", name, line, what));
}

double wrapped(double x, double box) {
  double w = x - box * std::floor(x / box);
  // x a hair below 0 wraps to box itself once rounded, which is outside [0, box).
  if (!(w < box) || w < 0.0)
    w = 0.0;
  return w;
}

void check_box_side(const std::string& name, std::size_t line, char axis, double lo, double hi) {
  if (!(hi > lo))
    fail_at(name, line,
            fmt::format("the box has {}hi = {} not above {}lo = {}", axis, hi, axis, lo));
}

ReadConfiguration finish(RawConfiguration raw, const std::string& name) {
  if (raw.disks.empty())
    throw InputError(fmt::format("{}: holds no disks", name));
  if (std::abs(raw.lx - raw.ly) > square_tolerance * std::max(raw.lx, raw.ly))
    fail_at(name, raw.box_line,
            fmt::format("the box is {} x {}, not square: bijam's periodic boxes are square", raw.lx,
                        raw.ly));

  if (raw.has_ids) {
    // Ids need not come in order; sorting by them makes a round trip keep the order.
    std::stable_sort(raw.disks.begin(), raw.disks.end(),
                     [](const RawDisk& a, const RawDisk& b) { return a.id < b.id; });
    for (std::size_t k = 1; k < raw.disks.size(); ++k)
      if (raw.disks[k].id == raw.disks[k - 1].id)
        fail_at(name, std::max(raw.disks[k].line, raw.disks[k - 1].line),
                fmt::format("atom id {} appears twice", raw.disks[k].id));
  }

  std::vector<double> sizes;
  for (const RawDisk& d : raw.disks) {
    const bool known = std::any_of(sizes.begin(), sizes.end(), [&](double s) {
      return std::abs(s - d.r) <= same_radius * std::max(s, d.r);
    });
    if (known)
      continue;
    if (sizes.size() == 2)
      fail_at(name, d.line,
              fmt::format("a third disk radius {} (after {} and {}): a bidisperse packing has at "
                          "most two",
                          d.r, std::max(sizes[0], sizes[1]), std::min(sizes[0], sizes[1])));
    sizes.push_back(d.r);
  }
  const double r_large = *std::max_element(sizes.begin(), sizes.end());
  const double r_small = *std::min_element(sizes.begin(), sizes.end());

  ReadConfiguration out;
  out.delta = sizes.size() == 2 ? r_small / r_large : 1.0;
  out.length_scale = r_large == 0.5 ? 1.0 : 0.5 / r_large;
  Packing& p = out.packing;
  p.box = raw.lx * out.length_scale;
  const std::size_t n = raw.disks.size();
  p.pos.resize(2 * n);
  p.radius.resize(n);
  p.species.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RawDisk& d = raw.disks[i];
    const bool large = std::abs(d.r - r_large) <= same_radius * r_large;
    p.species[i] = large ? Species::Large : Species::Small;
    // Exactly 1/2 and delta/2, as Composition has them, whatever the file's last digits.
    p.radius[i] = large ? 0.5 : 0.5 * out.delta;
    p.pos[2 * i] = wrapped((d.x - raw.xlo) * out.length_scale, p.box);
    p.pos[2 * i + 1] = wrapped((d.y - raw.ylo) * out.length_scale, p.box);
  }
  return out;
}

// ---- extended XYZ -------------------------------------------------------------

// key=value pairs of an extended XYZ comment line; values may be "quoted".
std::vector<std::pair<std::string, std::string>> key_values(const Lines& in) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::string& s = in.line();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    if (i >= s.size())
      break;
    const std::size_t k0 = i;
    while (i < s.size() && s[i] != '=' && !std::isspace(static_cast<unsigned char>(s[i])))
      ++i;
    std::string key = lower(std::string_view(s).substr(k0, i - k0));
    std::string value;
    if (i < s.size() && s[i] == '=') {
      ++i;
      if (i < s.size() && s[i] == '"') {
        const std::size_t close = s.find('"', i + 1);
        if (close == std::string::npos)
          in.fail(fmt::format("the value of {} opens a quote that is never closed", key));
        value = s.substr(i + 1, close - i - 1);
        i = close + 1;
      } else {
        const std::size_t v0 = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])))
          ++i;
        value = s.substr(v0, i - v0);
      }
    }
    out.emplace_back(std::move(key), std::move(value));
  }
  return out;
}

struct XyzColumn {
  std::string name;
  char type = 'R';
  std::size_t count = 1;
};

std::vector<XyzColumn> xyz_columns(const Lines& in, const std::string& properties) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = properties.find(':', start);
    parts.push_back(properties.substr(start, colon - start));
    if (colon == std::string::npos)
      break;
    start = colon + 1;
  }
  if (parts.size() % 3 != 0)
    in.fail(fmt::format("Properties={} is not a list of name:type:count triples", properties));
  std::vector<XyzColumn> cols;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    XyzColumn c;
    c.name = lower(parts[k]);
    const std::string type = lower(parts[k + 1]);
    long long count = 0;
    if (type.size() != 1 || std::string_view("rsil").find(type[0]) == std::string_view::npos)
      in.fail(fmt::format("Properties={}: column '{}' has type '{}', not one of R, I, S, L",
                          properties, parts[k], parts[k + 1]));
    if (!to_integer(parts[k + 2], count) || count < 1 || count > 1000)
      in.fail(fmt::format("Properties={}: column '{}' has count '{}', not a positive whole number",
                          properties, parts[k], parts[k + 2]));
    c.type = static_cast<char>(std::toupper(static_cast<unsigned char>(type[0])));
    c.count = static_cast<std::size_t>(count);
    cols.push_back(std::move(c));
  }
  return cols;
}

ReadConfiguration read_xyz(std::istream& is, const std::string& name) {
  Lines in(is, name);
  if (!in.next())
    in.fail_at_end("an XYZ file starts with the number of atoms");
  const auto first = split(in.line());
  long long n = 0;
  if (first.size() != 1 || !to_integer(first[0], n))
    in.fail(fmt::format("the first line of an XYZ file is the number of atoms, got '{}'",
                        trim(in.line())));
  if (n < 1)
    in.fail(fmt::format("the number of atoms is {}: it must be at least 1", n));
  if (!in.next())
    in.fail_at_end("the comment line with Lattice=\"...\" and Properties=... is missing");
  const std::size_t header_line = in.number();

  std::string lattice, properties = "species:S:1:pos:R:3", origin;
  bool has_lattice = false;
  for (const auto& [key, value] : key_values(in)) {
    if (key == "lattice") {
      lattice = value;
      has_lattice = true;
    } else if (key == "properties") {
      properties = value;
    } else if (key == "origin") {
      origin = value;
    }
  }
  if (!has_lattice)
    in.fail("no box: the comment line has no Lattice=\"L 0 0 0 L 0 0 0 Lz\" (bijam reads periodic "
            "square boxes)");

  RawConfiguration raw;
  raw.box_line = header_line;
  {
    const auto v = split(lattice);
    if (v.size() != 9)
      in.fail(fmt::format("Lattice=\"{}\" holds {} numbers, not the 9 of three cell vectors",
                          lattice, v.size()));
    double a[9];
    for (std::size_t k = 0; k < 9; ++k)
      a[k] = in.number_field(v[k], "Lattice entry");
    const double l = std::max(std::abs(a[0]), std::abs(a[4]));
    const double off = std::max({std::abs(a[1]), std::abs(a[2]), std::abs(a[3]), std::abs(a[5])});
    if (!(a[0] > 0.0 && a[4] > 0.0) || off > 1e-12 * l)
      in.fail(fmt::format("Lattice=\"{}\" is not an axis-aligned box with positive sides "
                          "(expected \"L 0 0 0 L 0 0 0 Lz\")",
                          lattice));
    raw.lx = a[0];
    raw.ly = a[4];
  }
  if (!origin.empty()) {
    const auto v = split(origin);
    if (v.size() != 3)
      in.fail(fmt::format("Origin=\"{}\" holds {} numbers, not 3", origin, v.size()));
    raw.xlo = in.number_field(v[0], "Origin entry");
    raw.ylo = in.number_field(v[1], "Origin entry");
    (void)in.number_field(v[2], "Origin entry");
  }

  const std::vector<XyzColumn> cols = xyz_columns(in, properties);
  std::size_t fields = 0, pos_at = 0, radius_at = 0;
  bool has_pos = false, has_radius = false;
  for (const XyzColumn& c : cols) {
    if (c.name == "pos") {
      if (c.type != 'R' || c.count < 2 || c.count > 3)
        in.fail(fmt::format("Properties={}: pos must be R:2 or R:3", properties));
      pos_at = fields;
      has_pos = true;
    } else if (c.name == "radius") {
      if (c.type != 'R' || c.count != 1)
        in.fail(fmt::format("Properties={}: radius must be R:1", properties));
      radius_at = fields;
      has_radius = true;
    }
    fields += c.count;
  }
  if (!has_pos)
    in.fail(fmt::format("Properties={} has no pos column", properties));
  if (!has_radius)
    in.fail(fmt::format("Properties={} has no radius column: bijam needs every disk's radius",
                        properties));

  raw.disks.reserve(static_cast<std::size_t>(std::min<long long>(n, 10'000'000)));
  for (long long k = 0; k < n; ++k) {
    if (!in.next())
      in.fail_at_end(
          fmt::format("the first line announces {} atoms, the file holds {}: truncated?", n, k));
    const auto t = split(in.line());
    if (t.size() != fields)
      in.fail(fmt::format("{} fields, Properties={} asks for {}", t.size(), properties, fields));
    std::size_t at = 0;
    for (const XyzColumn& c : cols)
      for (std::size_t m = 0; m < c.count; ++m, ++at) {
        if (c.type == 'R')
          (void)in.number_field(t[at], c.name);
        else if (c.type == 'I')
          (void)in.integer_field(t[at], c.name);
      }
    RawDisk d;
    d.x = in.number_field(t[pos_at], "x");
    d.y = in.number_field(t[pos_at + 1], "y");
    d.r = in.radius_field(t[radius_at], "radius");
    d.line = in.number();
    raw.disks.push_back(d);
  }
  if (in.next_nonblank(false))
    in.fail(fmt::format("more lines than the {} atoms the first line announces (a second frame? "
                        "bijam reads one configuration)",
                        n));
  return finish(std::move(raw), name);
}

// ---- LAMMPS data ----------------------------------------------------------------

bool is_section_keyword(std::string_view content) {
  const std::string_view t = trim(content);
  return !t.empty() && std::isalpha(static_cast<unsigned char>(t.front()));
}

ReadConfiguration read_lammps_data(std::istream& is, const std::string& name) {
  Lines in(is, name);
  if (!in.next())
    in.fail_at_end("a LAMMPS data file starts with a comment line, then its header");

  RawConfiguration raw;
  long long n = -1, types = -1;
  bool has_x = false, has_y = false;
  bool more = in.next_nonblank(true);
  while (more && !is_section_keyword(in.content())) {
    const auto t = split(in.content());
    if (t.size() == 2 && t[1] == "atoms") {
      n = in.integer_field(t[0], "the number of atoms");
      if (n < 1)
        in.fail(fmt::format("{} atoms: a packing needs at least one disk", n));
    } else if (t.size() == 3 && t[1] == "atom" && t[2] == "types") {
      types = in.integer_field(t[0], "the number of atom types");
      if (types < 1)
        in.fail(fmt::format("{} atom types: at least one is needed", types));
    } else if (t.size() == 4 && (t[2] == "xlo" || t[2] == "ylo" || t[2] == "zlo")) {
      const char axis = t[2][0];
      if (t[3] != std::string(1, axis) + "hi")
        in.fail(fmt::format("'{}' is not '{}lo {}hi'", trim(in.content()), axis, axis));
      const double lo = in.number_field(t[0], std::string(1, axis) + "lo");
      const double hi = in.number_field(t[1], std::string(1, axis) + "hi");
      if (axis != 'z')
        check_box_side(name, in.number(), axis, lo, hi);
      if (axis == 'x') {
        raw.xlo = lo;
        raw.lx = hi - lo;
        has_x = true;
        raw.box_line = in.number();
      } else if (axis == 'y') {
        raw.ylo = lo;
        raw.ly = hi - lo;
        has_y = true;
        raw.box_line = std::max(raw.box_line, in.number());
      }
    } else if (t.size() == 5 && t[3] == "xz") {
      const double xy = in.number_field(t[0], "xy"), xz = in.number_field(t[1], "xz"),
                   yz = in.number_field(t[2], "yz");
      if (xy != 0.0 || xz != 0.0 || yz != 0.0)
        in.fail("a tilted (triclinic) box: bijam reads square periodic boxes");
    } else {
      long long count = 0;
      // Counts of things bijam has no use for (bonds, ellipsoids, ...) are allowed.
      if (t.size() < 2 || !to_integer(t[0], count))
        in.fail(fmt::format("'{}' is not a LAMMPS data header line", trim(in.content())));
    }
    more = in.next_nonblank(true);
  }
  if (n < 0)
    in.fail_at_end("no 'N atoms' line in the header");

  bool atoms_read = false;
  std::string previous;
  while (more) {
    if (!is_section_keyword(in.content()))
      in.fail(previous == "Atoms"
                  ? fmt::format("more atom lines than the {} the header announces", n)
                  : fmt::format("a line after the {} section's last entry", previous));
    const std::string_view full(in.line());
    const std::string section(trim(in.content()));
    const std::size_t hash = full.find('#');
    const std::string style =
        hash == std::string_view::npos ? std::string() : std::string(trim(full.substr(hash + 1)));
    if (section == "Atoms") {
      if (atoms_read)
        in.fail("a second Atoms section");
      if (!style.empty() && style != "sphere")
        in.fail(fmt::format("the Atoms section is atom_style {}; bijam reads atom_style sphere "
                            "(id type diameter density x y z)",
                            style));
      if (!has_x || !has_y)
        in.fail("no box: the header needs 'xlo xhi' and 'ylo yhi' lines before the Atoms section");
      raw.has_ids = true;
      raw.disks.reserve(static_cast<std::size_t>(std::min<long long>(n, 10'000'000)));
      for (long long k = 0; k < n; ++k) {
        if (!in.next_nonblank(true))
          in.fail_at_end(
              fmt::format("the Atoms section ends after {} of the {} atoms: truncated?", k, n));
        if (is_section_keyword(in.content()))
          in.fail(fmt::format("the Atoms section ends after {} of the {} atoms the header "
                              "announces",
                              k, n));
        const auto t = split(in.content());
        if (t.size() != 7 && t.size() != 10)
          in.fail(fmt::format("{} fields, atom_style sphere has 7 (id type diameter density x y z) "
                              "or 10 (with image flags)",
                              t.size()));
        RawDisk d;
        d.id = in.integer_field(t[0], "atom id");
        if (d.id < 1)
          in.fail(fmt::format("atom id {} is not positive", d.id));
        const long long type = in.integer_field(t[1], "atom type");
        if (type < 1 || (types > 0 && type > types))
          in.fail(fmt::format("atom type {} is outside 1 to {}", type, types > 0 ? types : 1));
        d.r = 0.5 * in.radius_field(t[2], "diameter");
        const double density = in.number_field(t[3], "density");
        if (!(density > 0.0))
          in.fail(fmt::format("density {} is not positive", t[3]));
        d.x = in.number_field(t[4], "x");
        d.y = in.number_field(t[5], "y");
        (void)in.number_field(t[6], "z");
        for (std::size_t m = 7; m < t.size(); ++m)
          (void)in.integer_field(t[m], "image flag");
        d.line = in.number();
        raw.disks.push_back(d);
      }
      atoms_read = true;
    } else if (section == "Velocities" || section == "Masses") {
      const long long lines = section == "Masses" ? types : n;
      if (lines < 1)
        in.fail("a Masses section without an 'N atom types' line in the header");
      for (long long k = 0; k < lines; ++k) {
        if (!in.next_nonblank(true))
          in.fail_at_end(fmt::format("the {} section ends after {} of its {} lines: truncated?",
                                     section, k, lines));
        const auto t = split(in.content());
        if (is_section_keyword(in.content()))
          in.fail(fmt::format("the {} section ends after {} of its {} lines", section, k, lines));
        for (std::size_t m = 1; m < t.size(); ++m)
          (void)in.number_field(t[m], section == "Masses" ? "mass" : "velocity");
      }
    } else {
      in.fail(
          fmt::format("section '{}' is not one bijam reads (Atoms, Velocities, Masses)", section));
    }
    previous = section;
    more = in.next_nonblank(true);
  }
  if (!atoms_read)
    in.fail_at_end("no Atoms section");
  return finish(std::move(raw), name);
}

// ---- LAMMPS dump ----------------------------------------------------------------

ReadConfiguration read_lammps_dump(std::istream& is, const std::string& name) {
  Lines in(is, name);
  RawConfiguration raw;
  long long n = -1;
  bool has_box = false, has_timestep = false;
  auto value_line = [&](const char* what) {
    if (!in.next())
      in.fail_at_end(fmt::format("{} has no value", what));
    return split(in.line());
  };
  while (true) {
    if (!in.next_nonblank(false))
      in.fail_at_end("no ITEM: ATOMS section");
    const std::string_view line = trim(in.line());
    if (line.substr(0, 5) != "ITEM:")
      in.fail(fmt::format("expected an 'ITEM:' line, got '{}'", line));
    const std::string_view item = trim(line.substr(5));
    if (item == "TIMESTEP") {
      if (has_timestep)
        in.fail("a second TIMESTEP before the atoms");
      has_timestep = true;
      const auto t = value_line("ITEM: TIMESTEP");
      if (t.size() != 1)
        in.fail("the timestep is one whole number");
      (void)in.integer_field(t[0], "timestep");
    } else if (item == "TIME" || item == "UNITS") {
      (void)value_line("this ITEM");
    } else if (item == "NUMBER OF ATOMS") {
      const auto t = value_line("ITEM: NUMBER OF ATOMS");
      if (t.size() != 1)
        in.fail("the number of atoms is one whole number");
      n = in.integer_field(t[0], "the number of atoms");
      if (n < 1)
        in.fail(fmt::format("{} atoms: a packing needs at least one disk", n));
    } else if (item.substr(0, 10) == "BOX BOUNDS") {
      const auto flags = split(item.substr(10));
      if (std::find(flags.begin(), flags.end(), "xy") != flags.end())
        in.fail("a tilted (triclinic) box: bijam reads square periodic boxes");
      double lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        const auto t = value_line("ITEM: BOX BOUNDS");
        if (t.size() != 2)
          in.fail(fmt::format("{} fields, a box bound line is 'lo hi'", t.size()));
        lo[a] = in.number_field(t[0], "box bound");
        hi[a] = in.number_field(t[1], "box bound");
        if (a < 2)
          check_box_side(name, in.number(), "xy"[a], lo[a], hi[a]);
      }
      raw.xlo = lo[0];
      raw.ylo = lo[1];
      raw.lx = hi[0] - lo[0];
      raw.ly = hi[1] - lo[1];
      raw.box_line = in.number() - 1;
      has_box = true;
    } else if (item.substr(0, 5) == "ATOMS") {
      if (n < 0)
        in.fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
      if (!has_box)
        in.fail("no box: ITEM: ATOMS before ITEM: BOX BOUNDS");
      const auto cols = split(item.substr(5));
      auto column = [&](std::initializer_list<std::string_view> names, std::string_view& found) {
        for (std::size_t c = 0; c < cols.size(); ++c)
          for (std::string_view want : names)
            if (cols[c] == want) {
              found = want;
              return c;
            }
        return cols.size();
      };
      std::string_view id_name, x_name, y_name, r_name;
      const std::size_t id_at = column({"id"}, id_name);
      const std::size_t x_at = column({"x", "xu", "xs"}, x_name);
      const std::size_t y_at = column({"y", "yu", "ys"}, y_name);
      const std::size_t r_at = column({"radius", "diameter"}, r_name);
      if (id_at == cols.size() || x_at == cols.size() || y_at == cols.size())
        in.fail("ITEM: ATOMS needs columns id, x (or xu, xs) and y (or yu, ys)");
      if (r_at == cols.size())
        in.fail("ITEM: ATOMS has no radius (or diameter) column: bijam needs every disk's radius");
      raw.has_ids = true;
      raw.disks.reserve(static_cast<std::size_t>(std::min<long long>(n, 10'000'000)));
      for (long long k = 0; k < n; ++k) {
        if (!in.next())
          in.fail_at_end(fmt::format("ITEM: NUMBER OF ATOMS announces {}, the file holds {}: "
                                     "truncated?",
                                     n, k));
        const auto t = split(in.line());
        if (t.size() != cols.size())
          in.fail(fmt::format("{} fields, ITEM: ATOMS names {}", t.size(), cols.size()));
        RawDisk d;
        d.id = in.integer_field(t[id_at], "atom id");
        d.x = in.number_field(t[x_at], x_name);
        d.y = in.number_field(t[y_at], y_name);
        if (x_name == "xs")
          d.x = raw.xlo + d.x * raw.lx;
        if (y_name == "ys")
          d.y = raw.ylo + d.y * raw.ly;
        d.r = in.radius_field(t[r_at], r_name);
        if (r_name == "diameter")
          d.r *= 0.5;
        d.line = in.number();
        raw.disks.push_back(d);
      }
      break;
    } else {
      in.fail(fmt::format("'ITEM: {}' is not one bijam reads", item));
    }
  }
  if (in.next_nonblank(false)) {
    if (trim(in.line()) == "ITEM: TIMESTEP")
      in.fail("a second snapshot begins here: bijam reads one configuration; extract one "
              "snapshot first");
    in.fail(fmt::format("more lines than the {} atoms ITEM: NUMBER OF ATOMS announces", n));
  }
  return finish(std::move(raw), name);
}

// ---- writing --------------------------------------------------------------------

void check_labels(const Packing& p, const DiskLabels& labels) {
  if ((!labels.z.empty() && labels.z.size() != p.size()) ||
      (!labels.cls.empty() && labels.cls.size() != p.size()))
    throw InputError(fmt::format("per-disk labels for {} / {} disks, the packing has {}",
                                 labels.z.size(), labels.cls.size(), p.size()));
}

int lammps_type(Species s) {
  return s == Species::Large ? 1 : 2;
}

// The shortest text that reads back to the same double.
std::string exact(double x) {
  return fmt::format("{}", x);
}

} // namespace

std::string configuration_format_name(ConfigurationFormat format) {
  switch (format) {
  case ConfigurationFormat::LammpsDump:
    return "lammps-dump";
  case ConfigurationFormat::LammpsData:
    return "lammps-data";
  case ConfigurationFormat::ExtendedXyz:
    return "xyz";
  }
  return "?";
}

ConfigurationFormat configuration_format_from_name(std::string_view name) {
  for (auto f : {ConfigurationFormat::LammpsDump, ConfigurationFormat::LammpsData,
                 ConfigurationFormat::ExtendedXyz})
    if (name == configuration_format_name(f))
      return f;
  throw InputError(fmt::format("unknown configuration format '{}': allowed are lammps-dump, "
                               "lammps-data, xyz",
                               name));
}

bool configuration_format_from_extension(const std::string& path, ConfigurationFormat& format) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".dump" || ext == ".lammpstrj")
    format = ConfigurationFormat::LammpsDump;
  else if (ext == ".data" || ext == ".lmp")
    format = ConfigurationFormat::LammpsData;
  else if (ext == ".xyz" || ext == ".extxyz")
    format = ConfigurationFormat::ExtendedXyz;
  else
    return false;
  return true;
}

void write_configuration(std::ostream& out, const Packing& p, ConfigurationFormat format,
                         const DiskLabels& labels) {
  check_labels(p, labels);
  const std::size_t n = p.size();
  const bool has_z = !labels.z.empty(), has_cls = !labels.cls.empty();
  const std::string l = exact(p.box);
  auto x = [&](std::size_t i) { return exact(wrapped(p.pos[2 * i], p.box)); };
  auto y = [&](std::size_t i) { return exact(wrapped(p.pos[2 * i + 1], p.box)); };
  auto extra = [&](std::size_t i) {
    std::string s;
    if (has_z)
      s += fmt::format(" {}", labels.z[i]);
    if (has_cls)
      s += fmt::format(" {}", labels.cls[i]);
    return s;
  };
  const double z_lo = -0.5 * z_thickness, z_hi = 0.5 * z_thickness;

  switch (format) {
  case ConfigurationFormat::LammpsDump: {
    out << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" << n << "\n";
    out << "ITEM: BOX BOUNDS pp pp pp\n0 " << l << "\n0 " << l << "\n"
        << exact(z_lo) << " " << exact(z_hi) << "\n";
    out << "ITEM: ATOMS id type x y z radius" << (has_z ? " z_contacts" : "")
        << (has_cls ? " class" : "") << "\n";
    for (std::size_t i = 0; i < n; ++i)
      out << i + 1 << " " << lammps_type(p.species[i]) << " " << x(i) << " " << y(i) << " 0 "
          << exact(p.radius[i]) << extra(i) << "\n";
    break;
  }
  case ConfigurationFormat::LammpsData: {
    // LAMMPS sets an atom_style sphere mass from the data file's density as
    // (4/3) pi r^3 density, in 2D too; bijam's disk mass is (d / d_L)^2 = 4 r^2
    // (m_L = 1), so density = 3 / (pi r). (With 'set ... density/disc' the
    // density to give is 4 / pi for every disk.)
    out << fmt::format("LAMMPS data file from bijam: {} disks, phi = {}, atom_style sphere, "
                       "dimension 2, d_L = 1, mass = (d/d_L)^2\n\n",
                       n, exact(p.phi()));
    out << n << " atoms\n2 atom types\n\n";
    out << "0 " << l << " xlo xhi\n0 " << l << " ylo yhi\n"
        << exact(z_lo) << " " << exact(z_hi) << " zlo zhi\n\n";
    out << "Atoms # sphere\n\n";
    for (std::size_t i = 0; i < n; ++i) {
      const double r = p.radius[i];
      out << i + 1 << " " << lammps_type(p.species[i]) << " " << exact(2.0 * r) << " "
          << exact(3.0 / (std::numbers::pi * r)) << " " << x(i) << " " << y(i) << " 0\n";
    }
    break;
  }
  case ConfigurationFormat::ExtendedXyz: {
    out << n << "\n";
    out << "Lattice=\"" << l << " 0 0 0 " << l << " 0 0 0 " << exact(z_thickness)
        << "\" Properties=species:S:1:pos:R:3:radius:R:1" << (has_z ? ":Z:I:1" : "")
        << (has_cls ? ":class:I:1" : "") << " pbc=\"T T F\"\n";
    for (std::size_t i = 0; i < n; ++i)
      out << (p.species[i] == Species::Large ? "L" : "S") << " " << x(i) << " " << y(i) << " 0 "
          << exact(p.radius[i]) << extra(i) << "\n";
    break;
  }
  }
}

void write_configuration_file(const std::string& path, const Packing& p, ConfigurationFormat format,
                              const DiskLabels& labels) {
  check_labels(p, labels);
  const std::string tmp = fmt::format("{}.tmp-{}", path, static_cast<long>(::getpid()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out)
        throw InputError(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
      write_configuration(out, p, format, labels);
      out.flush();
      if (!out)
        throw InputError(fmt::format("cannot write '{}': writing failed", path));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
      throw InputError(fmt::format("cannot write '{}': {}", path, ec.message()));
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

ReadConfiguration read_configuration(std::istream& in, ConfigurationFormat format,
                                     const std::string& name) {
  switch (format) {
  case ConfigurationFormat::LammpsDump:
    return read_lammps_dump(in, name);
  case ConfigurationFormat::LammpsData:
    return read_lammps_data(in, name);
  case ConfigurationFormat::ExtendedXyz:
    break;
  }
  return read_xyz(in, name);
}

ReadConfiguration read_configuration_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("cannot read configuration '{}': it is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot read configuration '{}': {}", path, std::strerror(errno)));
  ConfigurationFormat format{};
  if (!configuration_format_from_extension(path, format)) {
    std::string first;
    while (std::getline(in, first) && blank(first)) {
    }
    const auto t = split(first);
    long long n = 0;
    if (!t.empty() && t[0].substr(0, 5) == "ITEM:")
      format = ConfigurationFormat::LammpsDump;
    else if (t.size() == 1 && to_integer(t[0], n))
      format = ConfigurationFormat::ExtendedXyz;
    else
      format = ConfigurationFormat::LammpsData;
    in.clear();
    in.seekg(0);
  }
  return read_configuration(in, format, path);
}

Composition composition_of(const Packing& p) {
  Composition c;
  double r_large = 0.0, r_small = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool large = p.species[i] == Species::Large;
    double& r = large ? r_large : r_small;
    std::size_t& count = large ? c.n_large : c.n_small;
    if (count == 0)
      r = p.radius[i];
    else if (std::abs(p.radius[i] - r) > 1e-12 * r)
      throw InputError(fmt::format("disk {} has radius {}, another {} disk {}: a species has one "
                                   "size",
                                   i, p.radius[i], large ? "large" : "small", r));
    ++count;
  }
  if (c.n_large == 0)
    throw InputError("the packing holds no large disks");
  if (std::abs(r_large - 0.5) > 1e-12)
    throw InputError(fmt::format("the large radius is {}, not 1/2: lengths are not in units of "
                                 "the large diameter",
                                 r_large));
  c.delta = c.n_small > 0 ? r_small / r_large : 1.0;
  if (!(c.delta > 0.0 && c.delta <= 1.0))
    throw InputError(
        fmt::format("small disks of radius {} are not smaller than the large ones", r_small));
  const double d2 = c.delta * c.delta;
  const double nl = static_cast<double>(c.n_large), ns = static_cast<double>(c.n_small);
  c.xs = ns * d2 / (nl + ns * d2);
  c.fn = ns / (nl + ns);
  c.xs_requested = c.xs;
  return c;
}

} // namespace bijam
