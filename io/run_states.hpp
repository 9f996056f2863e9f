#pragma once

#include "backbone/run_result.hpp"
#include "backbone/trace.hpp"
#include "io/hdf5_file.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <string>

// The traces and the full transition states of a run file (io/run_record.hpp):
// one table of the StateObservables fields, with their names in each schema,
// units and descriptions, so that trace columns and state attributes use the
// same names and neither forgets a field; and their writers and readers.
namespace bijam::detail {

inline std::int64_t as_int64(std::size_t n) {
  return static_cast<std::int64_t>(n);
}

// Throws hdf5::Error for a negative count, named by `what`.
inline std::size_t as_size(std::int64_t n, const std::string& what) {
  if (n < 0)
    throw hdf5::Error(fmt::format("{} is negative ({})", what, n));
  return static_cast<std::size_t>(n);
}

// /traces/<branch>: one dataset per field, one row per state, described in the words of the
// run's dimension (a Trace holds observables only, so the dimension comes beside it).
void write_trace(hdf5::Group& traces, const Trace& t, int dimension);
Trace read_trace(const hdf5::Group& traces, const std::string& branch, std::int64_t schema);

// /states/<name>: the observables as attributes, positions, radii, species, the
// per-disk coordination and class, described in the words of the packing's dimension.
void write_state(hdf5::Group& states, const std::string& name, const FullState& s);
FullState read_state(const hdf5::Group& states, const std::string& name, std::int64_t schema);

} // namespace bijam::detail
