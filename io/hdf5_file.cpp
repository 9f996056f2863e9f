#include "io/hdf5_file.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5_internal.hpp"
#include "io/input_file.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <type_traits>
#include <utility>

namespace bijam::hdf5 {

static_assert(std::is_same_v<Id, hid_t>, "hdf5::Id must be hid_t");

using namespace detail;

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

Handle group_creation_plist() {
  Handle p(check_id(H5Pcreate(H5P_GROUP_CREATE), "create group property list"), H5Pclose);
  check(H5Pset_link_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track link order");
  check(H5Pset_attr_creation_order(p.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "track attribute order");
  return p;
}

// Names of links or attributes in creation order where the group tracks it
// (every group bijam makes), otherwise in name order. Asking the group is not
// reliable (a reopened root group reports no order flags even where it keeps
// the order), so creation order is tried and name order is the fallback.
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

} // namespace

namespace detail {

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

Handle fixed_utf8_type(std::size_t bytes) {
  Handle t = type_handle(H5Tcopy(H5T_C_S1), "copy string type");
  check(H5Tset_size(t.get(), std::max<std::size_t>(bytes, 1)), "set string size");
  check(H5Tset_strpad(t.get(), H5T_STR_NULLTERM), "set string padding");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "set string charset");
  return t;
}

void check_fits_file(hid_t loc, hid_t type, std::size_t count, const std::string& what) {
  const std::size_t size = H5Tget_size(type);
  Handle file(check_id(H5Iget_file_id(loc), what), H5Fclose);
  hsize_t bytes = 0;
  check(H5Fget_filesize(file.get(), &bytes), what);
  if (size == 0 || (count > 0 && count > bytes / size + 1))
    throw Error(what + ": it claims " + std::to_string(count) + " values of " +
                std::to_string(size) + " bytes, more than the file's " + std::to_string(bytes) +
                " bytes hold (damaged)");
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

} // namespace detail

// The library is built thread-safe, and then the setting is per thread: a
// thread that only reads through groups opened elsewhere has to switch it off too.
namespace {

// A file whose last write failed (a full disk) stays in HDF5's tables of open files, and the
// library's exit-time cleanup then crashes trying to close it again (HDF5 1.10,
// H5F__close_cb from H5_term_library). So HDF5's own atexit is switched off before the
// library's first call, and bijam's runs the same cleanup (H5close) unless a write failed: it is
// still wanted otherwise, since a read of a damaged file leaves half-read object headers in
// HDF5's metadata cache that only the cleanup frees.
std::atomic<bool> a_write_failed{false};
const bool hdf5_cleanup_off_at_exit = [] {
  H5dont_atexit();
  std::atexit([] {
    if (!a_write_failed.load())
      H5close();
  });
  return true;
}();

} // namespace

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
  // The 1.8 format and later checksum every object header and the superblock, so a
  // damaged file is refused as such instead of being followed into garbage.
  check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST), "set format bounds");
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  return File(Handle(check_id(f, "cannot create HDF5 file '" + path + "'"), H5Fclose), path + ":/");
}

File File::open(const std::string& path, Access access) {
  require_regular_file(path, "HDF5 file");
  silence_error_printing();
  Handle fapl = file_access_plist();
  hid_t f =
      H5Fopen(path.c_str(), access == Access::ReadOnly ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl.get());
  return File(Handle(check_id(f, "cannot open HDF5 file '" + path + "'"), H5Fclose), path + ":/");
}

bool File::is_hdf5(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    return false; // H5Fis_hdf5 on a FIFO would block
  silence_error_printing();
  const htri_t rc = H5Fis_hdf5(path.c_str());
  if (rc < 0)
    H5Eclear2(H5E_DEFAULT);
  return rc > 0;
}

bool File::is_of_kind(const std::string& path, const std::string& kind) {
  if (!is_hdf5(path))
    return false;
  try {
    const File f = open(path);
    return f.has_attribute("kind") && f.attribute_kind("kind") == AttributeKind::String &&
           f.get_string("kind") == kind;
  } catch (const std::exception&) {
    return false;
  }
}

void File::close() {
  if (!handle_.valid())
    return;
  const std::string what = "cannot write HDF5 file '" + path_.substr(0, path_.size() - 2) + "'";
  check(H5Fflush(handle_.get(), H5F_SCOPE_GLOBAL), what);
  handle_.close(what);
}

} // namespace bijam::hdf5

namespace bijam {

namespace {

// The errno HDF5's own message names for a failed write ("errno = 28"), 0 if none.
int errno_in(const std::string& message) {
  const std::size_t at = message.find("errno = ");
  return at == std::string::npos ? 0 : std::atoi(message.c_str() + at + 8);
}

} // namespace

void write_hdf5_atomically(const std::string& path, const std::function<void(hdf5::File&)>& fill) {
  try {
    write_atomically(path, [&](const std::string& tmp) {
      hdf5::File f = hdf5::File::create(tmp);
      fill(f);
      f.close();
    });
  } catch (const hdf5::Error& e) {
    hdf5::a_write_failed = true; // the exit-time cleanup would crash on the failed file
    // A write HDF5 could not make (a full disk) says so in one line about path, not the
    // temporary, which is gone.
    if (const int err = errno_in(e.what()))
      throw WriteError(write_failure_text(path, err));
    throw;
  }
}

} // namespace bijam
