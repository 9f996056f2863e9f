#pragma once

#include "io/hdf5_file.hpp"

#include <hdf5.h>

#include <string>
#include <string_view>

// What hdf5_file.cpp, hdf5_attributes.cpp and hdf5_datasets.cpp share: turning
// failing C API calls into hdf5::Error with HDF5's own innermost message, and
// the types and spaces bijam's files are made of. Only io/hdf5_*.cpp include it.
namespace bijam::hdf5::detail {

// Throws Error(what), with the innermost and outermost entries of HDF5's error stack.
[[noreturn]] void fail(const std::string& what);
hid_t check_id(hid_t id, const std::string& what);
void check(herr_t rc, const std::string& what);
bool check_tri(htri_t rc, const std::string& what);

// The C API wants NUL-terminated names; a string_view need not be one.
std::string z(std::string_view s);
// parent + "/" + name, for messages.
std::string join(const std::string& parent, std::string_view name);

Handle type_handle(hid_t id, const std::string& what);
// Variable-length UTF-8: only for reading files of other writers (bijam writes
// fixed-length strings, see fixed_utf8_type).
Handle utf8_string_type();
// Fixed-length UTF-8 of `bytes` bytes, NUL-terminated. Its characters live in the
// attribute or dataset itself, not in the file's global heap, whose damaged
// entries libhdf5 follows without checks (a flipped byte crashed H5HG_read).
Handle fixed_utf8_type(std::size_t bytes);
// Throws Error unless `count` values of `type` can be stored in the file that
// holds `loc`: a damaged dataspace must not make a reader allocate terabytes.
void check_fits_file(hid_t loc, hid_t type, std::size_t count, const std::string& what);
// A scalar fixed-length UTF-8 attribute `name` on the object `loc` (a group or a
// dataset), replacing one of that name.
void write_string_attribute(hid_t loc, const std::string& where, std::string_view name,
                            std::string_view value);
// An 8-bit enum {FALSE = 0, TRUE = 1}, the type h5py reads as numpy.bool_.
Handle bool_type();
Handle scalar_space();
Handle simple_space(int rank, const hsize_t* dims);
H5T_class_t type_class_of(hid_t type);
// "an integer", "a string", ...: what a mistyped object holds, for messages.
const char* class_name(H5T_class_t c);

} // namespace bijam::hdf5::detail
