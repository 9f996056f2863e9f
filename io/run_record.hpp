#pragma once

#include "backbone/run_result.hpp"
#include "io/hdf5_file.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bijam {

// The layout of a bijam result file, schema 4 (all names as written). Every
// dataset carries string attributes `units` and `description`.
//
//   /                 attributes: program = "bijam", version, schema, backend,
//                     contact, minimiser ("" for dem), seed, delta, xs_requested, xs, fn,
//                     N, N_L, N_S, converged, wall_s, force_evaluations,
//                     minimisations, steps
//   /parameters       one attribute per Parameters entry, in order, with its own type;
//                     /parameters/units: a string attribute per entry, its units
//   /transitions      count, phi_J1, index_J1, has_phi_J2 (+ phi_J2, index_J2 if present),
//                     n_S1_window, n_S1_window_states (the n_S the J2 rule compared)
//   /result           the flat summary (run_summary below) as attributes, null ones left
//                     out: what a reader wants first; derived, never read back;
//                     /result/units: a string attribute per key, its units
//   /traces/<branch>  one group per trace in order, one column dataset per
//                     StateObservables field under the summary's names without the
//                     transition number (phi, P, E, K, Z, Z_backbone, n_L, n_S,
//                     n_L_of_all, n_S_of_all, alpha, alpha_max, rattlers, the per-rule
//                     pruned_* and z4_* fractions), contacts, converged and bisection
//                     (1 for a state a bisection appended after the regular steps)
//   /states/J1, J2    present when captured: datasets positions (N x 2, not wrapped
//                     into the box), radii, species (0 large, 1 small), coordination
//                     (per-disk Z), class (0 rattler, 1 marginal, 2 backbone, under
//                     the run's rule), class_pruned and class_z4 (the same under each
//                     rule by name; absent from older files);
//                     attributes box and every StateObservables field
//   /warnings         1-D string dataset
inline constexpr const char* result_program = "bijam";
// Schema 2 added the per-rule backbone fractions to traces and states and n_S1_window
// to /transitions; schema 1 files are read with those as NaN (so a re-analysis under
// a rule they lack says it cannot, instead of inventing fractions).
// Schema 3 renamed the trace columns and state attributes to the summary's names
// (pressure -> P, n_large -> n_L, mean_overlap -> alpha, ...), the per-disk z to
// coordination, and added the traces' bisection flag; older files are read under
// their own names, their states all flagged regular.
// Schema 4 renamed the root's schema_version and wall_seconds to schema and wall_s
// (the names of the sweep files and the summary) and added the units groups.
inline constexpr std::int64_t result_schema = 4;
inline constexpr std::int64_t oldest_readable_schema = 1;

void write_run(hdf5::Group& root, const RunResult& result);
// build_compiler, build_flags, build_arch (-march), build_instruction_set: how the
// binary that writes a file was built, on every file's root (results are bitwise
// reproducible between builds that agree on these).
void write_build_provenance(hdf5::Group& root);
// Reads what write_run wrote; throws hdf5::Error for a missing or mistyped piece.
RunResult read_run(const hdf5::Group& root);

// Written atomically (io/atomic_file.hpp): a file at path is always complete.
void write_run_file(const std::string& path, const RunResult& result);
// Throws InputError for a file that is missing, not HDF5, not written by bijam,
// of a schema this build does not read, or damaged.
RunResult read_run_file(const std::string& path);

// A summary value: absent (JSON null) where the result has none, e.g. phi_J2 of a
// packing with one transition, and for any non-finite number.
using SummaryValue = std::optional<ParameterValue>;
using Summary = std::vector<std::pair<std::string, SummaryValue>>;

// The flat summary of a run: the one list of keys behind `bijam run --json`, the
// /result attributes and sweep tables. Keys, in order:
//   backend, contact, minimiser (null for dem), seed, delta, xs, xs_requested, fn,
//   N, N_L, N_S, converged, transitions (0 never jammed, 1 or 2), phi_J1, phi_J2,
//   then for k = 1 (at phi_J1) and k = 2 (at phi_J2; null without a second transition):
//   n_Lk, n_Sk (per-species backbone fractions), n_Lk_of_all, n_Sk_of_all (over N),
//   alphak (mean overlap / d_L), Zk (mean Z over all disks), Zk_backbone, Pk (pressure),
//   Ek (energy per disk), rattlersk (rattler fraction), backbone_disksk (N', spheres in 3D),
//   backbone_contactsk (contacts inside the backbone), isostatic_contactsk (d (N' - 1) + 1); after
//   the k = 1 block n_S1_window (n_S at phi_J1 as the second-transition rule read it); then wall_s,
//   force_evaluations, minimisations, steps, warnings (joined by "; ").
Summary run_summary(const RunResult& result);

// The units and description of a summary key (and of the table column of that name in
// sweep, convergence and scaling files) in the words of a dimension (io/dimension_words.hpp:
// P1 is in F_0/d_L^2 in 3D, N counts spheres); empty strings for a key run_summary lacks.
// The 2D default is for the study tables, whose writers do not know their runs' dimension.
struct SummaryKeyDoc {
  std::string units, description;
  hdf5::Doc doc() const { return {units, description}; }
};
SummaryKeyDoc summary_key_doc(const std::string& key, int dimension = 2);

} // namespace bijam
