#include "backbone/transitions.hpp"
#include "dem/dem_backend.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "run_parameters_support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using namespace bijam;
using bijam::test::number;

namespace {

RunRequest small_request(const std::string& contact, std::size_t n, std::uint64_t seed) {
  RunRequest r;
  r.composition = composition_from_fn(1.0 / 1.4, 0.5, n);
  r.seed = seed;
  r.contact = contact_law_from_name(contact);
  return r;
}

// The DEM's rigidity rule as the run recorded it.
LocatorOptions out_locator(const RunResult& r) {
  LocatorOptions o;
  o.criterion = RigidityCriterion::Pressure;
  o.pressure_threshold = number(r, "pressure_threshold");
  o.min_nl = number(r, "min_nl");
  return o;
}

// A fast run: the protocol's structure, not converged physics.
DemSettings fast() {
  DemSettings s;
  s.rate = 2e-3;
  s.compaction_rate = 1e-2;
  s.sample_dphi = 5e-4;
  return s;
}

} // namespace

TEST_CASE("the stages start and end at the requested phi, the traces span them",
          "[dem][protocol]") {
  RunRequest r = small_request("hertz", 96, 2);
  r.phi0 = 0.72;
  r.phi_max = 0.93;
  DemSettings s = fast();
  s.decompression_margin = 0.0; // the whole of stage IV
  const RunResult out = run_dem(r, s);
  CHECK(out.backend == "dem");
  CHECK(out.contact == "hertz");
  CHECK(out.minimiser.empty());
  CHECK(number(out, "stage_I_phi_start") == Approx(r.phi_init).epsilon(1e-13));
  CHECK(number(out, "stage_I_phi_end") == Approx(r.phi0).epsilon(1e-13));
  CHECK(number(out, "stage_II_phi_start") == Approx(r.phi0).epsilon(1e-13));
  CHECK(number(out, "stage_II_phi_end") == Approx(r.phi0).epsilon(1e-13));
  CHECK(number(out, "stage_III_phi_end") == Approx(r.phi_max).epsilon(1e-13));
  CHECK(number(out, "stage_IV_phi_start") == Approx(r.phi_max).epsilon(1e-13));
  CHECK(number(out, "stage_IV_phi_end") == Approx(r.phi0).epsilon(1e-13));
  // The decompression is decompression_ratio times slower over the same strain.
  CHECK(number(out, "stage_IV_duration") ==
        Approx(s.decompression_ratio * number(out, "stage_III_duration")).epsilon(1e-6));
  CHECK(number(out, "steps") == number(out, "stage_I_steps") + number(out, "stage_II_steps") +
                                    number(out, "stage_III_steps") + number(out, "stage_IV_steps"));
  CHECK(out.steps == static_cast<std::size_t>(number(out, "steps")));
  CHECK(out.converged);

  const Trace* comp = out.trace("compression");
  const Trace* dec = out.trace("decompression");
  REQUIRE(comp);
  REQUIRE(dec);
  CHECK(comp->states.front().phi == Approx(r.phi0).epsilon(1e-13));
  CHECK(comp->states.back().phi == Approx(r.phi_max).epsilon(1e-13));
  CHECK(dec->states.front().phi == Approx(r.phi_max).epsilon(1e-13));
  CHECK(dec->states.back().phi == Approx(r.phi0).epsilon(1e-13));
  // Sampled every sample_dphi (within a few steps' worth of phi at this fast rate),
  // monotonically.
  for (const Trace* t : {comp, dec}) {
    const double sign = t == comp ? 1.0 : -1.0;
    for (std::size_t k = 1; k < t->states.size(); ++k) {
      const double d = sign * (t->states[k].phi - t->states[k - 1].phi);
      CHECK(d > 0.0);
      CHECK(d < s.sample_dphi * 1.2);
    }
    const double expected = (r.phi_max - r.phi0) / s.sample_dphi;
    CHECK(static_cast<double>(t->states.size()) == Approx(expected + 1.0).margin(1.0));
  }
  // Dense states carry pressure, sparse ones none; kinetic energy is recorded.
  CHECK(dec->states.front().pressure > 1e-3);
  CHECK(dec->states.front().kinetic_per_particle > 0.0);
  CHECK(dec->states.back().pressure < dec->states.front().pressure * 1e-3);
}

TEST_CASE("the result carries every setting and the states at the transitions", "[dem][protocol]") {
  const RunRequest r = small_request("harmonic", 128, 5);
  DemSettings s = fast();
  s.restitution = 0.7;
  s.steps_per_collision = 40;
  const RunResult out = run_dem(r, s);
  for (const char* key : {"rate",
                          "decompression_ratio",
                          "restitution",
                          "damping",
                          "background_damping",
                          "steps_per_collision",
                          "v0",
                          "relax_kinetic_threshold",
                          "sample_dphi",
                          "compaction_rate",
                          "relax_damping",
                          "relax_max_time",
                          "reference_strain",
                          "overlap_guard",
                          "pressure_threshold",
                          "persistence",
                          "dt",
                          "t_c",
                          "t_c_min",
                          "damping_psi",
                          "stage_III_duration",
                          "stage_IV_steps",
                          "skin",
                          "seed",
                          "delta",
                          "xs"}) {
    INFO(key);
    CHECK(out.parameters.find(key));
  }
  CHECK(number(out, "restitution") == 0.7);
  CHECK(number(out, "steps_per_collision") == 40);
  // Harmonic: t_c = pi sqrt(m*/k) for two large disks, dt = t_c(SS) / n = delta t_c / n.
  CHECK(number(out, "t_c") == Approx(M_PI * std::sqrt(0.5)).epsilon(1e-12));
  CHECK(number(out, "dt") == Approx((1.0 / 1.4) / 40.0).epsilon(1e-12));

  REQUIRE(out.transitions.count >= 1);
  REQUIRE(out.state_j1);
  const Trace* dec = out.trace("decompression");
  const StateObservables& at = dec->states[out.transitions.index_j1];
  // The stored state is the sampled one, re-measured from its positions.
  CHECK(out.state_j1->observables.phi == Approx(at.phi).epsilon(1e-12));
  CHECK(out.state_j1->observables.pressure == Approx(at.pressure).epsilon(1e-9));
  CHECK(out.state_j1->observables.n_large == at.n_large);
  CHECK(out.state_j1->packing.size() == 128);
  CHECK(out.state_j1->z.size() == 128);
  CHECK(at.pressure > number(out, "pressure_threshold"));
  // phi_J1 is where the rigid cluster dissolves, not where the pressure of the gas
  // below it does: the J1 state has a backbone; the next sample down is not rigid.
  CHECK(out.state_j1->observables.n_large >= LocatorOptions{}.min_nl);
  std::size_t backbone_disks = 0;
  for (ParticleClass c : out.state_j1->cls)
    backbone_disks += c == ParticleClass::Backbone;
  CHECK(backbone_disks > 0);
  for (const StateObservables& st : dec->states)
    if (st.phi < at.phi - 1e-12 && st.phi > at.phi - 1.5 * number(out, "sample_dphi"))
      CHECK_FALSE(is_rigid(st, out_locator(out)));
  CHECK(out.parameters.find("gas_pressure_below_j1"));
  CHECK(out.transitions.ns_j1_states >= 1);
}

TEST_CASE("stage IV ends the margin below a settled phi_J1 with the transitions of the "
          "whole decompression",
          "[dem][protocol]") {
  const RunRequest r = small_request("hertz", 96, 3);
  DemSettings whole = fast();
  whole.decompression_margin = 0.0;
  DemSettings cut = fast();
  cut.decompression_margin = 0.015;
  const RunResult a = run_dem(r, whole);
  const RunResult b = run_dem(r, cut);
  REQUIRE(a.transitions.count >= 1);
  CHECK(b.transitions.count == a.transitions.count);
  CHECK(b.transitions.phi_j1 == a.transitions.phi_j1);
  CHECK(b.transitions.phi_j2 == a.transitions.phi_j2);
  CHECK(b.transitions.ns_j1 == a.transitions.ns_j1);
  CHECK(number(b, "gas_pressure_below_j1") == number(a, "gas_pressure_below_j1"));
  // The cut branch is the whole one's first states, ending one sample past the margin.
  const Trace* dec_a = a.trace("decompression");
  const Trace* dec_b = b.trace("decompression");
  REQUIRE(dec_b->states.size() < dec_a->states.size());
  for (std::size_t k = 0; k < dec_b->states.size(); ++k)
    CHECK(dec_b->states[k].pressure == dec_a->states[k].pressure);
  const double end = number(b, "stage_IV_phi_end");
  CHECK(end <= a.transitions.phi_j1 - cut.decompression_margin);
  CHECK(end > a.transitions.phi_j1 - cut.decompression_margin - 1.5 * cut.sample_dphi);
  CHECK(number(b, "stage_IV_steps") < number(a, "stage_IV_steps"));
  CHECK(number(b, "decompression_margin") == 0.015);
}

TEST_CASE("same request same result, and the same seed gives the same initial disks as FIRE",
          "[dem][protocol]") {
  const RunRequest r = small_request("hertz", 64, 9);
  DemSettings s = fast();
  s.damping = DampingRegime::Overdamped;
  const RunResult a = run_dem(r, s);
  const RunResult b = run_dem(r, s);
  REQUIRE(a.traces[1].states.size() == b.traces[1].states.size());
  for (std::size_t k = 0; k < a.traces[1].states.size(); ++k)
    CHECK(a.traces[1].states[k].pressure == b.traces[1].states[k].pressure);
  CHECK(a.transitions.phi_j1 == b.transitions.phi_j1);
  // Giving the random packing explicitly is the same run.
  RunRequest given = r;
  given.initial = random_packing(r.composition, r.phi_init, r.seed);
  const RunResult c = run_dem(given, s);
  CHECK(c.transitions.phi_j1 == a.transitions.phi_j1);
  CHECK(number(a, "background_damping") == 1.0);
}

TEST_CASE("bad DEM settings are input errors", "[dem][input]") {
  const RunRequest r = small_request("hertz", 64, 1);
  auto rejects = [&](auto change) {
    DemSettings s;
    RunRequest q = r;
    change(s, q);
    CHECK_THROWS_AS(check_dem_settings(q, s), InputError);
    CHECK_THROWS_AS(run_dem(q, s), InputError);
  };
  rejects([](DemSettings& s, RunRequest&) { s.rate = 0.0; });
  rejects([](DemSettings& s, RunRequest&) { s.decompression_margin = -0.01; });
  rejects([](DemSettings& s, RunRequest&) { s.decompression_margin = 0.005; });
  rejects([](DemSettings& s, RunRequest&) { s.decompression_margin = std::nan(""); });
  rejects([](DemSettings& s, RunRequest&) { s.rate = -1e-4; });
  rejects([](DemSettings& s, RunRequest&) { s.rate = std::nan(""); });
  rejects([](DemSettings& s, RunRequest&) { s.restitution = 0.0; });
  rejects([](DemSettings& s, RunRequest&) { s.restitution = 1.01; });
  rejects([](DemSettings& s, RunRequest&) { s.steps_per_collision = 0; });
  rejects([](DemSettings& s, RunRequest&) { s.steps_per_collision = 3; });
  rejects([](DemSettings& s, RunRequest&) { s.steps_per_collision = 10000000; });
  rejects([](DemSettings& s, RunRequest&) { s.decompression_ratio = 0.0; });
  rejects([](DemSettings& s, RunRequest&) { s.background_damping = -1.0; });
  rejects([](DemSettings& s, RunRequest&) { s.sample_dphi = 0.0; });
  rejects([](DemSettings&, RunRequest& q) { q.phi_max = q.phi0; });
  // An unknown law cannot reach the request: it is refused where its name is parsed.
  CHECK_THROWS_AS(contact_law_from_name("hooke"), InputError);
  DemSettings ok;
  CHECK_NOTHROW(check_dem_settings(r, ok));
  ok.restitution = 1.0;
  CHECK_NOTHROW(check_dem_settings(r, ok));
}

TEST_CASE("an overlap beyond the guard stops the run with its stage and phi", "[dem][guard]") {
  const RunRequest r = small_request("harmonic", 64, 3);
  DemSettings s = fast();
  // Compression to phi_max = 0.95 drives overlaps to several % of a diameter; a
  // gentle stage I keeps the relaxing gas (stage II) well below that.
  s.compaction_rate = 1e-3;
  s.overlap_guard = 0.04;
  try {
    run_dem(r, s);
    FAIL("the guard did not trip");
  } catch (const DemInstability& e) {
    CHECK(e.stage() == "III");
    CHECK(e.phi() > 0.8);
    CHECK(e.phi() < 0.95);
    CHECK(std::string(e.what()).find("stage III") != std::string::npos);
  }
}
