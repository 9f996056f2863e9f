// The one-line verdicts of `bijam converge` on planted studies.
#include "compare/convergence.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace bijam;

namespace {

ConvergenceRun planted(const std::string& backend, std::uint64_t seed, double phi_j1,
                       const std::string& damping, double rate) {
  RunResult r;
  r.backend = backend;
  r.contact = "hertz";
  r.seed = seed;
  r.composition.delta = 0.5;
  r.composition.n_large = 32;
  r.composition.n_small = 32;
  r.transitions.count = 1;
  r.transitions.phi_j1 = phi_j1;
  return finished_run(std::move(r), damping, rate, "part.h5");
}

} // namespace

TEST_CASE("a one-seed difference shows its resolution error, never ± 0.0000", "[convergence]") {
  ConvergenceStudy study;
  study.seeds = {1};
  study.rates = {1e-4};
  study.dampings = {"paper"};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ConvergenceRun> runs = {planted("fire", 1, 0.8450, "", nan),
                                            planted("dem", 1, 0.8496, "paper", 1e-4)};
  const ConvergenceAnalysis a = analyse_convergence(study, runs, {});
  REQUIRE_FALSE(a.lines.empty());
  const ConvergenceLine& j1 = a.lines.front();
  INFO(j1.verdict);
  REQUIRE(j1.pairs == 1);
  // The error is the resolution floor, hypot(1e-4, 1e-5) / sqrt(12) = 2.9e-5.
  CHECK(std::abs(j1.difference_error - std::hypot(1e-4, 1e-5) / std::sqrt(12.0)) < 1e-12);
  CHECK_THAT(j1.verdict, Catch::Contains("DEM above FIRE by 0.0046 ± 2.9e-05"));
  CHECK_THAT(j1.verdict, Catch::Contains("one seed"));
  CHECK_THAT(j1.verdict, !Catch::Contains("± 0.0000"));
}
