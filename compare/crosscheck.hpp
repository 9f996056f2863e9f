#pragma once

#include "stats/seed_stat.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

// `bijam compare A B`: two result files (sweeps or single runs, typically one per
// backend) point by point: phi_J1 and phi_J2 differences and transition counts at the
// grid points they have in common.
namespace bijam {

// One run (a sweep row or a run file), as plain numbers.
struct CrosscheckRun {
  double delta = 0.0;
  double xs_requested = 0.0; // the grid's composition as X_S (converted if given as f_n)
  double xs = 0.0, fn = 0.0; // realised; NaN for a failed run
  std::size_t n = 0;
  std::uint64_t seed = 0;
  bool finished = false; // false: the run failed
  int transitions = 0;
  double phi_j1 = 0.0, phi_j2 = 0.0; // NaN where absent
  // n_S at phi_J1 as the second-transition rule reads it (the window median);
  // NaN where absent.
  double n_s1 = std::numeric_limits<double>::quiet_NaN();
};

// One input file.
struct CrosscheckSide {
  std::string source; // the path, as given
  std::string kind;   // "sweep" or "run"
  std::string label;  // what it is, for people: backend, contact, minimiser
  std::vector<CrosscheckRun> runs;
  // Its role, for the equivalence map's order check: "fire" or "dem", and for DEM the damping
  // regime ("paper" or "overdamped"); empty where the file does not say.
  std::string backend, damping;
  // Of its packings: 2 disks, 3 spheres. Grid points match on (delta, X_S, N) alone, which a
  // file of disks and one of spheres share without being comparable.
  int dimension = 2;
};

// One side at one grid point.
struct CrosscheckCell {
  std::size_t runs = 0, failed = 0, two = 0; // finished runs, failed ones, with two transitions
  SeedValues phi_j1, phi_j2, transitions;    // per seed (transitions as a number)
  SeedValues n_s1;                           // per seed, where the run has it
  SeedStat j1, j2, ns1;
};

// A difference A - B with its one-sigma error (NaN when it cannot be estimated).
struct Difference {
  bool present = false; // both sides have this transition
  double value = 0.0, error = 0.0;
  std::size_t pairs = 0; // > 0: the mean of per-seed differences over this many seeds
};

struct CrosscheckPoint {
  double delta = 0.0, xs_requested = 0.0, xs = 0.0, fn = 0.0;
  std::size_t n = 0;
  CrosscheckCell a, b;
  Difference j1, j2;
  // Paired (both sides finished the same seeds): seeds whose transition counts differ.
  // Unpaired: 1 if most runs of one side find two transitions and most of the other one.
  std::size_t count_mismatch = 0;
  // Paired: of those seeds, the ones where A (B) finds more transitions than the other.
  std::size_t a_more = 0, b_more = 0;
  bool paired = false;
  // Runs left out because their seed is on one side only (the sides share at least
  // two seeds, and are compared on those).
  std::size_t unshared = 0;
};

struct Crosscheck {
  std::vector<CrosscheckPoint> points; // worst first: count mismatches, then |dphi_J1|
  std::size_t only_a = 0, only_b = 0;  // grid points in one file only
  // Over the points with phi_J1 on both sides.
  std::size_t compared_j1 = 0, compared_j2 = 0, significant_j1 = 0, significant_j2 = 0;
  double max_abs_j1 = 0.0, mean_j1 = 0.0, mean_abs_j1 = 0.0;
  long worst_j1 = -1; // the index in points where |dphi_J1| is largest, -1 if none
  double max_abs_j2 = 0.0, mean_j2 = 0.0;
  std::size_t mismatches = 0; // points with a count mismatch
  std::size_t unshared = 0;   // runs left out over all points (CrosscheckPoint::unshared)
};

// One side from several files of the same kind (more seeds of the same grid, run
// later): their runs together, the sources joined with " + ". Throws InputError if
// two files hold the same packing (grid point, N and seed) or packings of different
// dimensions.
CrosscheckSide pooled_side(const std::vector<CrosscheckSide>& parts);

// Throws InputError, naming both files and both dimensions, unless a and b are of one
// dimension.
void check_same_dimension(const CrosscheckSide& a, const CrosscheckSide& b);

// Matches the grid points (delta, X_S requested, N) of the two sides and compares them.
// Throws InputError if they are of different dimensions (check_same_dimension) or have no
// point in common.
Crosscheck crosscheck(const CrosscheckSide& a, const CrosscheckSide& b);

} // namespace bijam
