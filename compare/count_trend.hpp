#pragma once

#include <cstddef>
#include <string>
#include <vector>

// How often DEM finds a second transition against the strain rate, per damping regime, next
// to FIRE on the same disks: whether a second transition that DEM finds and minimisation
// does not goes away as the deformation slows (a dynamic effect) or stays (an inertial one).
namespace bijam {

struct ConvergenceRun;

struct CountAtRate {
  double rate = 0.0;
  std::size_t runs = 0, two = 0; // finished runs, and of them with two transitions
  double fraction = 0.0;         // two / runs
  // The binomial standard error sqrt(p (1 - p) / runs) at p = (two + 1) / (runs + 2), so that
  // 0 of 8 and 8 of 8 carry an error too.
  double error = 0.0;
  // Seeds finished both here and by FIRE whose counts differ, DEM's way (two against one) and
  // FIRE's way, and the exact two-sided sign test on them.
  std::size_t dem_extra = 0, fire_extra = 0;
  double sign_p = 1.0;
};

enum class CountVerdict { AgreesWithFire, ApproachesFire, Persists, Unknown };
const char* count_verdict_name(CountVerdict v); // "indistinguishable from FIRE", ...

struct CountTrend {
  std::string regime;
  std::vector<CountAtRate> rates; // fastest first
  std::size_t fire_runs = 0, fire_two = 0;
  double fire_fraction = 0.0, fire_error = 0.0;
  // The weighted straight line fraction = a + slope log10(rate) over the rates (weights
  // 1 / error^2): the change of the fraction per decade of rate; NaN with fewer than two rates.
  double slope = 0.0, slope_error = 0.0;
  // Decades below the slowest rate at which the line reaches FIRE's fraction (NaN when it
  // does not head there).
  double decades_to_fire = 0.0;
  CountVerdict verdict = CountVerdict::Unknown;
  std::string verdict_text; // one line
};

// The verdict, in this order: at the slowest rate the paired counts agree with FIRE's (sign
// test p >= 0.05); else the line heads towards FIRE's fraction as the rate falls, with a
// slope beyond 2 of its errors; else the difference persists.
std::vector<CountTrend> count_trends(const std::vector<ConvergenceRun>& runs,
                                     const std::vector<std::string>& regimes);

// The report.md section (`particles`: what the packings are, "disks" or "spheres") and the
// terminal lines.
std::string count_trends_markdown(const std::vector<CountTrend>& trends,
                                  const std::string& particles = "disks");
std::vector<std::string> count_trend_lines(const std::vector<CountTrend>& trends);

} // namespace bijam
