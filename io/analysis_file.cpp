#include "io/analysis_file.hpp"

#include "io/dimension_words.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_states.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "packing/version.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace bijam {

namespace {

constexpr const char* state_group = "states";
constexpr const char* analysis_group = "analysis";

std::int64_t count(std::size_t n) {
  return static_cast<std::int64_t>(n);
}

const char* rule_prefix(BackboneRule r) {
  return r == BackboneRule::Pruned ? "pruned_" : "z4_";
}

// Wordings of io/dimension_words.hpp, as every description of this file.
const char* rule_words(BackboneRule r) {
  return r == BackboneRule::Pruned ? "under the pruned rule (k = {core} core)"
                                   : "under the z4 rule (the paper's Z >= {rigid})";
}

void add_rule(Summary& s, const RuleAnalysis& r) {
  const std::string p = rule_prefix(r.rule);
  auto put = [&](const char* key, ParameterValue v) { s.emplace_back(p + key, std::move(v)); };
  put("backbone_L", count(r.backbone.large));
  put("backbone_S", count(r.backbone.small));
  put("marginal_L", count(r.marginal.large));
  put("marginal_S", count(r.marginal.small));
  put("rattlers_L", count(r.rattler.large));
  put("rattlers_S", count(r.rattler.small));
  put("n_L", r.fractions.n_large);
  put("n_S", r.fractions.n_small);
  put("n_L_of_all", r.fractions.n_large_of_all);
  put("n_S_of_all", r.fractions.n_small_of_all);
  put("Z_backbone", r.z_backbone);
  put("backbone_contacts", count(r.isostaticity.contacts));
  put("isostatic_contacts", count(r.isostaticity.isostatic));
  put("excess_contacts", static_cast<std::int64_t>(r.isostaticity.excess()));
}

void write_summary(hdf5::Group& g, const Summary& summary, int dimension) {
  for (const auto& [key, value] : summary) {
    if (!value)
      continue;
    // Doc holds views: the strings they point into must outlive the writes.
    const SummaryKeyDoc described = analysis_key_doc(key, dimension);
    const hdf5::Doc doc = described.doc();
    std::visit(
        [&, &k = key](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>)
            g.write_uint8s(k, {static_cast<std::uint8_t>(v)}, doc);
          else if constexpr (std::is_same_v<T, std::int64_t>)
            g.write_int64s(k, {v}, doc);
          else if constexpr (std::is_same_v<T, std::uint64_t>)
            g.write_uint64s(k, {v}, doc);
          else if constexpr (std::is_same_v<T, double>)
            g.write_doubles(k, {v}, doc);
          else
            g.write_strings(k, {v}, doc);
        },
        *value);
  }
}

} // namespace

Summary analysis_summary(const AnalysedState& state, const std::string& contact) {
  const PackingAnalysis& a = state.analysis;
  const StateObservables& o = a.state.observables;
  // The small particles' share of the area (disks) or volume (spheres).
  const double small_area =
      static_cast<double>(a.disks.small) * volume_ratio(a.delta, a.state.packing.dimension);
  Summary s;
  auto put = [&](const char* key, SummaryValue v) {
    // Non-finite numbers are absent (JSON null), as in run_summary.
    if (v && std::holds_alternative<double>(*v) && !std::isfinite(std::get<double>(*v)))
      v.reset();
    s.emplace_back(key, std::move(v));
  };
  put("N", count(a.disks.total()));
  put("N_L", count(a.disks.large));
  put("N_S", count(a.disks.small));
  put("delta", a.delta);
  put("xs", small_area / (static_cast<double>(a.disks.large) + small_area));
  put("box", a.state.packing.box);
  put("phi", o.phi);
  put("contact", contact);
  put("rule", std::string(backbone_rule_names.name(a.chosen.rule)));
  put("contacts", count(o.contacts));
  put("Z", o.z_mean);
  put("P", o.pressure);
  put("E", o.energy_per_particle);
  put("alpha", o.mean_overlap);
  put("alpha_max", o.max_overlap);
  put("rigid", a.rigid);
  put("energy_threshold", a.energy_threshold);
  const RuleAnalysis& pruned = a.chosen.rule == BackboneRule::Pruned ? a.chosen : a.other;
  const RuleAnalysis& z4 = a.chosen.rule == BackboneRule::Pruned ? a.other : a.chosen;
  add_rule(s, pruned);
  add_rule(s, z4);
  if (!state.minimiser.empty()) {
    put("minimiser", state.minimiser);
    put("converged", state.minimiser_converged);
    put("force_evaluations", count(state.force_evaluations));
  }
  return s;
}

SummaryKeyDoc analysis_key_doc(const std::string& key, int dimension) {
  const DimensionWords& words = dimension_words(dimension);
  struct Fixed {
    const char *key, *units, *description;
  };
  static constexpr Fixed fixed[] = {
      {"box", "d_L", "side of the periodic {square} box"},
      {"phi", "1", "packing fraction, sum of {disk} {areas} / box {area}"},
      {"rule", "text", "backbone rule of the stored class (pruned or paper)"},
      {"contacts", "count", "contacts N_c: pairs with elastic energy above the contact floor"},
      {"Z", "1", "mean contact number over all {disks}, 2 N_c / N"},
      {"P", "{pressure}", "virial pressure of the elastic contact forces"},
      {"E", "F_0 d_L", "elastic energy per {disk}"},
      {"alpha", "d_L", "mean overlap, sum of contact overlaps / (d_L N_c)"},
      {"alpha_max", "d_L", "largest contact overlap"},
      {"rigid", "flag", "1: E above energy_threshold (the FIRE backend's jammed state)"},
      {"energy_threshold", "F_0 d_L", "rigidity threshold on the energy per {disk}"},
      {"minimiser", "text", "minimiser that relaxed the state at fixed box"},
      {"converged", "flag", "1: the minimisation reached its force criterion"},
      {"force_evaluations", "count", "force evaluations of the minimisation"},
  };
  for (const Fixed& f : fixed)
    if (key == f.key)
      return {in_words(f.units, words), in_words(f.description, words)};
  struct PerRule {
    const char *stem, *units, *description;
  };
  static constexpr PerRule per[] = {
      {"backbone_L", "count", "large backbone {disks}"},
      {"backbone_S", "count", "small backbone {disks}"},
      {"marginal_L", "count",
       "large marginal {disks} (Z = {marginal}; none under the pruned rule)"},
      {"marginal_S", "count",
       "small marginal {disks} (Z = {marginal}; none under the pruned rule)"},
      {"rattlers_L", "count", "large rattlers"},
      {"rattlers_S", "count", "small rattlers"},
      {"n_L", "1", "N_L^c / N_L"},
      {"n_S", "1", "N_S^c / N_S"},
      {"n_L_of_all", "1", "N_L^c / N (the paper's normalisation)"},
      {"n_S_of_all", "1", "N_S^c / N (the paper's normalisation)"},
      {"Z_backbone", "1", "2 x contacts among the backbone {disks} / their number"},
      {"backbone_contacts", "count", "contacts among the backbone {disks}"},
      {"isostatic_contacts", "count",
       "{isostatic}, the contacts of an isostatic periodic backbone"},
      {"excess_contacts", "count", "backbone contacts minus isostatic contacts"},
  };
  for (BackboneRule r : {BackboneRule::Pruned, BackboneRule::Paper})
    for (const PerRule& q : per)
      if (key == std::string(rule_prefix(r)) + q.stem)
        return {q.units, in_words(fmt::format("{} {}", q.description, rule_words(r)), words)};
  return summary_key_doc(key, dimension);
}

void write_analysis_file(const std::string& path, const AnalysisRecord& record) {
  write_hdf5_atomically(path, [&](hdf5::File& f) {
    f.set_string("program", result_program);
    f.set_string("kind", analysis_kind);
    f.set_int64("schema", analysis_schema);
    f.set_string("version", bijam::version);
    f.set_string("input", record.input);
    f.set_string("input_format", record.input_format);
    f.set_string("contact", record.contact);
    f.set_string("rule", record.rule);
    f.set_double("length_scale", record.length_scale);
    write_build_provenance(f);
    hdf5::Group states = f.create_group(state_group);
    hdf5::Group analysis = f.create_group(analysis_group);
    for (const AnalysedState& s : record.states) {
      detail::write_state(states, s.name, s.analysis.state);
      hdf5::Group a = analysis.create_group(s.name);
      write_summary(a, analysis_summary(s, record.contact), s.analysis.state.packing.dimension);
    }
  });
}

bool is_analysis_file(const std::string& path) {
  return hdf5::File::is_of_kind(path, analysis_kind);
}

StoredAnalysis read_analysis_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("cannot read '{}': no such file", path));
  if (!is_analysis_file(path))
    throw InputError(fmt::format("{} is not a bijam analysis file", path));
  try {
    const hdf5::File f = hdf5::File::open(path);
    if (f.get_int64("schema") != analysis_schema)
      throw InputError(fmt::format("{} has analysis schema {}; this bijam reads schema {}", path,
                                   f.get_int64("schema"), analysis_schema));
    StoredAnalysis out;
    out.contact = f.get_string("contact");
    out.rule = f.get_string("rule");
    const hdf5::Group states = f.open_group(state_group);
    for (const std::string& name : states.links())
      out.states.emplace_back(name, detail::read_state(states, name, result_schema));
    return out;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{} is a damaged bijam analysis file: {}", path, e.what()));
  }
}

} // namespace bijam
