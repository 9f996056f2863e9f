// A DEM protocol is one function and one add() line: a test-only protocol that skips the
// relaxation at phi0 is added to the table and run by name through run_dem, the path the
// command line takes, and its record shows the stages it ran and no others.
#include "dem/dem_backend.hpp"
#include "dem/dem_protocol.hpp"
#include "dem/dem_stages.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "run_parameters_support.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace bijam;
using bijam::test::number;

namespace {

int unrelaxed_runs = 0;

// Compacted to phi0 and compressed straight on to phi_max, no relaxation between, then
// decompressed as fast: the transitions read on the decompression.
DemBranches compact_compress_decompress(DemRun& dem) {
  ++unrelaxed_runs;
  compact_to_phi0(dem, "I");
  const auto never = [](const Trace&, double) { return false; };
  DemBranches out;
  out.branches.push_back(RecordedBranch::trace_only("compression"));
  sweep_branch(dem, "III", out.branches[0], dem.l0, dem.l_max, dem.settings.rate, never);
  out.branches.emplace_back("decompression", dem.loc);
  sweep_branch(dem, "IV", out.branches[1], dem.l_max, dem.l0, dem.settings.rate, never);
  out.located = 1;
  return out;
}

RunRequest small_request() {
  RunRequest r;
  r.composition = composition_from_fn(1.0 / 1.4, 0.5, 64);
  r.seed = 5;
  r.contact = contact_law_from_name("harmonic");
  return r;
}

DemSettings fast(const std::string& protocol) {
  DemSettings s;
  s.protocol = protocol;
  s.rate = 2e-3;
  s.compaction_rate = 1e-2;
  s.sample_dphi = 5e-4;
  s.damping = DampingRegime::Overdamped;
  s.decompression_margin = 0;
  return s;
}

} // namespace

TEST_CASE("a DEM protocol added to the table runs by name through run_dem", "[dem][protocol]") {
  REQUIRE(dem_protocols().add("unrelaxed-test", {"test only", compact_compress_decompress}));
  CHECK(dem_protocols().names() == std::vector<std::string>{"decompress", "unrelaxed-test"});

  const RunRequest r = small_request();
  const RunResult out = run_dem(r, fast("unrelaxed-test"));
  CHECK(unrelaxed_runs == 1);
  // Its own stages, and only those, are recorded; III starts where I ended.
  CHECK(out.parameters.find("stage_II_steps") == nullptr);
  CHECK(number(out, "stage_III_phi_start") == Approx(r.phi0).epsilon(1e-13));
  CHECK(number(out, "steps") == number(out, "stage_I_steps") + number(out, "stage_III_steps") +
                                    number(out, "stage_IV_steps"));
  // Decompressed at the compression's rate: the same strain in the same time.
  CHECK(number(out, "stage_IV_duration") ==
        Approx(number(out, "stage_III_duration")).epsilon(1e-6));
  REQUIRE(out.traces.size() == 2);
  CHECK(out.traces[0].branch == "compression");
  CHECK(out.traces[1].branch == "decompression");
  // The skeleton did the rest: transitions located on the decompression, its state kept.
  REQUIRE(out.transitions.count >= 1);
  CHECK(out.transitions.phi_j1 > r.phi0);
  CHECK(out.transitions.phi_j1 < r.phi_max);
  CHECK(out.state_j1.has_value());

  // The built-in protocol on the same disks relaxes at phi0 and is not called through it.
  const RunResult paper = run_dem(r, fast("decompress"));
  CHECK(unrelaxed_runs == 1);
  CHECK(number(paper, "stage_II_phi_start") == Approx(r.phi0).epsilon(1e-13));
  CHECK(number(paper, "stage_IV_duration") ==
        Approx(2.0 * number(paper, "stage_III_duration")).epsilon(1e-6));
}

TEST_CASE("a DEM protocol name is one of the table's, a taken one is not added again",
          "[dem][protocol][input]") {
  CHECK_FALSE(dem_protocols().add("decompress", {"again", compact_compress_decompress}));
  DemSettings s;
  s.protocol = "quench";
  const RunRequest r = small_request();
  CHECK_THROWS_AS(check_dem_settings(r, s), InputError);
  CHECK_THROWS_WITH(run_dem(r, s), Catch::StartsWith("unknown DEM protocol 'quench': allowed are "
                                                     "decompress"));
  CHECK(default_dem_protocol == std::string("decompress"));
  CHECK(DemSettings{}.protocol == "decompress");
}
