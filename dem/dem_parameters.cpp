#include "dem/dem_parameters.hpp"

#include "dem/contact_damping.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <string>

namespace bijam {

namespace {

void record_stages(Parameters& p, const std::vector<StageRecord>& stages) {
  for (const StageRecord& s : stages) {
    const std::string k = std::string("stage_") + s.name + "_";
    p.set(k + "phi_start", s.phi_start);
    p.set(k + "phi_end", s.phi_end);
    p.set(k + "duration", s.duration);
    p.set(k + "steps", static_cast<std::int64_t>(s.steps));
    p.set(k + "dt", s.dt);
    p.set(k + "background_damping", s.drag);
    p.set(k + "list_builds", static_cast<std::int64_t>(s.list_builds));
  }
}

} // namespace

void record_dem_parameters(DemRun& dem, double gas_pressure) {
  const DemSettings& settings = dem.settings;
  dem.run.record_header();
  Parameters& p = dem.run.result().parameters;
  const ContactLawInfo law_info = contact_law_info(dem.law);
  record_request_parameters(p, dem.request);
  p.set("units", std::string("d_L = 1, m_L = 1, law constant = 1; times in t_c"));
  p.set("rate", settings.rate);
  p.set("decompression_rate", settings.rate / settings.decompression_ratio);
  p.set("decompression_ratio", settings.decompression_ratio);
  p.set("compaction_rate", settings.compaction_rate);
  p.set("rate_definition", std::string("peak |dL/dt| / L(phi0) times t_c, cosine ramps"));
  p.set("restitution", settings.restitution);
  p.set("damping", std::string(damping_regime_names.name(settings.damping)));
  p.set("damping_psi", dem.psi);
  p.set("damping_psi_closed_form", closed_form_psi(dem.law, settings.restitution));
  p.set("background_damping", dem.background);
  p.set("relax_damping", settings.relax_damping);
  p.set("steps_per_collision", static_cast<std::int64_t>(settings.steps_per_collision));
  p.set("t_c", dem.tc);
  p.set("t_c_unit", law_info.time_unit);
  p.set("t_c_min", dem.ts.t_c_min / dem.tc);
  p.set("t_c_min_pair", std::string(dem.ts.fastest));
  p.set("dt", dem.dt / dem.tc);
  p.set("reference_strain", settings.reference_strain);
  p.set("v0", settings.v0);
  p.set("relax_kinetic_threshold", settings.relax_kinetic_threshold);
  p.set("relax_max_time", settings.relax_max_time);
  p.set("sample_dphi", settings.sample_dphi);
  p.set("decompression_margin", settings.decompression_margin);
  p.set("overlap_guard", settings.overlap_guard);
  p.set("skin", dem.skin);
  p.set("rigidity_criterion", std::string("pressure"));
  p.set("pressure_threshold", dem.loc.pressure_threshold);
  // The DEM's own persistence replaces the request's.
  p.set("persistence", static_cast<std::int64_t>(dem.loc.persistence));
  p.set("gas_pressure_below_j1", gas_pressure);
  record_stages(p, dem.stages);
  p.set("steps", static_cast<std::int64_t>(dem.sys.steps()));
  p.set("neighbour_rebuilds", static_cast<std::int64_t>(dem.sys.neighbours().builds()));
  p.set("relaxed", dem.relaxed);
}

void record_dem_counters(DemRun& dem) {
  RunResult& out = dem.run.result();
  out.steps = dem.sys.steps();
  out.force_evaluations = dem.sys.steps() + 1;
  out.converged = dem.relaxed;
  if (!dem.relaxed)
    out.warnings.push_back(fmt::format(
        "stage II did not bring the kinetic energy per disk below {:.3g} within {:.3g} t_c",
        dem.settings.relax_kinetic_threshold, dem.settings.relax_max_time));
}

} // namespace bijam
