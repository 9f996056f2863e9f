// The backend as a registered type: a test-only backend is one registry entry (a
// name, a settings parser, a run function) that fills in the protocol skeleton,
// and it runs through the same execute() and sweep batch runner as fire and dem.
#include "backbone/state.hpp"
#include "backends/backend_registry.hpp"
#include "backends/run_spec.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/named_registry.hpp"
#include "packing/neighbour_list.hpp"
#include "protocol/protocol_run.hpp"
#include "sweeps/batch_runner.hpp"

#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace bijam;
namespace fs = std::filesystem;

namespace {

// Affine compression and decompression of the seeded start, no relaxation: a
// canned protocol whose every state can be recomputed from the start alone.
struct AffineSettings {
  double step = 0.02;
};

class AffineOptions final : public BackendOptions {
public:
  explicit AffineOptions(CLI::App& cmd) {
    options_ = {cmd.add_option("--affine-step", s_.step, "step in phi")->group("affine backend")};
  }
  std::vector<CLI::Option*> options() const override { return options_; }
  BackendSettings settings(RunRequest& rq, std::optional<std::size_t> persistence) const override {
    if (!(s_.step > 0.0 && s_.step <= rq.phi_max - rq.phi0))
      throw InputError("--affine-step must lie in (0, phi_max - phi0]");
    rq.locator.criterion = RigidityCriterion::Energy;
    if (persistence)
      rq.locator.persistence = *persistence;
    return s_;
  }

private:
  AffineSettings s_;
  std::vector<CLI::Option*> options_;
};

Packing at(const Packing& start, double phi) {
  Packing p = start;
  p.set_phi(phi);
  return p;
}

RunResult run_affine(const RunRequest& request, const BackendSettings& settings) {
  const auto* s = std::any_cast<AffineSettings>(&settings);
  const double step = s ? s->step : AffineSettings{}.step;
  ProtocolRun run(request, "affine");
  run.record_header({{"step", step}});
  LocatorOptions loc = request.locator;
  loc.criterion = RigidityCriterion::Energy;
  auto observe = [&](const Packing& p) {
    NeighbourList list(run.skin);
    list.build(p);
    return observe_state(p, list, request.contact, request.network);
  };
  std::vector<RecordedBranch> branches;
  branches.push_back(RecordedBranch::trace_only("compression"));
  branches.emplace_back("decompression", loc);
  std::vector<double> phis;
  for (double phi = request.phi0; phi < request.phi_max; phi += step)
    phis.push_back(phi);
  phis.push_back(request.phi_max);
  for (double phi : phis) {
    const Packing p = at(run.packing, phi);
    branches[0].add(observe(p), p);
  }
  for (auto it = phis.rbegin(); it != phis.rend(); ++it) {
    const Packing p = at(run.packing, *it);
    branches[1].add(observe(p), p);
  }
  run.locate(branches[1].trace, loc);
  Packing placed = run.packing;
  run.capture(branches, {1, 1}, [&](const RecordedBranch& b, std::size_t i) -> const Packing* {
    if (!b.kept(i))
      return nullptr;
    placed.pos = b.positions[i];
    placed.box = b.boxes[i];
    return &placed;
  });
  run.result().force_evaluations = 2 * phis.size();
  return run.finish(branches);
}

Backend affine_backend() {
  Backend b;
  b.name = "affine";
  b.summary = "affine steps, no relaxation (a test)";
  b.add_options = [](CLI::App& cmd) { return std::make_unique<AffineOptions>(cmd); };
  b.run = run_affine;
  return b;
}

RunRequest small_request() {
  RunRequest r;
  r.composition = composition_from_xs(0.6, 0.3, 40);
  r.seed = 5;
  r.contact = Harmonic{};
  r.phi0 = 0.80;
  r.phi_max = 0.95;
  return r;
}

} // namespace

TEST_CASE("a test-only backend registers by name and runs through execute()", "[backends]") {
  static const bool registered = register_backend(affine_backend());
  REQUIRE(registered);
  CHECK_FALSE(register_backend(affine_backend())); // the name is taken
  CHECK_FALSE(register_backend(Backend{"incomplete", "", 1, {}, {}}));
  const std::vector<std::string> names = backend_names();
  REQUIRE(names.size() >= 3);
  CHECK(names[0] == "fire");
  CHECK(names[1] == "dem");
  CHECK(std::find(names.begin(), names.end(), "affine") != names.end());
  try {
    find_backend("nope");
    FAIL("an unknown backend was found");
  } catch (const InputError& e) {
    // names_text's list: "fire, dem or affine" (and any other registered here).
    CHECK(std::string(e.what()) == "unknown backend 'nope': allowed are " + names_text(names));
    CHECK(std::string(e.what()).find("allowed are fire, dem") != std::string::npos);
    CHECK(std::string(e.what()).find(" or ") != std::string::npos);
  }

  // Its settings parser, on a command line of its own.
  CLI::App cmd;
  auto options = find_backend("affine").add_options(cmd);
  cmd.parse(std::vector<std::string>{"0.03", "--affine-step"}); // CLI11 reads from the back
  RunRequest rq = small_request();
  rq.locator.criterion = RigidityCriterion::Pressure;
  const BackendSettings parsed = options->settings(rq, std::size_t{2});
  CHECK(std::any_cast<AffineSettings>(parsed).step == 0.03);
  CHECK(rq.locator.criterion == RigidityCriterion::Energy);
  CHECK(rq.locator.persistence == 2);

  RunSpec spec;
  spec.backend = "affine";
  spec.request = small_request();
  spec.settings = AffineSettings{0.01};
  const RunResult r = execute(spec);
  CHECK(r.backend == "affine");
  CHECK(r.contact == "harmonic");
  CHECK(r.seed == 5);
  REQUIRE(r.traces.size() == 2);
  CHECK(r.traces[0].branch == "compression");
  CHECK(r.traces[1].branch == "decompression");
  CHECK(r.traces[0].states.size() == r.traces[1].states.size());
  const ParameterValue* step = r.parameters.find("step");
  REQUIRE(step);
  CHECK(std::get<double>(*step) == 0.01);
  REQUIRE(r.parameters.values.size() >= 3);
  CHECK(r.parameters.values[0].first == "backend");
  CHECK(r.parameters.values[1].first == "step");
  CHECK(r.parameters.values[2].first == "contact");

  // The transition state the skeleton captured is the start rescaled to phi_J1,
  // measured afresh.
  REQUIRE(r.transitions.count >= 1);
  REQUIRE(r.state_j1);
  const Packing start = random_packing(spec.request.composition, spec.request.phi_init, 5);
  const Packing j1 = at(start, r.transitions.phi_j1);
  CHECK(r.state_j1->packing.pos == j1.pos);
  CHECK(r.state_j1->packing.box == j1.box);
  NeighbourList list(default_skin(start));
  list.build(j1);
  const StateObservables fresh =
      observe_state(j1, list, spec.request.contact, spec.request.network);
  CHECK(r.state_j1->observables.energy_per_particle == fresh.energy_per_particle);
  CHECK(r.state_j1->observables.contacts == fresh.contacts);
  CHECK(r.traces[1].states[r.transitions.index_j1].phi == r.transitions.phi_j1);

  // The skeleton's preamble and its warning hold for it as for fire and dem.
  RunSpec bad = spec;
  bad.request.phi0 = 0.96;
  CHECK_THROWS_AS(execute(bad), InputError);
  RunSpec never = spec;
  never.request.locator.energy_threshold = 1e300;
  const RunResult n = execute(never);
  CHECK(n.transitions.count == 0);
  CHECK_FALSE(n.state_j1);
  CHECK(std::find(n.warnings.begin(), n.warnings.end(),
                  "the packing never jammed on the decompression branch") != n.warnings.end());

  // A sweep's batch runner picks it by name like any other.
  const fs::path parts =
      fs::temp_directory_path() / ("bijam-backend-registry-" + std::to_string(::getpid()));
  fs::remove_all(parts);
  BatchTask task;
  task.name = "affine";
  task.arguments = {"--backend", "affine", "--affine-step", "0.01"};
  task.spec = spec;
  BatchOptions batch;
  batch.parts = parts.string();
  const BatchOutcome outcome = run_batch({task}, batch);
  REQUIRE(outcome.parts.size() == 1);
  REQUIRE_FALSE(outcome.parts[0].empty());
  const RunResult back = read_run_file(outcome.parts[0]);
  CHECK(back.backend == "affine");
  CHECK(back.transitions.phi_j1 == r.transitions.phi_j1);
  CHECK(back.state_j1->packing.pos == r.state_j1->packing.pos);
  fs::remove_all(parts);
}
