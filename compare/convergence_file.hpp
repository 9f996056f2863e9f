#pragma once

#include "compare/convergence.hpp"

#include <cstdint>
#include <string>
#include <vector>

// The HDF5 record of a strain-rate study (`bijam converge -o FILE`), readable with
// h5dump, h5py and pandas:
//
//   /               attributes: program = "bijam", kind = "convergence", schema, version,
//                   delta, xs_requested, xs, fn, N, N_L, N_S, contact, seeds, rates,
//                   damping, run_arguments, command, tolerance, runs, failed, unconverged;
//                   datasets seeds, rates
//   /table          one column dataset per field, one row per run: run, group, seed,
//                   backend, damping, rate (NaN for fire), status, error, part, then the
//                   run summary (transitions, phi_J1, phi_J2, n_L1, n_S1, ...); NaN, -1
//                   and "" where absent
//   /fits/<regime>_J<k>      the rate fit of transition k: attributes (outcome,
//                   established, limit, limit_error, exponent, drift_per_decade, reason,
//                   ...) and the points (rate, mean, std, sem, fit_error, found, runs)
//   /verdicts/<regime>_J<k>  DEM at the slowest rate against FIRE: attributes
//                   (difference, difference_error, pairs, agreement, verdict, ...) and
//                   the per-seed differences
//   /runs/run-NNNN  every finished run in full, as a run file holds it (run_record.hpp)
namespace bijam {

inline constexpr const char* convergence_kind = "convergence";
inline constexpr std::int64_t convergence_schema = 1;

// Writes to a temporary beside path and renames it into place.
void write_convergence_file(const std::string& path, const ConvergenceStudy& study,
                            const std::vector<ConvergenceRun>& runs,
                            const ConvergenceAnalysis& analysis, const ConvergenceOptions& options);

// What a convergence file holds, read back: the study, every run (in full where
// it finished) and the options of the analysis, so that the analysis can be
// made again, e.g. on runs re-analysed under other definitions.
struct ConvergenceContents {
  ConvergenceStudy study;
  std::vector<ConvergenceRun> runs;
  ConvergenceOptions options;
};
// Throws InputError for a file that is not a readable convergence file.
ConvergenceContents read_convergence_file(const std::string& path);

// Whether path is an HDF5 file written by this command (any schema).
bool is_convergence_file(const std::string& path);

// The group name of a line under /fits and /verdicts, e.g. "overdamped_J1".
std::string convergence_line_name(const ConvergenceLine& line);

} // namespace bijam
