#pragma once

#include <cstddef>
#include <string>
#include <vector>

// The quantitative statements of Petit & Sperl's paper as checks on a measured diagram.
// Each statement is turned into an operational test by the thresholds of ClaimRules:
// those are choices, written down here and in docs/paper-comparison.md, and never tuned
// to a verdict. A check reports what was measured with its uncertainty (the seeds'
// scatter and the grid spacing) and one of three verdicts.
namespace bijam {

struct DiagramGrid;
namespace diagram {
struct DiagramAnalysis;
}

enum class ClaimVerdict { Holds, DoesNotHold, NotTestable };
const char* claim_verdict_name(ClaimVerdict v); // "holds", "does not hold", "not testable"

struct ClaimRules {
  // A statement about a region of the diagram holds when it is true at this fraction of
  // the region's measured grid points (one rule for every region statement).
  double region_fraction = 0.8;
  // The paper's emerging point and its own uncertainty: half its grid spacing next to it
  // (X_S steps of 0.05; size ratios 0.22, 0.25, 0.3).
  double xs_star = 0.21, delta_star = 0.25;
  double xs_star_error = 0.025, delta_star_error = 0.025;
  // "Two transitions for delta <= 0.22 at X_S < X_S*".
  double two_delta_max = 0.22;
  // "delta >= 0.65: phi_J flat over X_S 0.1-0.8, rising at the extremes": flat when its
  // range over the band is at most flat_band.
  double flat_delta_min = 0.65, flat_xs_lo = 0.1, flat_xs_hi = 0.8, flat_band = 0.01;
  // "delta < 0.65: a maximum of phi_J in X_S, more prominent at lower delta": the
  // prominence falls with delta when their rank correlation is at most this.
  double maximum_delta_max = 0.65, prominence_rank_max = -0.5;
  // "delta = 0.22: a plateau of phi_J2 over a range of X_S": at least plateau_points
  // consecutive compositions whose phi_J2 span at most plateau_band.
  double plateau_delta = 0.22, plateau_band = 0.005;
  std::size_t plateau_points = 3;
  double enhanced_delta = 0.15; // "delta = 0.15: phi_J2 enhanced" (against plateau_delta)
  // The fractions at the first transition: "n_L1 >= 90 % and n_S1 >= 70 %" at
  // delta >= 0.6; "n_L1 constant, n_S1 < 60 %" at 0.4 < delta < 0.6 (constant: a range of
  // at most nl_constant_band); "n_S1 low, n_L1 high" at delta <= 0.4, X_S <= 0.25 (low:
  // below ns1_low; high: at least nl1_high).
  double nl1_high = 0.9, ns1_high = 0.7, ns1_below = 0.6, nl_constant_band = 0.1;
  double ns1_low = 0.5, corner_delta_max = 0.4, corner_xs_max = 0.25;
  double residual_min = 0.1;                   // "n_S2 - n_S1 > 10 %"
  double alpha2_max = 0.01, alpha1_max = 1e-3; // "below 1 % of d_L", "near zero" (~1e-4)
  // Minima: "near" a place of the paper within min_near in delta and in X_S; "similar
  // phi_J" within similar_phi.
  double min_near = 0.1, similar_phi = 0.005;
  double global_min_delta = 0.8, global_min_xs = 0.4, local_min_delta = 0.35, local_min_xs = 0.05;
  double furnas_delta_max = 0.15; // Furnas is the delta -> 0 limit: checked at or below this
  // Its phi_mono comes from X_S = 0 or 1, --phi-mono, or size ratios at least this close to 1.
  double monodisperse_delta_min = 0.9;
  double fifty_fifty_onset = 0.05; // "for N_S/N_L = 1 the second transition sets in at X_S <= 0.05"
};

struct ClaimCheck {
  std::string id;        // a short stable name, e.g. "emerging-point"
  std::string statement; // the paper's statement
  std::string test;      // the operational test, with its thresholds
  std::string measured;  // what was measured, with uncertainties
  ClaimVerdict verdict = ClaimVerdict::NotTestable;
};

// The seeds' scatter of phi_J1 at one grid point, pooled over the points with two or more
// finished runs (NaN where none has): the error of a point mean is this / sqrt(runs).
double pooled_seed_scatter(const DiagramGrid& g, bool second = false);

// Every claim, in the paper's order.
std::vector<ClaimCheck> check_paper_claims(const diagram::DiagramAnalysis& a,
                                           const ClaimRules& rules = {});

// The report.md section "The paper's claims": one row per claim.
std::string paper_claims_markdown(const std::vector<ClaimCheck>& claims);

// The claims whose verdict differs under another definition.
struct ClaimChange {
  std::string definition; // e.g. "Z >= 4, N_S^c / N"
  ClaimCheck check;       // the check under that definition
  ClaimVerdict default_verdict = ClaimVerdict::NotTestable;
};
std::string claim_changes_markdown(const std::vector<ClaimChange>& changes,
                                   const std::vector<std::string>& definitions);

} // namespace bijam
