// The contact law as a registered type: a law is one struct (its own file in
// packing/), registered by its entry in a variant; everything a backend asks of
// it comes from the registry, and nothing outside packing/ compares law names.
// A test-only law shows that a new one needs nothing else: the registry parses
// it, and the production force kernel (the SIMD two-pass loop) runs it exactly.
#include "packing/contact_law.hpp"
#include "packing/elastic_force_kernel.hpp"
#include "packing/error.hpp"
#include "packing/initial_configuration.hpp"
#include "packing/neighbour_list.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace bijam;

namespace {

// A Hookean spring whose force is cut off at the overlap alpha_c: F = k alpha
// below it and k alpha_c beyond (a yielding contact), U continuous with dU/dalpha = F.
// It has a kink, and so tests the kernel away from smooth power laws.
struct HookeanCutoff {
  double k = 1.0;
  double alpha_c = 0.02;

  static constexpr const char* name = "hooke-cutoff";
  static constexpr const char* constant_name = "k";
  double constant() const { return k; }
  static constexpr const char* time_unit = "sqrt(m_L / k)";
  static constexpr double force_exponent = 1.0;
  static constexpr double closed_form_psi_per_beta = -2.0;
  static constexpr double dem_pressure_threshold = 2e-5;

  PairTerms pair(double alpha, double /*reff*/) const {
    // Written without branches on the overlap, so the kernel's first pass stays SIMD.
    const double a = std::min(alpha, alpha_c);
    return {k * a, k * a * (alpha - 0.5 * a)};
  }
  double secant_stiffness(double alpha, double reff) const {
    return alpha > 0.0 ? pair(alpha, reff).force / alpha : k;
  }
  double tangent_stiffness(double alpha, double /*reff*/) const {
    return alpha < alpha_c ? k : 0.0;
  }
};

// A law with its energy but without the stiffnesses the damping and the Hessian need, or
// without a name: not a contact law, and the registry refuses it at compile time.
struct WithoutStiffness {
  static constexpr const char* name = "half";
  static constexpr const char* constant_name = "k";
  double constant() const { return 1.0; }
  static constexpr const char* time_unit = "sqrt(m_L / k)";
  static constexpr double force_exponent = 1.0;
  static constexpr double closed_form_psi_per_beta = -2.0;
  static constexpr double dem_pressure_threshold = 2e-5;
  PairTerms pair(double alpha, double) const { return {alpha, 0.5 * alpha * alpha}; }
};
struct WithoutName {
  double constant() const { return 1.0; }
  PairTerms pair(double alpha, double) const { return {alpha, 0.5 * alpha * alpha}; }
  double secant_stiffness(double, double) const { return 1.0; }
  double tangent_stiffness(double, double) const { return 1.0; }
};
static_assert(PairLaw<Harmonic> && PairLaw<Hertz> && PairLaw<HookeanCutoff>);
static_assert(!PairLaw<WithoutStiffness> && !PairLaw<WithoutName>);

// The registration of the test: the built-in list plus one entry.
using TestLaw = std::variant<Harmonic, Hertz, HookeanCutoff>;
using TestLaws = LawRegistry<TestLaw>;

double energy_of(const Packing& p, const TestLaw& law) {
  NeighbourList list(default_skin(p));
  list.build(p);
  std::vector<double> f;
  PairScratch scratch;
  return std::visit([&](const auto& l) { return elastic_forces_into(p, list, l, f, scratch); }, law)
      .energy;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

} // namespace

TEST_CASE("a test-only law registers with one entry and is parsed by name", "[contact_law]") {
  CHECK(TestLaws::names() == std::vector<std::string>{"harmonic", "hertz", "hooke-cutoff"});
  const TestLaw law = TestLaws::from_name("hooke-cutoff");
  REQUIRE(std::holds_alternative<HookeanCutoff>(law));
  const ContactLawInfo info = TestLaws::info(law);
  CHECK(info.name == "hooke-cutoff");
  CHECK(info.constant_name == "k");
  CHECK(info.constant == 1.0);
  CHECK(info.time_unit == "sqrt(m_L / k)");
  CHECK(info.dem_pressure_threshold == 2e-5);
  CHECK(std::holds_alternative<Hertz>(TestLaws::from_name("hertz")));
  try {
    (void)TestLaws::from_name("hooke");
    FAIL("an unknown name was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "unknown contact law 'hooke': allowed are harmonic, hertz or hooke-cutoff");
  }
}

TEST_CASE("the built-in registry carries what the backends record", "[contact_law]") {
  CHECK(ContactLaws::names() == std::vector<std::string>{"harmonic", "hertz"});
  const ContactLawInfo h = contact_law_info(contact_law_from_name("hertz"));
  CHECK(h.constant_name == "E_star");
  CHECK(h.time_unit == "sqrt(m_L / (E_star d_L))");
  CHECK(h.force_exponent == 1.5);
  CHECK(h.closed_form_psi_per_beta == -std::sqrt(5.0));
  CHECK(h.dem_pressure_threshold == 1e-6);
  const ContactLawInfo k = contact_law_info(contact_law_from_name("harmonic"));
  CHECK(k.constant_name == "k");
  CHECK(k.time_unit == "sqrt(m_L / k)");
  CHECK(k.force_exponent == 1.0);
  CHECK(k.closed_form_psi_per_beta == -2.0);
  CHECK(k.dem_pressure_threshold == 2e-5);
  for (const std::string& name : ContactLaws::names())
    CHECK(contact_law_name(contact_law_from_name(name)) == name);
  CHECK_THROWS_AS(contact_law_from_name("Hertz"), InputError);
}

TEST_CASE("the force kernel runs the test-only law: brute force and finite differences",
          "[contact_law]") {
  // Dense enough that some overlaps pass the cut-off and some stay below it.
  Packing p = random_packing(composition_from_fn(1.0 / 1.4, 0.5, 60), 0.92, 7);
  const HookeanCutoff cut;
  const TestLaw law = TestLaws::from_name("hooke-cutoff");

  NeighbourList list(default_skin(p));
  list.build(p);
  std::vector<double> force;
  PairScratch scratch;
  const ForceSummary s = std::visit(
      [&](const auto& l) { return elastic_forces_into(p, list, l, force, scratch); }, law);

  // Every pair, minimum image, without the neighbour list.
  std::vector<double> brute(2 * p.size(), 0.0);
  double energy = 0.0;
  std::size_t contacts = 0, beyond = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.pos[2 * i] - p.pos[2 * j], dy = p.pos[2 * i + 1] - p.pos[2 * j + 1];
      dx -= p.box * std::round(dx / p.box);
      dy -= p.box * std::round(dy / p.box);
      const double d = std::hypot(dx, dy), rsum = p.radius[i] + p.radius[j];
      if (d >= rsum)
        continue;
      const double alpha = rsum - d;
      const PairTerms t = cut.pair(alpha, p.radius[i] * p.radius[j] / rsum);
      energy += t.energy;
      ++contacts;
      beyond += alpha > cut.alpha_c ? 1 : 0;
      brute[2 * i] += t.force * dx / d;
      brute[2 * i + 1] += t.force * dy / d;
      brute[2 * j] -= t.force * dx / d;
      brute[2 * j + 1] -= t.force * dy / d;
    }
  REQUIRE(contacts > 20);
  REQUIRE(beyond > 0);
  REQUIRE(beyond < contacts);
  CHECK(s.contacts == contacts);
  CHECK(s.energy == Approx(energy).epsilon(1e-12));
  for (std::size_t k = 0; k < brute.size(); ++k)
    CHECK(force[k] == Approx(brute[k]).margin(1e-13));

  // F = -dU/dx through the kernel's own energy, for a few coordinates.
  const double h = 1e-6;
  for (std::size_t k : {0ul, 7ul, 30ul, 61ul, 100ul}) {
    Packing plus = p, minus = p;
    plus.pos[k] += h;
    minus.pos[k] -= h;
    const double numeric = -(energy_of(plus, law) - energy_of(minus, law)) / (2.0 * h);
    CHECK(force[k] == Approx(numeric).margin(1e-7));
  }
}

TEST_CASE("no law name is compared outside the registry", "[contact_law]") {
  namespace fs = std::filesystem;
  const fs::path root = BIJAM_SOURCE_DIR;
  for (const char* folder : {"app", "backbone", "io", "fire", "dem", "sweeps", "compare"})
    for (const auto& entry : fs::directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp")
        continue;
      std::istringstream text(slurp(entry.path()));
      std::string line;
      for (int number = 1; std::getline(text, line); ++number) {
        const std::string code = line.substr(0, line.find("//"));
        for (const std::string& name : ContactLaws::names())
          if (code.find('"' + name + '"') != std::string::npos)
            FAIL_CHECK(entry.path().filename().string() << " line " << number << ": " << line);
      }
    }
}
