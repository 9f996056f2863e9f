#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

// A small RAII layer over the HDF5 C API: just what bijam's result files need
// (groups, scalar attributes, 1-D and N x 2 datasets), with every HDF5 failure
// turned into an exception. hdf5.h stays out of this header so that including it
// does not pull the whole C API into every translation unit.
namespace bijam::hdf5 {

// Thrown for every failing HDF5 call, with what was being done and the innermost
// message of HDF5's error stack (whose automatic printing to stderr is switched off).
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

using Id = std::int64_t; // hid_t in HDF5 >= 1.10

// Owns one identifier and releases it with the function that matches its kind.
class Handle {
public:
  using Closer = int (*)(Id);
  Handle() = default;
  Handle(Id id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  ~Handle() { reset(); }

  Id get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() noexcept;
  // Like reset(), but throws if HDF5 reports that closing failed (for a file,
  // that is where buffered data is written, so the failure must not pass unseen).
  void close(const std::string& what);

private:
  Id id_ = -1;
  Closer closer_ = nullptr;
};

enum class AttributeKind { Bool, Int64, UInt64, Double, String, Other };

// What a dataset holds, written as its string attributes `units` and `description`
// (none when both are empty), so a file read without bijam's sources explains itself.
struct Doc {
  std::string_view units;
  std::string_view description;
};

struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> data; // row-major
};

// A group (or the root group of a file): holds attributes, groups and datasets.
// Groups made here track the creation order of their attributes and links, and
// listings come back in that order, so what is written in order reads back in order.
class Group {
public:
  Group() = default;
  Group(Handle h, std::string path) : handle_(std::move(h)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  Id id() const { return handle_.get(); }

  Group create_group(std::string_view name);
  Group open_group(std::string_view name) const;
  bool has(std::string_view name) const; // a link (group or dataset) of that name
  bool has_group(std::string_view name) const;
  std::vector<std::string> links() const;

  // Scalar attributes. Bools are stored as an 8-bit enum {FALSE = 0, TRUE = 1},
  // the type h5py reads as numpy.bool_; strings as fixed-length UTF-8 (h5py reads
  // them as bytes: .decode(), or python/bijam), so no string lives in the global
  // heap, whose damaged entries libhdf5 would follow into a crash.
  void set_string(std::string_view name, std::string_view value);
  void set_double(std::string_view name, double value);
  void set_int64(std::string_view name, std::int64_t value);
  void set_uint64(std::string_view name, std::uint64_t value);
  void set_bool(std::string_view name, bool value);

  bool has_attribute(std::string_view name) const;
  AttributeKind attribute_kind(std::string_view name) const;
  std::vector<std::string> attribute_names() const;
  std::string get_string(std::string_view name) const;
  double get_double(std::string_view name) const;
  std::int64_t get_int64(std::string_view name) const;
  std::uint64_t get_uint64(std::string_view name) const;
  bool get_bool(std::string_view name) const;

  // Datasets. 1-D of any length (zero included); a matrix is rows x cols, row-major.
  void write_doubles(std::string_view name, const std::vector<double>& v, const Doc& doc = {});
  void write_int64s(std::string_view name, const std::vector<std::int64_t>& v, const Doc& doc = {});
  void write_uint64s(std::string_view name, const std::vector<std::uint64_t>& v,
                     const Doc& doc = {});
  void write_uint8s(std::string_view name, const std::vector<std::uint8_t>& v, const Doc& doc = {});
  void write_strings(std::string_view name, const std::vector<std::string>& v, const Doc& doc = {});
  void write_matrix(std::string_view name, const std::vector<double>& data, std::size_t rows,
                    std::size_t cols, const Doc& doc = {});

  std::vector<double> read_doubles(std::string_view name) const;
  std::vector<std::int64_t> read_int64s(std::string_view name) const;
  std::vector<std::uint64_t> read_uint64s(std::string_view name) const;
  std::vector<std::uint8_t> read_uint8s(std::string_view name) const;
  std::vector<std::string> read_strings(std::string_view name) const;
  Matrix read_matrix(std::string_view name) const;

protected:
  Handle handle_;
  std::string path_; // for messages: file path, then the group's path inside it
};

enum class Access { ReadOnly, ReadWrite };

class File : public Group {
public:
  // Creates (truncating any existing file) or opens a file; throws Error on failure.
  static File create(const std::string& path);
  static File open(const std::string& path, Access access = Access::ReadOnly);
  // Whether the file exists and has an HDF5 signature (no exception for other files).
  static bool is_hdf5(const std::string& path);
  // Whether the file is HDF5 with a string attribute "kind" equal to `kind`: how every bijam
  // file is recognised (a run, sweep, convergence, scaling or analysis file); never throws.
  static bool is_of_kind(const std::string& path, const std::string& kind);

  // Flushes and closes, throwing if that fails; the destructor closes silently.
  void close();

private:
  File(Handle h, std::string path) : Group(std::move(h), path) {}
};

// Switches off HDF5's printing of its error stack to stderr; called by every
// entry point above, exposed for code that calls the C API directly.
void silence_error_printing();

} // namespace bijam::hdf5

namespace bijam {

// Every bijam HDF5 output (runs, sweeps, convergence studies) is written this way:
// fill writes a new file created at temporary_path(path), which is then closed,
// synced and renamed onto path (write_atomically in io/atomic_file.hpp).
void write_hdf5_atomically(const std::string& path, const std::function<void(hdf5::File&)>& fill);

} // namespace bijam
