#pragma once

#include "io/hdf5_file.hpp"

// The units and descriptions of the run-table columns that `bijam converge` and
// `bijam scaling` files share (the summary's own keys take summary_key_doc's).
namespace bijam::study_table {

inline constexpr hdf5::Doc run{"index", "run number, the order of the study"};
inline constexpr hdf5::Doc group{
    "text", "the group under /runs that holds the run in full (empty if it failed)"};
inline constexpr hdf5::Doc status{"text", "ok, unconverged or failed"};
inline constexpr hdf5::Doc error{"text", "why a failed run failed (empty otherwise)"};
inline constexpr hdf5::Doc part{"text", "the part file the run was read from"};

} // namespace bijam::study_table
