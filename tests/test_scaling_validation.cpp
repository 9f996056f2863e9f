// Validation of the scaling study against the literature (O'Hern et al. 2003): the
// quench protocol's phi_J(N -> inf) for the 50:50 mixture, the critical exponents above
// J1, and what the second transition shows. Sized to run in a few minutes on two cores;
// the full measurement is `bijam scaling` (docs/validation.md, "Finite-size and critical scaling").
#include "fire/fire_backend.hpp"
#include "mixture_support.hpp"
#include "scaling/scaling.hpp"

#include <catch2/catch.hpp>

using namespace bijam;
using bijam::test::mixture_50_50;

namespace {

ScalingRun scaling_run(const RunRequest& r, FireProtocol protocol, std::size_t above) {
  FireSettings s;
  s.protocol = protocol;
  s.above_points = above;
  return finished_scaling_run(run_fire(r, s), r.composition.total(), fire_protocol_name(protocol),
                              "");
}

ScalingStudy study_of(const std::vector<std::size_t>& sizes, std::uint64_t seeds,
                      const std::vector<std::string>& protocols, const ContactLaw& law) {
  ScalingStudy st;
  st.sizes = sizes;
  for (std::uint64_t s = 1; s <= seeds; ++s)
    st.seeds.push_back(s);
  st.protocols = protocols;
  st.contact = contact_law_name(law);
  st.pressure_exponent = contact_law_info(law).force_exponent;
  return st;
}

const ExponentLine& exponent(const TransitionScaling& l, const std::string& name) {
  for (const ExponentLine& e : l.exponents)
    if (e.name == name)
      return e;
  FAIL("no exponent " << name);
  return l.exponents.front();
}

} // namespace

TEST_CASE("validation: 50:50 exponents at J1, N = 1024, quench: P ~ dphi (harmonic), "
          "dphi^1.5 (Hertz), Z - 4 ~ dphi^0.5",
          "[scaling][validation]") {
  for (const char* contact : {"harmonic", "hertz"}) {
    std::vector<ScalingRun> runs;
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      runs.push_back(scaling_run(mixture_50_50(1024, seed, contact), FireProtocol::Quench, 12));
    const ScalingStudy st = study_of({1024}, 3, {"quench"}, contact_law_from_name(contact));
    ScalingOptions opt;
    const ScalingAnalysis a = analyse_scaling(st, runs, opt);
    REQUIRE(a.lines.size() == 1);
    const ExponentLine& p = exponent(a.lines[0], "P");
    const ExponentLine& z = exponent(a.lines[0], "Z");
    WARN(contact << ": P exponent " << p.mean.mean << " ± " << p.mean.sem << ", Z exponent "
                 << z.mean.mean << " ± " << z.mean.sem << " (" << p.mean.count << " seeds)");
    CHECK(p.mean.count == 3);
    CHECK(p.mean.mean == Approx(p.expected).margin(0.1));
    CHECK(z.mean.mean == Approx(0.5).margin(0.1));
  }
}

TEST_CASE("validation: quench phi_J(N -> inf) of the 50:50 mixture within 0.002 of 0.842; "
          "the decompression protocol extrapolates higher",
          "[scaling][validation]") {
  std::vector<ScalingRun> runs;
  const std::vector<std::size_t> sizes{256, 512, 1024};
  for (std::size_t n : sizes)
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
      for (FireProtocol p : {FireProtocol::Quench, FireProtocol::Decompress})
        runs.push_back(scaling_run(mixture_50_50(n, seed, "harmonic"), p, 0));
  const ScalingStudy st = study_of(sizes, 6, {"quench", "decompress"}, Harmonic{});
  const ScalingAnalysis a = analyse_scaling(st, runs, ScalingOptions{});
  REQUIRE(a.lines.size() == 2);
  const TransitionScaling& quench = a.lines[0];
  const TransitionScaling& decompress = a.lines[1];
  REQUIRE(quench.protocol == "quench");
  for (const TransitionScaling* l : {&quench, &decompress}) {
    for (const SizeRow& r : l->sizes)
      WARN(l->protocol << " N = " << r.n << ": phi_J1 = " << r.stat.mean << " ± " << r.stat.std);
    WARN(l->protocol << " nu = 0.71: phi_J(inf) = " << l->fixed_nu.phi_inf << " ± "
                     << l->fixed_nu.phi_inf_error << "; nu free: " << l->free_nu.phi_inf << " ± "
                     << l->free_nu.phi_inf_error << " (" << l->free_nu.reason << ")");
  }
  REQUIRE(quench.fixed_nu.ok);
  CHECK(quench.fixed_nu.phi_inf == Approx(0.842).margin(0.002));
  CHECK(quench.fixed_nu.phi_inf_error < 0.002);
  REQUIRE(decompress.fixed_nu.ok);
  CHECK(decompress.fixed_nu.phi_inf > quench.fixed_nu.phi_inf + 2e-3);
}

TEST_CASE("validation: delta = 0.15, X_S = 0.1 on the quench protocol: the second transition and "
          "the response above it",
          "[scaling][validation]") {
  std::vector<ScalingRun> runs;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    RunRequest r;
    r.composition = composition_from_xs(0.15, 0.1, 1000);
    r.seed = seed;
    runs.push_back(scaling_run(r, FireProtocol::Quench, 12));
  }
  const ScalingStudy st = study_of({1000}, 2, {"quench"}, Hertz{});
  const ScalingAnalysis a = analyse_scaling(st, runs, ScalingOptions{});
  REQUIRE(a.lines.size() == 2);
  const TransitionScaling& j2 = a.lines[1];
  CHECK(j2.transition == 2);
  CHECK(j2.sizes[0].found == 2);
  for (const ExponentLine& e : j2.exponents) {
    WARN("J2 " << e.label << ": exponent " << e.mean.mean << " ± " << e.mean.sem << " ("
               << e.mean.count << " runs)");
    for (const auto& r : e.runs)
      if (r.fit.ok)
        CHECK(r.fit.exponent_error >= 0.0);
  }
  // The large disks' network is rigid already: the whole packing's pressure grows
  // linearly (its own linear response), not with a critical power.
  CHECK(exponent(j2, "P_excess").mean.mean == Approx(1.0).margin(0.2));
}
