#include "app/summary.hpp"

#include "fire/fire_backend.hpp"
#include "io/run_record.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace bijam::app {

namespace {

std::string state_line(const char* label, double phi, const std::optional<FullState>& state) {
  std::string line = fmt::format("  {} = {:.10g}", label, phi);
  if (state) {
    const StateObservables& o = state->observables;
    line += fmt::format("   n_L = {:.6g}  n_S = {:.6g}  <alpha> = {:.4g}  Z = {:.6g}  P = {:.4g}",
                        o.n_large, o.n_small, o.mean_overlap, o.z_mean, o.pressure);
  }
  return line + "\n";
}

} // namespace

std::string human_summary(const RunResult& r, const std::string& output) {
  const Composition& c = r.composition;
  std::string out = fmt::format("bijam run: {} backend, {} contact", r.backend, r.contact);
  if (!r.minimiser.empty())
    out += fmt::format(", {} minimiser", r.minimiser);
  out += fmt::format(", seed {}\n", r.seed);
  out += fmt::format("composition: N = {} (N_L = {}, N_S = {}), delta = {:.10g}, X_S = {:.10g} "
                     "(requested {:.10g}), f_n = {:.10g}\n",
                     c.total(), c.n_large, c.n_small, c.delta, c.xs, c.xs_requested, c.fn);

  const Transitions& t = r.transitions;
  if (t.count == 0) {
    out += "no transition: the packing never jammed on the decompression branch\n";
  } else {
    out += t.count == 2 ? "two transitions" : "one transition";
    const ParameterValue* protocol = r.parameters.find("protocol");
    const bool quench =
        protocol && std::holds_alternative<std::string>(*protocol) &&
        std::get<std::string>(*protocol) == fire_protocol_names.name(FireProtocol::Quench);
    out += quench ? " (quench protocol):\n" : " (decompression branch):\n";
    out += state_line("phi_J1", t.phi_j1, r.state_j1);
    if (t.count == 2 && t.phi_j2)
      out += state_line("phi_J2", *t.phi_j2, r.state_j2);
  }

  // A time-stepping backend counts steps, a minimising one minimisations.
  if (r.steps > 0)
    out += fmt::format("work: {} steps, {} force evaluations, {:.3f} s\n", r.steps,
                       r.force_evaluations, r.wall_seconds);
  else
    out += fmt::format("work: {} minimisations, {} force evaluations, {:.3f} s\n", r.minimisations,
                       r.force_evaluations, r.wall_seconds);
  if (r.converged)
    out += "converged: yes\n";
  else
    out += "converged: NO - some minimisation or stage missed its criterion; do not use this "
           "result as is\n";
  for (const std::string& w : r.warnings)
    out += fmt::format("warning: {}\n", w);
  out += fmt::format("output: {}\n", output.empty() ? "none (no -o given)" : output);
  return out;
}

std::string json_summary(const RunResult& r, const std::string& output) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, value] : run_summary(r)) {
    if (!value) {
      j[key] = nullptr;
      continue;
    }
    std::visit([&, k = key](const auto& v) { j[k] = v; }, *value);
  }
  j["output"] = output.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(output);
  // A warning quoting a path need not be UTF-8; replace rather than fail the run.
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace bijam::app
