#pragma once

#include "backbone/run_result.hpp"
#include "compare/count_trend.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "stats/rate_fit.hpp"
#include "stats/seed_stat.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// The strain-rate study of `bijam converge`: DEM at several rates, in one or both
// damping regimes, and FIRE, all on the same seeded disks; per transition and
// regime, phi_J against the rate, its rate-zero limit, and DEM against FIRE.
namespace bijam {

// One run of the study, finished or failed.
struct ConvergenceRun {
  std::uint64_t seed = 0;
  std::string backend; // "fire" or "dem"
  std::string damping; // "paper" or "overdamped"; empty for fire
  double rate = 0.0;   // eps_dot t_c; NaN for fire
  std::string status;  // "ok", "unconverged" or "failed"
  std::string error;   // why a failed run failed
  std::string part;    // the part file it was read from (empty if failed)
  Summary summary;     // run_summary of the result; empty if failed
  std::optional<RunResult> result;

  // A summary value as a number; NaN when absent.
  double number(const std::string& key) const;
};

ConvergenceRun finished_run(RunResult result, const std::string& damping, double rate,
                            const std::string& part);
ConvergenceRun failed_run(std::uint64_t seed, const std::string& backend,
                          const std::string& damping, double rate, const std::string& error);

// What the study asked for, as the user gave it.
struct ConvergenceStudy {
  Composition composition; // of the request (the realised counts)
  std::string contact;
  std::vector<std::uint64_t> seeds;
  std::vector<double> rates;              // as given
  std::vector<std::string> dampings;      // as given
  std::vector<std::string> run_arguments; // the `bijam run` options passed through
  std::string command;                    // the command line, for the record
  double dem_resolution = 1e-4;           // phi resolution of a DEM phi_J (its trace spacing)
  double fire_resolution = 1e-5;          // bracket width of a FIRE phi_J1
};

struct ConvergenceOptions {
  // |DEM - FIRE| below this counts as agreement even where the seed errors are smaller.
  double tolerance = 1e-3;
  RateFitOptions fit;
};

// One rate of one line: the per-seed values and what the fit was given.
struct RateRow {
  double rate = 0.0;
  std::size_t runs = 0;  // finished runs at this rate
  std::size_t found = 0; // of them, with this transition
  SeedStat stat;
  double fit_error = 0.0; // the error the fit used (see ConvergenceLine::paired)
  std::vector<std::pair<std::uint64_t, double>> values; // (seed, phi_J)
};

enum class Agreement { Agree, WithinTolerance, Above, Below, Unknown };

// One transition in one damping regime.
struct ConvergenceLine {
  int transition = 1;         // 1 or 2
  std::string regime;         // "paper" or "overdamped"
  std::vector<RateRow> rates; // fastest first
  RateFit fit;
  // true: the fit's errors come from the scatter of each seed about its own mean over
  // the rates (every seed at every rate), which removes the seed-to-seed offset the
  // rates share; offset_error, the uncertainty of that shared offset, is added to
  // the limit. false: the standard error over the seeds at each rate (pooled).
  bool paired = false;
  // false: one seed per rate, so the scatter is unknown and the fit's errors are the
  // resolution alone; no limit is claimed then.
  bool errors_known = true;
  double offset_error = 0.0;
  double limit_error = 0.0; // the fit's, with the offset error in quadrature

  SeedStat fire;
  std::size_t fire_runs = 0, fire_found = 0;
  std::vector<std::pair<std::uint64_t, double>> fire_values;

  // DEM at the slowest rate with a value, against FIRE.
  double slowest_rate = 0.0;
  SeedStat dem;
  double difference = 0.0, difference_error = 0.0;
  std::size_t pairs = 0; // seeds with both; the difference is the mean of theirs if >= 2
  std::vector<std::pair<std::uint64_t, double>> differences; // (seed, DEM - FIRE)
  Agreement agreement = Agreement::Unknown;
  double limit_difference = 0.0, limit_difference_error = 0.0; // when a limit is established

  std::string verdict; // one line
};

struct ConvergenceAnalysis {
  std::vector<ConvergenceLine> lines; // J1 per regime, then J2 per regime where found
  std::vector<CountTrend> counts;     // per regime: how often two transitions, per rate
  std::size_t runs = 0, failed = 0, unconverged = 0;
  std::vector<std::string> notes; // failures and other things a reader should know
};

ConvergenceAnalysis analyse_convergence(const ConvergenceStudy& study,
                                        const std::vector<ConvergenceRun>& runs,
                                        const ConvergenceOptions& options);

const char* agreement_name(Agreement a);

} // namespace bijam
