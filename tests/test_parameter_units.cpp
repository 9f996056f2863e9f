// Every parameter a run records and every value of its summary has units
// (io/parameter_units.hpp, summary_key_doc), under both backends and the quench
// protocol, so the /parameters/units and /result/units groups are complete.

#include "backends/run_packing.hpp"
#include "io/parameter_units.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace bijam;

namespace {

void require_units(const RunResult& r) {
  REQUIRE_FALSE(r.parameters.values.empty());
  for (const auto& [key, value] : r.parameters.values) {
    INFO("parameter " << key);
    CHECK_FALSE(parameter_units(key).empty());
  }
  for (const auto& [key, value] : run_summary(r)) {
    INFO("summary key " << key);
    CHECK_FALSE(summary_key_doc(key).units.empty());
  }
}

RunRequest small_request() {
  RunRequest request;
  request.composition = composition_from_xs(0.5, 0.3, 32);
  request.seed = 1;
  return request;
}

} // namespace

TEST_CASE("every parameter and summary value of a FIRE run has units", "[units]") {
  require_units(run_packing(small_request(), FireSettings{}));
  FireSettings quench;
  quench.protocol = FireProtocol::Quench;
  quench.above_points = 2;
  require_units(run_packing(small_request(), quench));
}

TEST_CASE("every parameter and summary value of a DEM run has units", "[units]") {
  DemSettings dem;
  dem.rate = 1e-2;
  dem.compaction_rate = 1e-2;
  require_units(run_packing(small_request(), dem));
}

TEST_CASE("a key no backend writes has no units, so the table cannot hide a gap", "[units]") {
  CHECK(parameter_units("no_such_parameter").empty());
  CHECK(parameter_units("stage_II_no_such_field").empty());
  CHECK(parameter_units("stage_II_duration") == "t_c");
  CHECK(parameter_units("E_star") == "F_0/d_L^2");
}
