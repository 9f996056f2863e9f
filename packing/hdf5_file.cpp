#include "packing/hdf5_file.hpp"

#include <hdf5.h>

#include <cstring>
#include <type_traits>
#include <utility>

namespace bijam::hdf5 {

static_assert(std::is_same_v<Id, hid_t>, "hdf5::Id must be hid_t");

namespace {

// What HDF5 itself said, innermost first: the deepest entry names the cause
// (errno text, a missing object), the outermost only which API call failed.
herr_t collect_error(unsigned n, const H5E_error2_t* err, void* data) {
  auto& out = *static_cast<std::vector<std::string>*>(data);
  (void)n;
  if (err->desc && *err->desc)
    out.emplace_back(err->desc);
  return 0;
}

[[noreturn]] void fail(const std::string& what) {
  std::vector<std::string> stack;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &stack);
  H5Eclear2(H5E_DEFAULT);
  std::string msg = what;
  if (!stack.empty()) {
    msg += " (HDF5: ";
    msg += stack.front();
    if (stack.size() > 1 && stack.back() != stack.front()) {
      msg += "; ";
      msg += stack.back();
    }
    msg += ")";
  }
  throw Error(msg);
}

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0)
    fail(what);
  return id;
}

void check(herr_t rc, const std::string& what) {
  if (rc < 0)
    fail(what);
}

bool check_tri(htri_t rc, const std::string& what) {
  if (rc < 0)
    fail(what);
  return rc > 0;
}

// The C API wants NUL-terminated names; a string_view need not be one.
std::string z(std::string_view s) {
  return std::string(s);
}

Handle type_handle(hid_t id, const std::string& what) {
  return Handle(check_id(id, what), H5Tclose);
}

Handle utf8_string_type() {
  Handle t = type_handle(H5Tcopy(H5T_C_S1), "copy string type");
  check(H5Tset_size(t.get(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "set string charset");
  return t;
}

Handle bool_type() {
  Handle t = type_handle(H5Tenum_create(H5T_NATIVE_INT8), "create bool enum type");
  const std::int8_t f = 0, tr = 1;
  check(H5Tenum_insert(t.get(), "FALSE", &f), "insert FALSE");
  check(H5Tenum_insert(t.get(), "TRUE", &tr), "insert TRUE");
  return t;
}

Handle scalar_space() {
  return Handle(check_id(H5Screate(H5S_SCALAR), "create scalar space"), H5Sclose);
}

Handle simple_space(int rank, const hsize_t* dims) {
  return Handle(check_id(H5Screate_simple(rank, dims, nullptr), "create dataspace"), H5Sclose);
}

Handle group_creation_plist() {
  Handle p(check_id(H5Pcreate(H5P_GROUP_CREATE), "create group property list"), H5Pclose);
  check(H5Pset_link_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track link order");
  check(H5Pset_attr_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track attribute order");
  return p;
}

std::string join(const std::string& parent, std::string_view name) {
  std::string out = parent;
  if (out.empty() || out.back() != '/')
    out += '/';
  out += name;
  return out;
}

H5T_class_t type_class_of(hid_t type) {
  return H5Tget_class(type);
}

const char* class_name(H5T_class_t c) {
  switch (c) {
  case H5T_INTEGER:
    return "an integer";
  case H5T_FLOAT:
    return "a floating-point number";
  case H5T_STRING:
    return "a string";
  case H5T_ENUM:
    return "an enum";
  default:
    return "of an unsupported type";
  }
}

// Names of links or attributes in creation order where the group tracks it
// (every group bijam makes), otherwise in name order. Asking the group is not
// reliable (a reopened root group reports no order flags even where it keeps
// the order), so creation order is tried and name order is the fallback.
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

} // namespace

// The library is built thread-safe, and then the setting is per thread: a
// thread that only reads through groups opened elsewhere has to switch it off too.
void silence_error_printing() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

// ---- Handle -----------------------------------------------------------------

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), closer_(std::exchange(other.closer_, nullptr)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, -1);
    closer_ = std::exchange(other.closer_, nullptr);
  }
  return *this;
}

void Handle::reset() noexcept {
  if (id_ >= 0 && closer_) {
    if (closer_(id_) < 0)
      H5Eclear2(H5E_DEFAULT);
  }
  id_ = -1;
  closer_ = nullptr;
}

void Handle::close(const std::string& what) {
  if (id_ < 0 || !closer_)
    return;
  const herr_t rc = closer_(id_);
  id_ = -1;
  closer_ = nullptr;
  check(rc, what);
}

// ---- groups -----------------------------------------------------------------

Group Group::create_group(std::string_view name) {
  silence_error_printing();
  const std::string p = join(path_, name);
  Handle gcpl = group_creation_plist();
  hid_t g = H5Gcreate2(id(), z(name).c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT);
  return Group(Handle(check_id(g, "cannot create group " + p), H5Gclose), p);
}

Group Group::open_group(std::string_view name) const {
  silence_error_printing();
  const std::string p = join(path_, name);
  if (!has_group(name))
    throw Error("no group " + p);
  hid_t g = H5Gopen2(id(), z(name).c_str(), H5P_DEFAULT);
  return Group(Handle(check_id(g, "cannot open group " + p), H5Gclose), p);
}

bool Group::has(std::string_view name) const {
  const std::string n = z(name);
  if (n.empty() || n.find('/') != std::string::npos)
    return false;
  return check_tri(H5Lexists(id(), n.c_str(), H5P_DEFAULT), "cannot look up " + join(path_, name));
}

bool Group::has_group(std::string_view name) const {
  if (!has(name))
    return false;
  H5O_info_t info;
  check(H5Oget_info_by_name(id(), z(name).c_str(), &info, H5P_DEFAULT),
        "cannot inspect " + join(path_, name));
  return info.type == H5O_TYPE_GROUP;
}

std::vector<std::string> Group::links() const {
  silence_error_printing();
  std::vector<std::string> out;
  hsize_t idx = 0;
  if (H5Literate(id(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_link, &out) >= 0)
    return out;
  H5Eclear2(H5E_DEFAULT);
  out.clear();
  idx = 0;
  check(H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_link, &out),
        "cannot list " + path_);
  return out;
}

// ---- attributes -------------------------------------------------------------

namespace {

void write_attribute(hid_t loc, const std::string& where, std::string_view name, hid_t file_type,
                     hid_t mem_type, const void* value) {
  const std::string n = z(name);
  const std::string what = "cannot write attribute '" + n + "' of " + where;
  if (check_tri(H5Aexists(loc, n.c_str()), what))
    check(H5Adelete(loc, n.c_str()), what);
  Handle space = scalar_space();
  Handle attr(
      check_id(H5Acreate2(loc, n.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), what),
      H5Aclose);
  check(H5Awrite(attr.get(), mem_type, value), what);
  attr.close(what);
}

// The attribute and its stored type, after checking it is a scalar.
struct OpenAttribute {
  Handle attr, type;
  H5T_class_t cls;
};

OpenAttribute open_attribute(hid_t loc, const std::string& where, std::string_view name) {
  const std::string n = z(name);
  const std::string what = "cannot read attribute '" + n + "' of " + where;
  if (!check_tri(H5Aexists(loc, n.c_str()), what))
    throw Error("no attribute '" + n + "' in " + where);
  OpenAttribute a;
  a.attr = Handle(check_id(H5Aopen(loc, n.c_str(), H5P_DEFAULT), what), H5Aclose);
  a.type = type_handle(H5Aget_type(a.attr.get()), what);
  a.cls = type_class_of(a.type.get());
  Handle space(check_id(H5Aget_space(a.attr.get()), what), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Error("attribute '" + n + "' of " + where + " is not a scalar");
  return a;
}

[[noreturn]] void wrong_kind(const std::string& where, std::string_view name, H5T_class_t c,
                             const char* wanted) {
  throw Error("attribute '" + z(name) + "' of " + where + " is " + class_name(c) + ", not " +
              wanted);
}

} // namespace

void Group::set_string(std::string_view name, std::string_view value) {
  Handle t = utf8_string_type();
  const std::string v(value);
  const char* p = v.c_str();
  write_attribute(id(), path_, name, t.get(), t.get(), &p);
}

void Group::set_double(std::string_view name, double value) {
  write_attribute(id(), path_, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, &value);
}

void Group::set_int64(std::string_view name, std::int64_t value) {
  write_attribute(id(), path_, name, H5T_NATIVE_INT64, H5T_NATIVE_INT64, &value);
}

void Group::set_uint64(std::string_view name, std::uint64_t value) {
  write_attribute(id(), path_, name, H5T_NATIVE_UINT64, H5T_NATIVE_UINT64, &value);
}

void Group::set_bool(std::string_view name, bool value) {
  Handle t = bool_type();
  const std::int8_t v = value ? 1 : 0;
  write_attribute(id(), path_, name, t.get(), t.get(), &v);
}

bool Group::has_attribute(std::string_view name) const {
  return check_tri(H5Aexists(id(), z(name).c_str()),
                   "cannot look up attribute '" + z(name) + "' of " + path_);
}

AttributeKind Group::attribute_kind(std::string_view name) const {
  silence_error_printing();
  OpenAttribute a = open_attribute(id(), path_, name);
  switch (a.cls) {
  case H5T_FLOAT:
    return AttributeKind::Double;
  case H5T_STRING:
    return AttributeKind::String;
  case H5T_INTEGER:
    return H5Tget_sign(a.type.get()) == H5T_SGN_NONE ? AttributeKind::UInt64 : AttributeKind::Int64;
  case H5T_ENUM: {
    int members = H5Tget_nmembers(a.type.get());
    if (members != 2)
      return AttributeKind::Other;
    std::int8_t v = 0;
    if (H5Tenum_valueof(a.type.get(), "FALSE", &v) < 0 || v != 0 ||
        H5Tenum_valueof(a.type.get(), "TRUE", &v) < 0 || v != 1) {
      H5Eclear2(H5E_DEFAULT);
      return AttributeKind::Other;
    }
    return AttributeKind::Bool;
  }
  default:
    return AttributeKind::Other;
  }
}

std::vector<std::string> Group::attribute_names() const {
  silence_error_printing();
  std::vector<std::string> out;
  hsize_t idx = 0;
  if (H5Aiterate2(id(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attr, &out) >= 0)
    return out;
  H5Eclear2(H5E_DEFAULT);
  out.clear();
  idx = 0;
  check(H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &out),
        "cannot list the attributes of " + path_);
  return out;
}

std::string Group::get_string(std::string_view name) const {
  OpenAttribute a = open_attribute(id(), path_, name);
  if (a.cls != H5T_STRING)
    wrong_kind(path_, name, a.cls, "a string");
  const std::string what = "cannot read attribute '" + z(name) + "' of " + path_;
  if (check_tri(H5Tis_variable_str(a.type.get()), what)) {
    Handle mem = utf8_string_type();
    char* p = nullptr;
    check(H5Aread(a.attr.get(), mem.get(), &p), what);
    std::string out = p ? p : "";
    H5free_memory(p);
    return out;
  }
  const std::size_t size = H5Tget_size(a.type.get());
  std::string buf(size, '\0');
  check(H5Aread(a.attr.get(), a.type.get(), buf.data()), what);
  buf.resize(std::strlen(buf.c_str()));
  // Space-padded fixed strings (Fortran style) keep their padding otherwise.
  if (H5Tget_strpad(a.type.get()) == H5T_STR_SPACEPAD)
    while (!buf.empty() && buf.back() == ' ')
      buf.pop_back();
  return buf;
}

double Group::get_double(std::string_view name) const {
  OpenAttribute a = open_attribute(id(), path_, name);
  if (a.cls != H5T_FLOAT)
    wrong_kind(path_, name, a.cls, "a floating-point number");
  double v = 0.0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_DOUBLE, &v),
        "cannot read attribute '" + z(name) + "' of " + path_);
  return v;
}

std::int64_t Group::get_int64(std::string_view name) const {
  OpenAttribute a = open_attribute(id(), path_, name);
  if (a.cls != H5T_INTEGER)
    wrong_kind(path_, name, a.cls, "an integer");
  std::int64_t v = 0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_INT64, &v),
        "cannot read attribute '" + z(name) + "' of " + path_);
  return v;
}

std::uint64_t Group::get_uint64(std::string_view name) const {
  OpenAttribute a = open_attribute(id(), path_, name);
  if (a.cls != H5T_INTEGER)
    wrong_kind(path_, name, a.cls, "an integer");
  std::uint64_t v = 0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_UINT64, &v),
        "cannot read attribute '" + z(name) + "' of " + path_);
  return v;
}

bool Group::get_bool(std::string_view name) const {
  if (attribute_kind(name) == AttributeKind::Bool) {
    OpenAttribute a = open_attribute(id(), path_, name);
    Handle t = bool_type();
    std::int8_t v = 0;
    check(H5Aread(a.attr.get(), t.get(), &v),
          "cannot read attribute '" + z(name) + "' of " + path_);
    return v != 0;
  }
  OpenAttribute a = open_attribute(id(), path_, name);
  if (a.cls != H5T_INTEGER)
    wrong_kind(path_, name, a.cls, "a bool");
  return get_int64(name) != 0;
}

// ---- datasets ---------------------------------------------------------------

namespace {

void write_dataset(hid_t loc, const std::string& where, std::string_view name, int rank,
                   const hsize_t* dims, hid_t file_type, hid_t mem_type, const void* data,
                   bool empty) {
  const std::string n = z(name);
  const std::string what = "cannot write dataset " + join(where, n);
  Handle space = simple_space(rank, dims);
  Handle ds(check_id(H5Dcreate2(loc, n.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT),
                     what),
            H5Dclose);
  if (!empty)
    check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
  ds.close(what);
}

struct OpenDataset {
  Handle ds, type, space;
  H5T_class_t cls;
  std::vector<hsize_t> dims;
  std::size_t count = 0;
};

OpenDataset open_dataset(hid_t loc, const std::string& where, std::string_view name,
                         int want_rank) {
  const std::string n = z(name);
  const std::string p = join(where, n);
  const std::string what = "cannot read dataset " + p;
  if (n.empty() || n.find('/') != std::string::npos ||
      !check_tri(H5Lexists(loc, n.c_str(), H5P_DEFAULT), what))
    throw Error("no dataset " + p);
  OpenDataset d;
  d.ds = Handle(check_id(H5Dopen2(loc, n.c_str(), H5P_DEFAULT), what), H5Dclose);
  d.type = type_handle(H5Dget_type(d.ds.get()), what);
  d.cls = type_class_of(d.type.get());
  d.space = Handle(check_id(H5Dget_space(d.ds.get()), what), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(d.space.get());
  if (rank < 0)
    fail(what);
  if (rank != want_rank)
    throw Error("dataset " + p + " has " + std::to_string(rank) + " dimensions, expected " +
                std::to_string(want_rank));
  d.dims.resize(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(d.space.get(), d.dims.data(), nullptr), what);
  d.count = 1;
  for (hsize_t x : d.dims)
    d.count *= static_cast<std::size_t>(x);
  return d;
}

template <class T>
std::vector<T> read_numbers(hid_t loc, const std::string& where, std::string_view name,
                            H5T_class_t want, const char* wanted, hid_t mem_type) {
  OpenDataset d = open_dataset(loc, where, name, 1);
  if (d.cls != want)
    throw Error("dataset " + join(where, name) + " holds " + class_name(d.cls) + "s, not " +
                wanted);
  std::vector<T> out(d.count);
  if (!out.empty())
    check(H5Dread(d.ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "cannot read dataset " + join(where, name));
  return out;
}

} // namespace

void Group::write_doubles(std::string_view name, const std::vector<double>& v) {
  const hsize_t dims[1] = {v.size()};
  write_dataset(id(), path_, name, 1, dims, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, v.data(),
                v.empty());
}

void Group::write_int64s(std::string_view name, const std::vector<std::int64_t>& v) {
  const hsize_t dims[1] = {v.size()};
  write_dataset(id(), path_, name, 1, dims, H5T_NATIVE_INT64, H5T_NATIVE_INT64, v.data(),
                v.empty());
}

void Group::write_uint8s(std::string_view name, const std::vector<std::uint8_t>& v) {
  const hsize_t dims[1] = {v.size()};
  write_dataset(id(), path_, name, 1, dims, H5T_NATIVE_UINT8, H5T_NATIVE_UINT8, v.data(),
                v.empty());
}

void Group::write_strings(std::string_view name, const std::vector<std::string>& v) {
  std::vector<const char*> ptrs;
  ptrs.reserve(v.size());
  for (const auto& s : v)
    ptrs.push_back(s.c_str());
  Handle t = utf8_string_type();
  const hsize_t dims[1] = {v.size()};
  write_dataset(id(), path_, name, 1, dims, t.get(), t.get(), ptrs.data(), v.empty());
}

void Group::write_matrix(std::string_view name, const std::vector<double>& data, std::size_t rows,
                         std::size_t cols) {
  if (data.size() != rows * cols)
    throw Error("cannot write dataset " + join(path_, name) + ": " + std::to_string(data.size()) +
                " values do not fill " + std::to_string(rows) + " x " + std::to_string(cols));
  const hsize_t dims[2] = {rows, cols};
  write_dataset(id(), path_, name, 2, dims, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, data.data(),
                data.empty());
}

std::vector<double> Group::read_doubles(std::string_view name) const {
  return read_numbers<double>(id(), path_, name, H5T_FLOAT, "numbers", H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> Group::read_int64s(std::string_view name) const {
  return read_numbers<std::int64_t>(id(), path_, name, H5T_INTEGER, "integers", H5T_NATIVE_INT64);
}

std::vector<std::uint8_t> Group::read_uint8s(std::string_view name) const {
  return read_numbers<std::uint8_t>(id(), path_, name, H5T_INTEGER, "integers", H5T_NATIVE_UINT8);
}

std::vector<std::string> Group::read_strings(std::string_view name) const {
  OpenDataset d = open_dataset(id(), path_, name, 1);
  const std::string what = "cannot read dataset " + join(path_, name);
  if (d.cls != H5T_STRING)
    throw Error("dataset " + join(path_, name) + " holds " + class_name(d.cls) + "s, not strings");
  std::vector<std::string> out;
  out.reserve(d.count);
  if (d.count == 0)
    return out;
  if (check_tri(H5Tis_variable_str(d.type.get()), what)) {
    Handle mem = utf8_string_type();
    std::vector<char*> ptrs(d.count, nullptr);
    check(H5Dread(d.ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), what);
    for (char* p : ptrs)
      out.emplace_back(p ? p : "");
    check(H5Dvlen_reclaim(mem.get(), d.space.get(), H5P_DEFAULT, ptrs.data()), what);
    return out;
  }
  const std::size_t size = H5Tget_size(d.type.get());
  std::vector<char> buf(size * d.count + 1, '\0');
  check(H5Dread(d.ds.get(), d.type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), what);
  const bool spacepad = H5Tget_strpad(d.type.get()) == H5T_STR_SPACEPAD;
  for (std::size_t k = 0; k < d.count; ++k) {
    std::string s(buf.data() + k * size, size);
    s.resize(std::strlen(s.c_str()));
    if (spacepad)
      while (!s.empty() && s.back() == ' ')
        s.pop_back();
    out.push_back(std::move(s));
  }
  return out;
}

Matrix Group::read_matrix(std::string_view name) const {
  OpenDataset d = open_dataset(id(), path_, name, 2);
  if (d.cls != H5T_FLOAT)
    throw Error("dataset " + join(path_, name) + " holds " + class_name(d.cls) + "s, not numbers");
  Matrix m;
  m.rows = static_cast<std::size_t>(d.dims[0]);
  m.cols = static_cast<std::size_t>(d.dims[1]);
  m.data.resize(d.count);
  if (!m.data.empty())
    check(H5Dread(d.ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data.data()),
          "cannot read dataset " + join(path_, name));
  return m;
}

// ---- files ------------------------------------------------------------------

namespace {

Handle file_access_plist() {
  Handle p(check_id(H5Pcreate(H5P_FILE_ACCESS), "create file access property list"), H5Pclose);
  // Closing the file closes whatever is still open in it, so close() is where
  // everything reaches the disk and a forgotten handle cannot keep it open.
  check(H5Pset_fclose_degree(p.get(), H5F_CLOSE_STRONG), "set close degree");
  // Filesystems without flock (some NFS, Lustre setups) would otherwise refuse
  // every file; bijam never has two writers on one file.
  check(H5Pset_file_locking(p.get(), true, true), "set file locking");
  return p;
}

} // namespace

File File::create(const std::string& path) {
  silence_error_printing();
  Handle fcpl(check_id(H5Pcreate(H5P_FILE_CREATE), "create file creation property list"), H5Pclose);
  check(H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track link order");
  check(H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track attribute order");
  Handle fapl = file_access_plist();
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  return File(Handle(check_id(f, "cannot create HDF5 file '" + path + "'"), H5Fclose), path + ":/");
}

File File::open(const std::string& path, Access access) {
  silence_error_printing();
  Handle fapl = file_access_plist();
  hid_t f =
      H5Fopen(path.c_str(), access == Access::ReadOnly ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl.get());
  return File(Handle(check_id(f, "cannot open HDF5 file '" + path + "'"), H5Fclose), path + ":/");
}

bool File::is_hdf5(const std::string& path) {
  silence_error_printing();
  const htri_t rc = H5Fis_hdf5(path.c_str());
  if (rc < 0)
    H5Eclear2(H5E_DEFAULT);
  return rc > 0;
}

void File::close() {
  if (!handle_.valid())
    return;
  const std::string what = "cannot write HDF5 file '" + path_.substr(0, path_.size() - 2) + "'";
  check(H5Fflush(handle_.get(), H5F_SCOPE_GLOBAL), what);
  handle_.close(what);
}

} // namespace bijam::hdf5
