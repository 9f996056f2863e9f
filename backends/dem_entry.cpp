// The dem backend's registry entry: its options, parsed into DemSettings, whose ranges
// the DEM checks itself (check_dem_options).
#include "backends/backend_option.hpp"
#include "backends/builtin_backends.hpp"
#include "dem/damping_regime.hpp"
#include "dem/dem_backend.hpp"

#include <fmt/format.h>
#include <string>

namespace bijam::detail {

namespace {

// "2e-05 harmonic, 1e-06 hertz": each law's DEM rigidity threshold, for --help.
std::string default_pressure_thresholds() {
  std::string out;
  for (const std::string& name : ContactLaws::names())
    out += fmt::format("{}{:g} {}", out.empty() ? "" : ", ",
                       dem_default_pressure_threshold(contact_law_from_name(name)), name);
  return out;
}

class DemOptions final : public BackendOptions {
public:
  explicit DemOptions(CLI::App& cmd) {
    DemSettings& dem = dem_;
    const std::string group = "DEM backend (--backend dem)";
    options_ = {
        backend_option(cmd, group, "--rate", dem.rate,
                       "peak compression rate eps_dot t_c of stages III and IV, in (0, 0.1]"),
        backend_option(cmd, group, "--compaction-rate", dem.compaction_rate,
                       "peak rate of stage I (phi-init to phi0), in (0, 0.1]"),
        backend_option(cmd, group, "--decompression-ratio", dem.decompression_ratio,
                       "decompression this many times slower than compression, in [1e-3, 1e3]"),
        backend_option(cmd, group, "--restitution", dem.restitution,
                       "coefficient of restitution e, in (0, 1]"),
        backend_option(cmd, group, "--damping", damping_, "damping regime: paper or overdamped"),
        backend_option(cmd, group, "--background-damping", dem.background_damping,
                       "background damping in 1/t_c, in [0, 1e3] (0: the regime's default)"),
        backend_option(cmd, group, "--relax-damping", dem.relax_damping,
                       "background damping of the paper regime while relaxing (stage II), 1/t_c"),
        backend_option(cmd, group, "--dt-factor", dem.steps_per_collision,
                       "time steps per binary collision time, dt = t_c / n, in [10, 100000]"),
        backend_option(cmd, group, "--reference-strain", dem.reference_strain,
                       "overlap / contact distance at which t_c is taken (Hertz), in (0, 0.5]"),
        backend_option(cmd, group, "--v0", dem.v0,
                       "initial velocities uniform in [-v0, v0], in d_L / t_c"),
        backend_option(cmd, group, "--relax-ke", dem.relax_kinetic_threshold,
                       "stage II ends below this kinetic energy per disk (> 0)"),
        backend_option(cmd, group, "--relax-max-time", dem.relax_max_time,
                       "stage II gives up (not converged) after this time, in t_c"),
        backend_option(cmd, group, "--sample-dphi", dem.sample_dphi,
                       "trace spacing in phi along stages III and IV (> 0)"),
        backend_option(cmd, group, "--decompression-margin", dem.decompression_margin,
                       "stage IV ends this far in phi below phi_J1 once the trace settles it, "
                       "0 (decompress to phi0) or in [0.012, 1]"),
        backend_option(cmd, group, "--overlap-guard", dem.overlap_guard,
                       "stop as unstable once an overlap exceeds this fraction of the smaller "
                       "diameter, in [0, 2] (0: off)"),
        backend_option(cmd, group, "--pressure-threshold", dem.pressure_threshold,
                       "rigid when the pressure exceeds this (0: the law's default, " +
                           default_pressure_thresholds() + ")"),
    };
  }

  std::vector<CLI::Option*> options() const override { return options_; }

  BackendSettings settings(RunRequest& rq, std::optional<std::size_t> persistence) const override {
    DemSettings d = dem_;
    d.damping = damping_regime_names.parse(damping_, "damping regime");
    rq.locator.criterion = RigidityCriterion::Pressure;
    if (persistence)
      d.persistence = static_cast<int>(*persistence);
    check_dem_options(rq, d); // the ranges live with the backend (dem/dem_settings_check.hpp)
    return d;
  }

private:
  DemSettings dem_; // bound to the options: holds the parsed values afterwards
  std::string damping_ = damping_regime_names.name(DemSettings{}.damping);
  std::vector<CLI::Option*> options_;
};

} // namespace

Backend dem_backend() {
  Backend b;
  b.name = "dem";
  b.summary = "the paper's four-stage dynamic protocol";
  b.default_persistence = static_cast<std::size_t>(DemSettings{}.persistence);
  b.add_options = [](CLI::App& cmd) { return std::make_unique<DemOptions>(cmd); };
  b.run = [](const RunRequest& request, const BackendSettings& settings) {
    const auto* s = std::any_cast<DemSettings>(&settings);
    return run_dem(request, s ? *s : DemSettings{});
  };
  return b;
}

} // namespace bijam::detail
