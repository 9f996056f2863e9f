// Cost of one complete quasi-static FIRE run: wall time, minimisations and force
// evaluations for the two reference compositions (issue targets: 60 s and 120 s
// at N = 5000 on one core).
#include "fire/fire_backend.hpp"
#include "packing/composition.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

using namespace bijam;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 5000;
  const std::string which = argc > 2 ? argv[2] : "both";
  const std::string contact = argc > 3 ? argv[3] : "hertz";
  struct Case {
    const char* name;
    Composition c;
  };
  std::vector<Case> cases;
  if (which == "both" || which == "5050")
    cases.push_back({"50:50 delta=1/1.4", composition_from_fn(1.0 / 1.4, 0.5, n)});
  if (which == "both" || which == "015")
    cases.push_back({"delta=0.15 X_S=0.1", composition_from_xs(0.15, 0.1, n)});
  std::printf("%-20s %6s %8s %3s %10s %10s %6s %14s %10s\n", "case", "N", "contact", "tr", "phi_J1",
              "phi_J2", "mins", "force_evals", "wall_s");
  std::printf("(cpu_s is this process's CPU time, the figure to compare on a shared machine)\n");
  for (const auto& k : cases) {
    RunRequest r;
    r.composition = k.c;
    r.seed = 1;
    r.contact = contact_law_from_name(contact);
    const std::clock_t c0 = std::clock();
    const RunResult res = run_fire(r, FireSettings{});
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf("%-20s %6zu %8s %3d %10.6f %10.6f %6zu %14zu %10.2f cpu_s %.2f us/eval %.1f\n",
                k.name, n, contact.c_str(), res.transitions.count, res.transitions.phi_j1,
                res.transitions.phi_j2.value_or(0.0), res.minimisations, res.force_evaluations,
                res.wall_seconds, cpu, 1e6 * cpu / static_cast<double>(res.force_evaluations));
    std::fflush(stdout);
  }
}
