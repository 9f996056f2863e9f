// A new FIRE protocol is one file and one registration line: a test-only protocol (one
// compression branch, the transitions located on it) is added to the protocol table and run
// by name through run_fire, which sets it up, captures its transition states and measures the
// responses above them as for the built-in ones; the FIRE backend's options accept its name.
#include "backends/backend_registry.hpp"
#include "fire/fire_backend.hpp"
#include "fire/fire_protocols.hpp"
#include "mixture_support.hpp"
#include "packing/error.hpp"

#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <any>
#include <string>
#include <vector>

using namespace bijam;
using bijam::test::mixture_50_50;

namespace {

// phi0 to phi_max in steps of phi_step, minimised at each; phi_J read on the way up.
void compress_only(FireRun& fire) {
  const RunRequest& r = fire.request();
  RecordedBranch up("compress-only");
  up.add(fire.driver.relax_at(r.phi0), fire.packing());
  for (int k = 1;; ++k) {
    const double phi = std::min(r.phi0 + k * fire.settings.phi_step, r.phi_max);
    up.add(fire.driver.relax_at(phi), fire.packing());
    if (phi >= r.phi_max)
      break;
  }
  fire.run.locate(up.trace, fire.locator);
  fire.branches.push_back(std::move(up));
  fire.sites = {0, 0};
}

void record_compress_only(Parameters& p, const FireSettings& s) {
  p.set("compress_only_step", s.phi_step);
}

// The one registration line, run once by whichever test comes first.
bool compress_only_registered() {
  static const bool registered =
      fire_protocols().add("compress-only", {&compress_only, &record_compress_only});
  return registered;
}

FireSettings compress_only_settings() {
  FireSettings s;
  s.protocol = "compress-only";
  s.phi_step = 0.01;
  s.above_points = 2;
  return s;
}

std::size_t index_of(const Parameters& p, const std::string& key) {
  for (std::size_t k = 0; k < p.values.size(); ++k)
    if (p.values[k].first == key)
      return k;
  return p.values.size();
}

} // namespace

TEST_CASE("a test-only FIRE protocol registers by name and runs through run_fire",
          "[fire][protocol]") {
  REQUIRE(compress_only_registered());
  CHECK_FALSE(fire_protocols().add("compress-only", {&compress_only, {}})); // taken
  CHECK_FALSE(fire_protocols().add("", {&compress_only, {}}));
  const std::vector<std::string> names = fire_protocols().names();
  REQUIRE(names.size() >= 3);
  CHECK(names[0] == "decompress");
  CHECK(names[1] == "quench");
  CHECK(std::find(names.begin(), names.end(), "compress-only") != names.end());

  const RunResult r = run_fire(mixture_50_50(64, 2, "harmonic"), compress_only_settings());
  const ParameterValue* protocol = r.parameters.find("protocol");
  REQUIRE(protocol);
  CHECK(std::get<std::string>(*protocol) == "compress-only");
  // Its own parameter, where a protocol's parameters go: after the resolutions.
  const ParameterValue* step = r.parameters.find("compress_only_step");
  REQUIRE(step);
  CHECK(std::get<double>(*step) == 0.01);
  CHECK(index_of(r.parameters, "compress_only_step") ==
        index_of(r.parameters, "j2_resolution") + 1);
  CHECK(r.parameters.find("quench_step") == nullptr);

  // Its branch, the transition located on it, the captured state and the responses above it.
  REQUIRE_FALSE(r.traces.empty());
  CHECK(r.traces[0].branch == "compress-only");
  const Trace* up = r.trace("compress-only");
  REQUIRE(up);
  CHECK(up->states.front().phi == Approx(0.7));
  CHECK(up->states.back().phi == Approx(0.95));
  REQUIRE(r.transitions.count >= 1);
  CHECK(r.transitions.phi_j1 > 0.8);
  CHECK(r.transitions.phi_j1 < 0.9);
  CHECK(up->states[r.transitions.index_j1].phi == r.transitions.phi_j1);
  REQUIRE(r.state_j1);
  CHECK(r.state_j1->observables.phi == Approx(r.transitions.phi_j1));
  const Trace* above = r.trace("above_J1");
  REQUIRE(above);
  CHECK(above->states.size() == 3); // the transition state, then the two dphi
  CHECK(r.minimiser == "fire");
  CHECK(r.minimisations > up->states.size()); // the branch's, then the responses'
  CHECK(r.force_evaluations > r.minimisations);
  CHECK(r.converged);
}

TEST_CASE("the FIRE backend's --protocol takes any name in the table, and names them all",
          "[fire][protocol]") {
  REQUIRE(compress_only_registered());
  {
    CLI::App cmd;
    auto options = find_backend("fire").add_options(cmd);
    cmd.parse(std::vector<std::string>{"compress-only", "--protocol"}); // CLI11 reads from the back
    RunRequest rq = mixture_50_50(64, 2, "harmonic");
    const auto settings = std::any_cast<FireSettings>(options->settings(rq, std::nullopt));
    CHECK(settings.protocol.name == "compress-only");
  }
  {
    CLI::App cmd;
    auto options = find_backend("fire").add_options(cmd);
    cmd.parse(std::vector<std::string>{"anneal", "--protocol"});
    RunRequest rq = mixture_50_50(64, 2, "harmonic");
    CHECK_THROWS_WITH(options->settings(rq, std::nullopt),
                      "unknown protocol 'anneal': allowed are " + fire_protocols().names_text());
  }
  FireSettings s;
  s.protocol = "anneal";
  CHECK_THROWS_AS(run_fire(mixture_50_50(64, 2, "harmonic"), s), InputError);
  CHECK(fire_protocols().names_text().rfind("decompress, quench", 0) == 0);
}
