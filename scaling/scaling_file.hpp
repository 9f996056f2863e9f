#pragma once

#include "scaling/scaling.hpp"

#include <cstdint>
#include <string>
#include <vector>

// The HDF5 record of a scaling study (`bijam scaling -o FILE`), readable with h5dump,
// h5py and pandas:
//
//   /               attributes: program = "bijam", kind = "scaling", schema, version,
//                   delta, xs, fn, contact, sizes, seeds, protocols, run_arguments,
//                   command, fixed_nu, exponent_min_n, z_fit_min, z_iso, runs, failed,
//                   unconverged
//   /table          one column per field, one row per run: run, group, N, seed,
//                   protocol, status, error, part, transitions, phi_J1, phi_J2, wall_s
//   /sizes/<protocol>_J<k>      phi_J against N: datasets N, runs, found, mean, std,
//                   sem; groups free_nu and fixed_nu with the fit as attributes
//                   (ok, reason, nu, nu_lo, nu_hi, phi_inf, phi_inf_error, A, A_error,
//                   chi2, dof)
//   /exponents/<protocol>_J<k>/<name>   one power law above the transition: attributes
//                   label, expected, mean, std, sem, count, min_N; per run datasets N,
//                   seed, ok, exponent, exponent_error, amplitude, offset, points
//   /runs/run-NNNN  every finished run in full, as a run file holds it (run_record.hpp)
namespace bijam {

inline constexpr const char* scaling_kind = "scaling";
inline constexpr std::int64_t scaling_schema = 1;

// Writes to a temporary beside path and renames it into place.
void write_scaling_file(const std::string& path, const ScalingStudy& study,
                        const std::vector<ScalingRun>& runs, const ScalingAnalysis& analysis,
                        const ScalingOptions& options);

// Whether path is an HDF5 file written by `bijam scaling` (any schema).
bool is_scaling_file(const std::string& path);

// "quench_J1" and the like.
std::string scaling_line_name(const TransitionScaling& line);

} // namespace bijam
