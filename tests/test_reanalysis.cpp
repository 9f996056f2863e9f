// Re-locating the transitions of stored runs under other definitions, without
// re-simulating: against runs made with those definitions from the start.
#include "backbone/reanalysis.hpp"
#include "fire/fire_backend.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace bijam;

namespace {

RunRequest small_disks_request(BackboneRule rule) {
  RunRequest r;
  // Deep in the two-transition region (n_S1 0.27-0.43 per species, far from n_S* =
  // 0.6), so the second transition does not hang on the build's rounding.
  r.composition = composition_from_xs(0.1, 0.05, 1000);
  r.seed = 1;
  r.network.rule = rule;
  return r;
}

// The gap from a state of the trace to the next lower stored one.
double spacing_below(const Trace& t, double phi) {
  double below = -1.0;
  for (const StateObservables& s : t.states)
    if (s.phi < phi - 1e-12)
      below = std::max(below, s.phi);
  return below < 0.0 ? 0.0 : phi - below;
}

} // namespace

TEST_CASE("a run made under Z >= 4, re-analysed under the pruned rule, matches a pruned run",
          "[reanalysis]") {
  const RunResult paper = run_fire(small_disks_request(BackboneRule::Paper), FireSettings{});
  const RunResult pruned = run_fire(small_disks_request(BackboneRule::Pruned), FireSettings{});
  ReanalysisChoice to_pruned;
  to_pruned.rule = BackboneRule::Pruned;
  const RunResult re = reanalyse_run(paper, to_pruned);

  // The pruned run finds the paper's second transition; the Z >= 4 one cannot.
  REQUIRE(pruned.transitions.count == 2);
  CHECK(paper.transitions.count == 1);
  CHECK(re.transitions.count == pruned.transitions.count);
  // Rigidity is the same energy bisection under either rule.
  CHECK(re.transitions.phi_j1 == Approx(pruned.transitions.phi_j1).margin(1e-12));
  REQUIRE(re.transitions.phi_j2);
  // Without a bisection of its own, phi_J2 has the resolution of the stored points.
  const double spacing = spacing_below(*re.trace("decompression"), *re.transitions.phi_j2);
  CHECK(spacing > 0.0);
  CHECK(std::fabs(*re.transitions.phi_j2 - *pruned.transitions.phi_j2) <= spacing + 1e-12);
  CHECK(*re.transitions.phi_j2 >= *pruned.transitions.phi_j2 - 1e-12);

  // The J1 state is kept (same state) and its classes rebuilt under the new rule.
  REQUIRE(re.state_j1);
  CHECK(re.state_j1->observables.n_large ==
        Approx(pruned.state_j1->observables.n_large).margin(1e-12));
  CHECK(re.state_j1->observables.n_small ==
        Approx(pruned.state_j1->observables.n_small).margin(1e-12));
  // A transition re-located onto a trace point has no full state: its summary reads
  // the trace and leaves out what needs the disks (the isostaticity count).
  {
    ReanalysisChoice moved = to_pruned;
    moved.ns_of_all = true;
    const RunResult other = reanalyse_run(paper, moved);
    const Summary sum = run_summary(other);
    for (const auto& [key, value] : sum)
      if (key == "backbone_disks2" && other.transitions.count == 2 && !other.state_j2)
        CHECK_FALSE(value.has_value());
  }
  const ParameterValue* rule = re.parameters.find("backbone_rule");
  REQUIRE(rule);
  CHECK(std::get<std::string>(*rule) == "pruned");
  CHECK(std::get<bool>(*re.parameters.find("reanalysed")));
}

TEST_CASE("re-analysis with the run's own definitions reproduces its transitions", "[reanalysis]") {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 200);
  r.seed = 2;
  const RunResult run = run_fire(r, FireSettings{});
  const RunResult same = reanalyse_run(run, ReanalysisChoice{});
  CHECK(same.transitions.count == run.transitions.count);
  CHECK(same.transitions.phi_j1 == run.transitions.phi_j1);
  CHECK(same.transitions.index_j1 == run.transitions.index_j1);
  CHECK(same.transitions.ns_j1 == run.transitions.ns_j1);
  REQUIRE(same.state_j1);
  CHECK(same.state_j1->z == run.state_j1->z);

  // A threshold no state reaches moves nothing at J1 and removes any second transition.
  ReanalysisChoice unreachable;
  unreachable.ns_threshold = 1.0;
  unreachable.min_rise = 1.0;
  const RunResult none = reanalyse_run(run, unreachable);
  CHECK(none.transitions.count == 1);
  CHECK(none.transitions.phi_j1 == run.transitions.phi_j1);
}

TEST_CASE("a first transition at the end of the recorded branch is flagged, not reported as "
          "found",
          "[reanalysis]") {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 200);
  r.seed = 2;
  RunResult run = run_fire(r, FireSettings{});
  REQUIRE(run.transitions.count >= 1);
  auto has_end_warning = [](const RunResult& x) {
    for (const std::string& w : x.warnings)
      if (w.find("lowest state the branch recorded") != std::string::npos)
        return true;
    return false;
  };
  CHECK_FALSE(has_end_warning(reanalyse_run(run, ReanalysisChoice{})));
  // Cut the branch at phi_J1, as a DEM branch ended too early for other definitions.
  for (Trace& t : run.traces)
    if (t.branch == "decompression")
      std::erase_if(t.states,
                    [&](const StateObservables& s) { return s.phi < run.transitions.phi_j1; });
  run.state_j1.reset();
  run.state_j2.reset();
  CHECK(has_end_warning(reanalyse_run(run, ReanalysisChoice{})));
}

TEST_CASE("traces without the other rule's fractions are refused, not invented", "[reanalysis]") {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 100);
  r.seed = 3;
  RunResult run = run_fire(r, FireSettings{});
  // What a schema 1 file reads back as: the Z >= 4 fractions unknown.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Trace& t : run.traces)
    for (StateObservables& s : t.states)
      s.z4_n_large = s.z4_n_small = s.z4_n_large_of_all = s.z4_n_small_of_all = nan;
  ReanalysisChoice to_paper;
  to_paper.rule = BackboneRule::Paper;
  CHECK_THROWS_AS(reanalyse_run(run, to_paper), InputError);
  CHECK_THROWS_WITH(reanalyse_run(run, to_paper), Catch::Contains("schema 1"));
  // Its own rule still works: the chosen-rule fields stand in for it.
  for (Trace& t : run.traces)
    for (StateObservables& s : t.states)
      s.pruned_n_large = s.pruned_n_small = s.pruned_n_large_of_all = s.pruned_n_small_of_all = nan;
  CHECK(reanalyse_run(run, ReanalysisChoice{}).transitions.count >= 1);
}

TEST_CASE("the locator is rebuilt from the parameters a run records", "[reanalysis]") {
  RunRequest r;
  r.composition = composition_from_xs(0.5, 0.3, 100);
  r.locator.ns_threshold = 0.55;
  r.locator.min_gap = 0.007;
  r.locator.ns_of_all = true;
  const RunResult run = run_fire(r, FireSettings{});
  const LocatorOptions o = locator_from_parameters(run.parameters);
  CHECK(o.criterion == RigidityCriterion::Energy);
  CHECK(o.ns_threshold == 0.55);
  CHECK(o.min_gap == 0.007);
  CHECK(o.ns_of_all);
  CHECK(o.ns1_window == r.locator.ns1_window);
  CHECK_THROWS_AS(locator_from_parameters(Parameters{}), InputError);
}
