#include "backbone/run_request.hpp"

namespace bijam {

void record_request_parameters(Parameters& p, const RunRequest& r) {
  p.set("seed", std::uint64_t{r.seed});
  p.set("delta", r.composition.delta);
  p.set("xs_requested", r.composition.xs_requested);
  p.set("xs", r.composition.xs);
  p.set("fn", r.composition.fn);
  p.set("N", static_cast<std::int64_t>(r.composition.total()));
  p.set("N_L", static_cast<std::int64_t>(r.composition.n_large));
  p.set("N_S", static_cast<std::int64_t>(r.composition.n_small));
  p.set("initial_configuration", std::string(r.initial ? "given" : "random"));
  p.set("phi_init", r.phi_init);
  p.set("phi0", r.phi0);
  p.set("phi_max", r.phi_max);
  p.set("backbone_rule", std::string(backbone_rule_names.name(r.network.rule)));
  p.set("contact_energy_floor", r.network.contact_energy_floor);
  p.set("ns_threshold", r.locator.ns_threshold);
  p.set("ns_normalisation", std::string(ns_normalisation_names.name(r.locator.ns_of_all)));
  p.set("j2_min_gap", r.locator.min_gap);
  p.set("j2_min_rise", r.locator.min_rise);
  p.set("ns1_window", r.locator.ns1_window);
  p.set("min_nl", r.locator.min_nl);
  p.set("rigidity",
        std::string("rigid cluster non-empty under backbone_rule and the mechanical signal"));
  p.set("persistence", static_cast<std::int64_t>(r.locator.persistence));
}

} // namespace bijam
