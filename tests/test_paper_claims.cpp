// The paper's claims as checks, on synthetic diagrams on the paper's own 16 x 20 grid whose
// answers are known: one built so that every claim holds, and for each claim an edit of it
// that breaks exactly that claim; grids that lack a claim's region make it untestable.
#include "diagram/diagram_analysis.hpp"
#include "diagram/paper_claims.hpp"
#include "packing/composition.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>

using namespace bijam;

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();
const std::vector<double> paper_deltas = {0.1, 0.15, 0.22, 0.25, 0.3, 0.35, 0.4, 0.45,
                                          0.5, 0.55, 0.6,  0.65, 0.7, 0.73, 0.8, 0.9};

// What one grid point of a synthetic diagram holds: two realisations each, scatter 0.001.
struct Planted {
  double phi1 = 0.84, phi2 = missing;
  bool two = false;
  double nl1 = 0.95, ns1 = 0.8, dns = missing, alpha1 = 1e-4, alpha2 = missing;
};
using Plant = std::function<Planted(double delta, double xs)>;

// A diagram shaped like the paper's: two transitions for delta <= 0.25 and X_S <= 0.2, phi_J1
// flat for delta >= 0.65 between X_S 0.1 and 0.8 and higher outside, a maximum in X_S below
// 0.65 that grows as delta falls, a global minimum at (0.8, 0.4), a local one at (0.35,
// 0.05), a flat phi_J2 at delta 0.22 and a higher one at 0.15, and the paper's fractions.
Planted paper_like(double d, double x) {
  Planted p;
  if (d >= 0.65 - 1e-9)
    p.phi1 = (x < 0.1 - 1e-9 || x > 0.8 + 1e-9) ? 0.86 : 0.84;
  else
    p.phi1 = 0.84 + 0.05 * (0.65 - d) * std::exp(-std::pow((x - 0.3) / 0.15, 2));
  p.phi1 -= 0.006 * std::exp(-(std::pow(d - 0.8, 2) / 0.01 + std::pow(x - 0.4, 2) / 0.02));
  p.phi1 -= 0.006 * std::exp(-(std::pow(d - 0.35, 2) / 0.005 + std::pow(x - 0.05, 2) / 0.005));
  p.two = d <= 0.25 + 1e-9 && x <= 0.2 + 1e-9;
  if (p.two) {
    p.phi2 = std::abs(d - 0.15) < 1e-9 ? 0.91 : 0.90;
    p.dns = 0.3;
    p.alpha2 = 3e-3;
  }
  if (d >= 0.6 - 1e-9) {
    p.nl1 = 0.95;
    p.ns1 = 0.8;
  } else if (d > 0.4 + 1e-9) {
    p.nl1 = 0.93;
    p.ns1 = 0.5;
  } else {
    p.nl1 = 0.95;
    p.ns1 = x <= 0.25 + 1e-9 ? 0.3 : 0.7;
  }
  return p;
}

PointAverage::Stat stat(double mean, std::size_t count) {
  if (!std::isfinite(mean) || count == 0)
    return {};
  return {mean, count > 1 ? 0.001 : 0.0, count};
}

diagram::DiagramAnalysis analysis_of(const Plant& plant,
                                     const std::vector<double>& deltas = paper_deltas,
                                     int compositions = 20,
                                     std::optional<double> phi_mono = std::nullopt) {
  DiagramInput in;
  in.source = "synthetic.h5";
  for (double d : deltas)
    for (int k = 1; k <= compositions; ++k) {
      const double x = 0.05 * k;
      const Planted v = plant(d, x);
      PointAverage p;
      p.backend = "dem";
      p.contact = "hertz";
      p.n = 5000;
      p.delta = d;
      p.xs_requested = x;
      p.xs = x;
      p.fn = fn_from_xs(x, d);
      p.runs = 2;
      p.two = v.two ? 2 : 0;
      p.phi_j1 = stat(v.phi1, 2);
      p.n_l1 = stat(v.nl1, 2);
      p.n_s1 = stat(v.ns1, 2);
      p.alpha1 = stat(v.alpha1, 2);
      if (v.two) {
        p.phi_j2 = stat(v.phi2, 2);
        p.dn_s = stat(v.dns, 2);
        p.n_s2 = stat(v.ns1 + v.dns, 2);
        p.alpha2 = stat(v.alpha2, 2);
      }
      in.points.push_back(p);
    }
  DiagramOptions opt;
  opt.resolution = 101;
  opt.phi_mono = phi_mono;
  return diagram::analyse(in, opt);
}

std::map<std::string, ClaimCheck> claims_of(const diagram::DiagramAnalysis& a) {
  std::map<std::string, ClaimCheck> m;
  for (const ClaimCheck& c : check_paper_claims(a))
    m[c.id] = c;
  return m;
}

// The claims of a planted diagram; each is printed when a check fails.
std::map<std::string, ClaimCheck> claims_of(const Plant& plant) {
  return claims_of(analysis_of(plant));
}

ClaimVerdict verdict(const std::map<std::string, ClaimCheck>& m, const std::string& id) {
  const auto it = m.find(id);
  REQUIRE(it != m.end());
  INFO(id << ": " << it->second.measured);
  return it->second.verdict;
}

// The paper-like diagram with one edit.
Plant edited(const std::function<void(double, double, Planted&)>& edit) {
  return [edit](double d, double x) {
    Planted p = paper_like(d, x);
    edit(d, x, p);
    return p;
  };
}

void make_one(Planted& p) {
  p.two = false;
  p.phi2 = p.dns = p.alpha2 = missing;
}

} // namespace

TEST_CASE("every claim holds on a diagram built like the paper's", "[claims]") {
  const auto m = claims_of(paper_like);
  REQUIRE(m.size() == 16);
  for (const auto& [id, c] : m) {
    INFO(id << ": " << c.measured);
    CHECK(c.verdict == ClaimVerdict::Holds);
  }
}

TEST_CASE("each claim fails on a diagram edited to break it", "[claims]") {
  using V = ClaimVerdict;
  // The region ends at delta 0.15, X_S 0.05: too small for the paper's region and its point.
  const auto small = claims_of(edited([](double d, double x, Planted& p) {
    if (p.two && (d > 0.15 + 1e-9 || x > 0.05 + 1e-9))
      make_one(p);
  }));
  CHECK(verdict(small, "two-transitions") == V::DoesNotHold);
  CHECK(verdict(small, "emerging-point") == V::DoesNotHold);
  CHECK(verdict(small, "flat-large-delta") == V::Holds);

  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (d >= 0.65 - 1e-9 && x >= 0.1 - 1e-9 && x <= 0.8 + 1e-9)
                    p.phi1 += 0.03 * x; // a slope of 0.021 across the band
                })),
                "flat-large-delta") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (d >= 0.65 - 1e-9 && x > 0.8 + 1e-9)
                    p.phi1 = 0.84; // no rise at the dense end
                })),
                "flat-large-delta") == V::DoesNotHold);
  // The maximum grows with delta instead of falling.
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (d < 0.65 - 1e-9)
                    p.phi1 = 0.84 + 0.05 * d * std::exp(-std::pow((x - 0.3) / 0.15, 2));
                })),
                "maximum-small-delta") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (std::abs(d - 0.22) < 1e-9 && p.two)
                    p.phi2 = 0.88 + 0.1 * x; // steps of 0.005 per composition: no plateau
                })),
                "plateau-j2") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double, Planted& p) {
                  if (std::abs(d - 0.15) < 1e-9 && p.two)
                    p.phi2 = 0.895;
                })),
                "enhanced-j2") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double, Planted& p) {
                  if (d >= 0.6 - 1e-9)
                    p.ns1 = 0.5;
                })),
                "fractions-large-delta") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double, Planted& p) {
                  if (d > 0.4 + 1e-9 && d < 0.6 - 1e-9)
                    p.nl1 = d < 0.5 ? 0.99 : 0.8; // n_S1 still below 0.6, n_L1 not constant
                })),
                "fractions-middle-delta") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (d <= 0.4 + 1e-9 && x <= 0.25 + 1e-9)
                    p.ns1 = 0.55;
                })),
                "fractions-corner") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double, double, Planted& p) {
                  if (p.two)
                    p.dns = 0.05;
                })),
                "residual-ns") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double, double, Planted& p) {
                  if (p.two)
                    p.alpha2 = 0.02;
                })),
                "overlaps") == V::DoesNotHold);
  CHECK(verdict(claims_of(edited([](double, double, Planted& p) { p.alpha1 = 3e-3; })),
                "overlaps") == V::DoesNotHold);
  {
    // No dip at (0.8, 0.4), a deep one at (0.6, 0.8): the lowest minimum is elsewhere.
    const auto m = claims_of(edited([](double d, double x, Planted& p) {
      p.phi1 += 0.006 * std::exp(-(std::pow(d - 0.8, 2) / 0.01 + std::pow(x - 0.4, 2) / 0.02));
      p.phi1 -= 0.02 * std::exp(-(std::pow(d - 0.6, 2) / 0.005 + std::pow(x - 0.8, 2) / 0.005));
    }));
    CHECK(verdict(m, "global-minimum") == V::DoesNotHold);
    CHECK(verdict(m, "minima-similar") == V::NotTestable);
  }
  // phi_J1 rising towards the small-X_S edge, and no dip there.
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  p.phi1 +=
                      0.006 *
                      std::exp(-(std::pow(d - 0.35, 2) / 0.005 + std::pow(x - 0.05, 2) / 0.005));
                  if (d < 0.65 && x < 0.2)
                    p.phi1 += 0.1 * (0.2 - x);
                })),
                "local-minimum") == V::DoesNotHold);
  {
    // The global minimum 0.02 deep: both minima found, 0.014 apart.
    const auto m = claims_of(edited([](double d, double x, Planted& p) {
      p.phi1 -= 0.014 * std::exp(-(std::pow(d - 0.8, 2) / 0.01 + std::pow(x - 0.4, 2) / 0.02));
    }));
    CHECK(verdict(m, "global-minimum") == V::Holds);
    CHECK(verdict(m, "local-minimum") == V::Holds);
    CHECK(verdict(m, "minima-similar") == V::DoesNotHold);
  }
  CHECK(verdict(claims_of(edited([](double d, double, Planted& p) {
                  if (d < 0.12)
                    p.phi1 = 0.99; // denser than Furnas allows
                })),
                "furnas") == V::DoesNotHold);
  // A region reaching delta 0.4 at X_S <= 0.2: the 50:50 line meets it up to X_S ~ 0.14.
  CHECK(verdict(claims_of(edited([](double d, double x, Planted& p) {
                  if (d <= 0.4 + 1e-9 && x <= 0.2 + 1e-9 && !p.two) {
                    p.two = true;
                    p.phi2 = 0.9;
                    p.dns = 0.3;
                    p.alpha2 = 3e-3;
                  }
                })),
                "fifty-fifty-onset") == V::DoesNotHold);
}

TEST_CASE("a claim whose region the grid lacks is not testable", "[claims]") {
  // Only the corner delta <= 0.4: nothing at delta >= 0.6, no global minimum to look for.
  const auto m = claims_of(analysis_of(paper_like, {0.1, 0.15, 0.22, 0.25, 0.3, 0.35, 0.4}));
  CHECK(verdict(m, "flat-large-delta") == ClaimVerdict::NotTestable);
  CHECK(verdict(m, "fractions-large-delta") == ClaimVerdict::NotTestable);
  CHECK(verdict(m, "fractions-middle-delta") == ClaimVerdict::NotTestable);
  CHECK(verdict(m, "global-minimum") == ClaimVerdict::NotTestable);
  CHECK(verdict(m, "two-transitions") == ClaimVerdict::Holds);
  CHECK(verdict(m, "plateau-j2") == ClaimVerdict::Holds);
  // The planted grid holds X_S = 1, a monodisperse reference: Furnas stays testable there.
  CHECK(verdict(m, "furnas") != ClaimVerdict::NotTestable);
  // Without delta 0.22 the plateau cannot be looked for.
  const auto n = claims_of(analysis_of(paper_like, {0.1, 0.15, 0.25, 0.3, 0.5, 0.7, 0.8, 0.9}));
  CHECK(verdict(n, "plateau-j2") == ClaimVerdict::NotTestable);
  CHECK(verdict(n, "enhanced-j2") == ClaimVerdict::NotTestable);
}

TEST_CASE("Furnas without a monodisperse reference is not testable", "[claims]") {
  // A corner grid (delta <= 0.4, X_S <= 0.3): no X_S = 1, no size ratio near 1.
  const std::vector<double> corner = {0.1, 0.15, 0.22, 0.25, 0.3, 0.35, 0.4};
  CHECK(claims_of(analysis_of(paper_like, corner, 6)).at("furnas").verdict ==
        ClaimVerdict::NotTestable);
  CHECK(claims_of(analysis_of(paper_like, corner, 6, 0.81)).at("furnas").verdict !=
        ClaimVerdict::NotTestable);
}

TEST_CASE("the pooled seed scatter weights each point by its degrees of freedom", "[claims]") {
  DiagramGrid g;
  PointAverage a, b, c;
  a.phi_j1 = {0.84, 0.002, 3}; // 2 degrees of freedom
  b.phi_j1 = {0.85, 0.004, 2}; // 1
  c.phi_j1 = {0.86, 0.0, 1};   // none: left out
  g.points = {a, b, c};
  CHECK(pooled_seed_scatter(g) == Approx(std::sqrt((2 * 4e-6 + 16e-6) / 3)));
  CHECK(std::isnan(pooled_seed_scatter(g, true)));
}
