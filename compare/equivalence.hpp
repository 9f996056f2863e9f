#pragma once

#include "compare/crosscheck.hpp"
#include "packing/name_table.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

// The equivalence map: does slow DEM give the jamming diagram that energy
// minimisation gives? Overdamped DEM - FIRE and paper-damped DEM - FIRE at every
// common grid point, paired by seed (same seed = same initial disks).
namespace bijam {

// When a point's transition counts agree. EverySeed: every paired seed finds the
// same number of transitions in both files. SignTest: the seeds that differ are
// not significantly more often one side's extra second transition than the
// other's (exact two-sided sign test at count_alpha), at the point and over the
// whole map. Where the count is decided by a few small disks either way (n_S1 at
// n_S*), the same physics gives a seed's count by chance on each side, and
// EverySeed fails there more often the more seeds are run; SignTest asks whether
// the two sides find second transitions equally often. SignTest is the default:
// EverySeed failed FIRE against FIRE itself at a step of 0.004 instead of 0.005 (the
// same minimisation, same disks, seeds 5-8) at 5 of the 42 crosscheck points, the
// rate at which it failed overdamped DEM against FIRE (docs/validation.md, "DEM against
// minimisation").
enum class CountRule { EverySeed, SignTest };
inline constexpr NameTable<CountRule, 2> count_rule_names{
    {{{CountRule::EverySeed, "every-seed"}, {CountRule::SignTest, "sign-test"}}}};

struct EquivalenceOptions {
  double phi_tolerance = 0.002; // |DEM - FIRE| of phi_J1 at or below this agrees...
  double sigmas = 2.0;          // ...and so does one within this many standard errors
  // The standard error of a point's mean difference: from the scatter of the
  // per-seed differences pooled over every point of the regime (true), or from
  // the point's own seeds alone (false). With two seeds a point's own error has
  // one degree of freedom: it is as likely to come out ten times too small as
  // right, and "2 standard errors" then rejects by chance; the pooled one has a
  // degree of freedom per point.
  bool pooled_errors = true;
  double required_fraction = 0.9; // of the points, for the overall verdict
  CountRule count_rule = CountRule::SignTest;
  double count_alpha = 0.05; // SignTest: a split whose p-value is below this differs
  // n_S* of the second-transition rule the files were analysed with: a count
  // mismatch where n_S1 lies within ns_margin of it is named borderline.
  double ns_threshold = 0.6;
  double ns_margin = 0.1;
};

// One DEM regime against FIRE at one grid point.
struct RegimeVerdict {
  bool present = false;      // the point is in both files
  bool counts_agree = false; // by options.count_rule
  bool counts_agree_every_seed = false;
  bool counts_agree_sign_test = false;
  double count_p = 1.0;            // the sign test's p-value of that split
  bool j1_agree = false;           // phi_J1 within the tolerance or the sigmas
  bool j1_agree_own_error = false; // the same with the point's own standard error
  double j1_error = 0.0;           // the standard error the verdict used
  std::string verdict;             // "agree", or what differs and its likely cause
};

struct EquivalencePoint {
  double delta = 0.0, xs_requested = 0.0;
  std::size_t n = 0;
  std::optional<CrosscheckPoint> overdamped, paper; // A = DEM, B = FIRE
  RegimeVerdict overdamped_verdict, paper_verdict;
};

struct RegimeSummary {
  std::size_t points = 0, counts_agree = 0, j1_agree = 0, both_agree = 0;
  double mean_j1 = 0.0;           // mean of DEM - FIRE over the points with phi_J1 on both
  std::size_t significant_j1 = 0; // points where it exceeds the sigmas
  bool passes = false;            // both fractions reach required_fraction
  // The pooled standard deviation of one seed's DEM - FIRE of phi_J1 about its
  // point's mean, and its degrees of freedom (NaN, 0 without two paired seeds).
  double pooled_sd = 0.0;
  std::size_t pooled_dof = 0;
  std::size_t j1_agree_own_error = 0; // points agreeing with their own errors instead
  // Under each count rule, whatever the verdict used.
  std::size_t counts_agree_every_seed = 0, counts_agree_sign_test = 0;
  // Over every paired seed of the map: how many there are, how many differ each way,
  // and the sign test of that split (SignTest fails the whole map below count_alpha).
  std::size_t paired_seeds = 0, dem_more = 0, fire_more = 0;
  double count_p = 1.0;
  // Runs left out where one file holds seeds of a point the other lacks (the point
  // is compared on the seeds both hold).
  std::size_t unshared = 0;
};

struct Equivalence {
  EquivalenceOptions options;
  std::vector<EquivalencePoint> points; // by delta, then X_S
  RegimeSummary overdamped, paper;
  bool has_paper = false;
};

// Throws InputError if the DEM files share no grid point with the FIRE file.
Equivalence equivalence(const CrosscheckSide& fire, const CrosscheckSide& overdamped,
                        const CrosscheckSide* paper, const EquivalenceOptions& options = {});

} // namespace bijam
