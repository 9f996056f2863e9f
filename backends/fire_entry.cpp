// The fire backend's registry entry: its options, parsed into the values whose ranges the
// backend checks (fire/fire_option_ranges.hpp).
#include "backends/backend_option.hpp"
#include "backends/builtin_backends.hpp"
#include "fire/fire_backend.hpp"
#include "fire/fire_option_ranges.hpp"
#include "fire/minimiser.hpp"
#include "packing/named_registry.hpp"

namespace bijam::detail {

namespace {

class FireOptions final : public BackendOptions {
public:
  explicit FireOptions(CLI::App& cmd) {
    FireSettings& fire = values_.settings;
    const std::string group = "FIRE backend (--backend fire)";
    const std::string minimiser_help = "energy minimiser: " + names_text(minimiser_names());
    options_ = {
        backend_option(cmd, group, "--protocol", values_.protocol,
                       "decompress (the paper's: compress to --phi-max, phi_J on decompression) "
                       "or quench (O'Hern et al. 2003: random start at --phi0, the current state "
                       "compressed or decompressed in steps halved at every jammed/unjammed "
                       "switch)"),
        backend_option(cmd, group, "--above-points", values_.above_points,
                       "after locating the transitions, minimise this many states at log-spaced "
                       "dphi in [1e-6, 1e-1] above each (traces above_J1, above_J2), 0 to 1000"),
        backend_option(cmd, group, "--minimiser", fire.minimiser, minimiser_help),
        cmd.add_option("--decompression-minimiser", fire.decompression_minimiser,
                       "minimiser of the decompression branch and bisections (default: the same "
                       "as --minimiser)")
            ->group(group),
        ftol_ = backend_option(cmd, group, "--ftol", fire.minimisation.force_tolerance,
                               "absolute tolerance: converged when max_i |F_i| is below this "
                               "(> 0); given alone, it switches the relative one off"),
        ftol_relative_ = backend_option(
            cmd, group, "--ftol-relative", fire.minimisation.relative_force_tolerance,
            "relative tolerance: converged when max_i |F_i| is below this times the typical "
            "contact force (the virial per contact), in [0, 1); 0 uses --ftol"),
        backend_option(cmd, group, "--max-iterations", values_.max_iterations,
                       "iterations after which a minimisation counts as not converged (>= 1)"),
        backend_option(cmd, group, "--phi-step", fire.phi_step,
                       "step in phi along both branches (> 0, at most phi-max - phi0)"),
        backend_option(cmd, group, "--j1-resolution", fire.j1_resolution,
                       "bracket width of phi_J1 after bisection (> 0)"),
        backend_option(cmd, group, "--j2-resolution", fire.j2_resolution,
                       "bracket width of phi_J2 after bisection (> 0)"),
        // FIRE's mechanical signal; DEM's is the pressure (--pressure-threshold).
        backend_option(cmd, group, "--energy-threshold", values_.energy_threshold,
                       "rigid when the minimised energy per disk exceeds this (> 0)"),
    };
  }

  std::vector<CLI::Option*> options() const override { return options_; }

  BackendSettings settings(RunRequest& rq, std::optional<std::size_t> persistence) const override {
    FireOptionValues given = values_;
    given.ftol_given = ftol_->count() > 0;
    given.ftol_relative_given = ftol_relative_->count() > 0;
    if (persistence)
      rq.locator.persistence = *persistence;
    return checked_fire_settings(given, rq);
  }

private:
  FireOptionValues values_; // bound to the options: holds the parsed values afterwards
  CLI::Option *ftol_ = nullptr, *ftol_relative_ = nullptr;
  std::vector<CLI::Option*> options_;
};

} // namespace

Backend fire_backend() {
  Backend b;
  b.name = "fire";
  b.summary = "quasi-static compress and minimise";
  b.default_persistence = LocatorOptions{}.persistence;
  b.add_options = [](CLI::App& cmd) { return std::make_unique<FireOptions>(cmd); };
  b.run = [](const RunRequest& request, const BackendSettings& settings) {
    const auto* s = std::any_cast<FireSettings>(&settings);
    return run_fire(request, s ? *s : FireSettings{});
  };
  return b;
}

} // namespace bijam::detail
