#include "io/run_record.hpp"

#include "io/dimension_words.hpp"
#include "io/parameter_units.hpp"
#include "io/run_states.hpp"

#include "backbone/isostaticity.hpp"

#include "packing/dimension.hpp"
#include "packing/error.hpp"
#include "packing/provenance.hpp"
#include "packing/version.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <iterator>
#include <limits>
#include <unistd.h>

namespace bijam {

namespace {

using detail::as_int64;
using detail::as_size;

using detail::read_state;
using detail::read_trace;
using detail::write_state;
using detail::write_trace;
using hdf5::Group;

// Schema 4 named the root's schema and wall time as every other bijam file and the
// summary do (schema, wall_s; before: schema_version, wall_seconds).
constexpr std::int64_t one_name_schema = 4;
constexpr const char* schema_attribute = "schema";
constexpr const char* old_schema_attribute = "schema_version";
// The units of /parameters' and /result's attributes, under their names (schema 4).
constexpr const char* units_group = "units";

std::int64_t stored_schema(const Group& root) {
  return root.get_int64(root.has_attribute(schema_attribute) ? schema_attribute
                                                             : old_schema_attribute);
}

void write_parameter(Group& g, const std::string& key, const ParameterValue& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          g.set_bool(key, x);
        else if constexpr (std::is_same_v<T, std::int64_t>)
          g.set_int64(key, x);
        else if constexpr (std::is_same_v<T, std::uint64_t>)
          g.set_uint64(key, x);
        else if constexpr (std::is_same_v<T, double>)
          g.set_double(key, x);
        else
          g.set_string(key, x);
      },
      v);
}

ParameterValue read_parameter(const Group& g, const std::string& key) {
  switch (g.attribute_kind(key)) {
  case hdf5::AttributeKind::Bool:
    return g.get_bool(key);
  case hdf5::AttributeKind::Int64:
    return g.get_int64(key);
  case hdf5::AttributeKind::UInt64:
    return g.get_uint64(key);
  case hdf5::AttributeKind::Double:
    return g.get_double(key);
  case hdf5::AttributeKind::String:
    return g.get_string(key);
  case hdf5::AttributeKind::Other:
    break;
  }
  throw hdf5::Error(
      fmt::format("parameter '{}' of {} has a type bijam does not store", key, g.path()));
}

std::string join_warnings(const std::vector<std::string>& w) {
  std::string out;
  for (const auto& s : w) {
    if (!out.empty())
      out += "; ";
    out += s;
  }
  return out;
}

SummaryValue number(double x) {
  if (!std::isfinite(x))
    return std::nullopt;
  return ParameterValue(x);
}

SummaryValue count(std::size_t n) {
  return ParameterValue(static_cast<std::int64_t>(n));
}

} // namespace

// ---- write / read -------------------------------------------------------------

void write_build_provenance(Group& root) {
  root.set_string("build_compiler", bijam::build_compiler);
  root.set_string("build_flags", bijam::build_flags);
  root.set_string("build_arch", bijam::build_arch);
  root.set_string("build_instruction_set", bijam::build_instruction_set);
  const Provenance& p = provenance();
  root.set_string("provenance_git_commit", p.git_commit);
  root.set_string("provenance_command_line", p.command_line);
  root.set_string("provenance_utc", p.utc_time);
  root.set_string("provenance_host", p.host);
  if (!p.input_path.empty()) {
    root.set_string("provenance_input", p.input_path);
    root.set_string("provenance_input_sha256", p.input_sha256);
  }
}

void write_run(Group& root, const RunResult& r) {
  root.set_string("program", result_program);
  root.set_string("version", bijam::version);
  write_build_provenance(root);
  root.set_int64(schema_attribute, result_schema);
  root.set_string("backend", r.backend);
  root.set_string("contact", r.contact);
  root.set_string("minimiser", r.minimiser);
  root.set_uint64("seed", r.seed);
  const Composition& c = r.composition;
  // Written for spheres only, so a 2D file is what it was before 3D (absent: disks).
  if (c.dimension != 2)
    root.set_int64("dimension", c.dimension);
  root.set_double("delta", c.delta);
  root.set_double("xs_requested", c.xs_requested);
  root.set_double("xs", c.xs);
  root.set_double("fn", c.fn);
  root.set_int64("N", as_int64(c.total()));
  root.set_int64("N_L", as_int64(c.n_large));
  root.set_int64("N_S", as_int64(c.n_small));
  root.set_bool("converged", r.converged);
  root.set_double("wall_s", r.wall_seconds);
  root.set_int64("force_evaluations", as_int64(r.force_evaluations));
  root.set_int64("minimisations", as_int64(r.minimisations));
  root.set_int64("steps", as_int64(r.steps));

  {
    Group p = root.create_group("parameters");
    for (const auto& [key, value] : r.parameters.values)
      write_parameter(p, key, value);
    // An attribute carries no attributes of its own: each one's units sit under its
    // name in a units group beside it.
    Group u = p.create_group(units_group);
    for (const auto& [key, value] : r.parameters.values)
      if (const std::string unit = parameter_units(key, c.dimension); !unit.empty())
        u.set_string(key, unit);
  }
  {
    Group t = root.create_group("transitions");
    t.set_int64("count", r.transitions.count);
    t.set_double("phi_J1", r.transitions.phi_j1);
    t.set_int64("index_J1", as_int64(r.transitions.index_j1));
    t.set_bool("has_phi_J2", r.transitions.phi_j2.has_value());
    if (r.transitions.phi_j2)
      t.set_double("phi_J2", *r.transitions.phi_j2);
    if (r.transitions.index_j2)
      t.set_int64("index_J2", as_int64(*r.transitions.index_j2));
    t.set_double("n_S1_window", r.transitions.ns_j1);
    t.set_int64("n_S1_window_states", as_int64(r.transitions.ns_j1_states));
  }
  {
    Group s = root.create_group("result");
    Group u = s.create_group(units_group);
    for (const auto& [key, value] : run_summary(r))
      if (value) {
        write_parameter(s, key, *value);
        if (const std::string unit = summary_key_doc(key, c.dimension).units; !unit.empty())
          u.set_string(key, unit);
      }
  }
  {
    Group traces = root.create_group("traces");
    for (const Trace& t : r.traces)
      write_trace(traces, t, c.dimension);
  }
  {
    Group states = root.create_group("states");
    if (r.state_j1)
      write_state(states, "J1", *r.state_j1);
    if (r.state_j2)
      write_state(states, "J2", *r.state_j2);
  }
  root.write_strings("warnings", r.warnings,
                     {"text", "what the run warned about, one message per row"});
}

RunResult read_run(const Group& root) {
  RunResult r;
  const std::int64_t schema = stored_schema(root);
  if (schema < oldest_readable_schema || schema > result_schema)
    throw hdf5::Error(fmt::format("{} has schema {}; this bijam reads schemas {} to {}",
                                  root.path(), schema, oldest_readable_schema, result_schema));
  r.backend = root.get_string("backend");
  r.contact = root.get_string("contact");
  r.minimiser = root.get_string("minimiser");
  r.seed = root.get_uint64("seed");
  Composition& c = r.composition;
  if (root.has_attribute("dimension")) {
    const std::int64_t d = root.get_int64("dimension");
    if (!valid_dimension(static_cast<int>(d)) || d != static_cast<int>(d))
      throw hdf5::Error(
          fmt::format("{} has dimension {}; 2 (disks) or 3 (spheres) are allowed", root.path(), d));
    c.dimension = static_cast<int>(d);
  }
  c.delta = root.get_double("delta");
  c.xs_requested = root.get_double("xs_requested");
  c.xs = root.get_double("xs");
  c.fn = root.get_double("fn");
  c.n_large = as_size(root.get_int64("N_L"), "N_L");
  c.n_small = as_size(root.get_int64("N_S"), "N_S");
  if (root.get_int64("N") != as_int64(c.total()))
    throw hdf5::Error(fmt::format("N = {} of {} is not N_L + N_S = {}", root.get_int64("N"),
                                  root.path(), c.total()));
  r.converged = root.get_bool("converged");
  r.wall_seconds = root.get_double(schema >= one_name_schema ? "wall_s" : "wall_seconds");
  r.force_evaluations = as_size(root.get_int64("force_evaluations"), "force_evaluations");
  r.minimisations = as_size(root.get_int64("minimisations"), "minimisations");
  r.steps = as_size(root.get_int64("steps"), "steps");

  {
    const Group p = root.open_group("parameters");
    for (const std::string& key : p.attribute_names())
      r.parameters.values.emplace_back(key, read_parameter(p, key));
  }
  {
    const Group t = root.open_group("transitions");
    const std::int64_t n = t.get_int64("count");
    if (n < 0 || n > 2)
      throw hdf5::Error(fmt::format("{} holds {} transitions", t.path(), n));
    r.transitions.count = static_cast<int>(n);
    r.transitions.phi_j1 = t.get_double("phi_J1");
    r.transitions.index_j1 = as_size(t.get_int64("index_J1"), "index_J1");
    if (t.get_bool("has_phi_J2"))
      r.transitions.phi_j2 = t.get_double("phi_J2");
    if (t.has_attribute("index_J2"))
      r.transitions.index_j2 = as_size(t.get_int64("index_J2"), "index_J2");
    if (t.has_attribute("n_S1_window")) {
      r.transitions.ns_j1 = t.get_double("n_S1_window");
      r.transitions.ns_j1_states = as_size(t.get_int64("n_S1_window_states"), "n_S1_window_states");
    }
  }
  {
    const Group traces = root.open_group("traces");
    for (const std::string& branch : traces.links())
      r.traces.push_back(read_trace(traces, branch, schema));
  }
  {
    const Group states = root.open_group("states");
    if (states.has_group("J1"))
      r.state_j1 = read_state(states, "J1", schema);
    if (states.has_group("J2"))
      r.state_j2 = read_state(states, "J2", schema);
  }
  r.warnings = root.read_strings("warnings");
  return r;
}

void write_run_file(const std::string& path, const RunResult& result) {
  write_hdf5_atomically(path, [&](hdf5::File& f) { write_run(f, result); });
}

RunResult read_run_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("cannot read '{}': no such file", path));
  if (!hdf5::File::is_hdf5(path))
    throw InputError(fmt::format("{} is not a bijam result file (not an HDF5 file)", path));
  try {
    const hdf5::File f = hdf5::File::open(path);
    if (!f.has_attribute("program") || f.attribute_kind("program") != hdf5::AttributeKind::String ||
        f.get_string("program") != result_program)
      throw InputError(fmt::format("{} is not a bijam result file", path));
    const char* name = f.has_attribute(schema_attribute) ? schema_attribute : old_schema_attribute;
    if (!f.has_attribute(name) || f.attribute_kind(name) != hdf5::AttributeKind::Int64)
      throw InputError(fmt::format("{} is not a bijam result file (no schema version)", path));
    const std::int64_t schema = f.get_int64(name);
    if (schema < oldest_readable_schema || schema > result_schema)
      throw InputError(fmt::format("{}: schema {} not supported (this bijam {} reads schema {})",
                                   path, schema, bijam::version, result_schema));
    return read_run(f);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // hdf5::Error, or what a damaged size or code runs into (bad_alloc, out_of_range).
    throw InputError(fmt::format("{} is a damaged bijam result file: {}", path, e.what()));
  }
}

// ---- summary ------------------------------------------------------------------

Summary run_summary(const RunResult& r) {
  Summary s;
  auto put = [&](std::string key, SummaryValue v) { s.emplace_back(std::move(key), std::move(v)); };
  const Composition& c = r.composition;
  put("backend", ParameterValue(r.backend));
  put("contact", ParameterValue(r.contact));
  put("minimiser", r.minimiser.empty() ? SummaryValue() : ParameterValue(r.minimiser));
  put("seed", ParameterValue(std::uint64_t{r.seed}));
  // A column of 3D results only, so a 2D table is what it was before 3D.
  if (c.dimension != 2)
    put("dimension", ParameterValue(static_cast<std::int64_t>(c.dimension)));
  put("delta", number(c.delta));
  put("xs", number(c.xs));
  put("xs_requested", number(c.xs_requested));
  put("fn", number(c.fn));
  put("N", count(c.total()));
  put("N_L", count(c.n_large));
  put("N_S", count(c.n_small));
  put("converged", ParameterValue(r.converged));
  put("transitions", ParameterValue(static_cast<std::int64_t>(r.transitions.count)));
  put("phi_J1", r.transitions.count >= 1 ? number(r.transitions.phi_j1) : SummaryValue());
  put("phi_J2", r.transitions.count >= 2 && r.transitions.phi_j2 ? number(*r.transitions.phi_j2)
                                                                 : SummaryValue());
  // A re-analysed run may locate a transition on a state it holds only as a trace
  // point: its observables then come from the trace.
  const Trace* branch = r.trace("decompression");
  auto at = [&](int k, const std::optional<FullState>& state, bool present,
                std::optional<std::size_t> index) {
    const StateObservables* o = present && state ? &state->observables : nullptr;
    if (present && !o && branch && index && *index < branch->states.size())
      o = &branch->states[*index];
    auto field = [&](const char* stem, const char* suffix, double StateObservables::*m) {
      put(fmt::format("{}{}{}", stem, k, suffix), o ? number(o->*m) : SummaryValue());
    };
    field("n_L", "", &StateObservables::n_large);
    field("n_S", "", &StateObservables::n_small);
    field("n_L", "_of_all", &StateObservables::n_large_of_all);
    field("n_S", "_of_all", &StateObservables::n_small_of_all);
    field("alpha", "", &StateObservables::mean_overlap);
    field("Z", "", &StateObservables::z_mean);
    field("Z", "_backbone", &StateObservables::z_backbone);
    field("P", "", &StateObservables::pressure);
    field("E", "", &StateObservables::energy_per_particle);
    field("rattlers", "", &StateObservables::rattler_fraction);
    // Maxwell's count on the backbone: isostatic at jamming is 2 N' - 1 contacts.
    // It needs the full state; a re-analysed transition on a trace point has none.
    const std::optional<Isostaticity> iso =
        present && state ? std::optional<Isostaticity>(isostaticity(*state)) : std::nullopt;
    put(fmt::format("backbone_disks{}", k), iso ? count(iso->disks) : SummaryValue());
    put(fmt::format("backbone_contacts{}", k), iso ? count(iso->contacts) : SummaryValue());
    put(fmt::format("isostatic_contacts{}", k), iso ? count(iso->isostatic) : SummaryValue());
  };
  at(1, r.state_j1, r.transitions.count >= 1, r.transitions.index_j1);
  put("n_S1_window", r.transitions.count >= 1 ? number(r.transitions.ns_j1) : SummaryValue());
  at(2, r.state_j2, r.transitions.count >= 2, r.transitions.index_j2);
  put("wall_s", number(r.wall_seconds));
  put("force_evaluations", count(r.force_evaluations));
  put("minimisations", count(r.minimisations));
  put("steps", count(r.steps));
  put("warnings", ParameterValue(join_warnings(r.warnings)));
  return s;
}

// ---- what the summary's keys mean ----------------------------------------------

SummaryKeyDoc summary_key_doc(const std::string& key, int dimension) {
  // Wordings of io/dimension_words.hpp, in the words of the run's dimension.
  const DimensionWords& words = dimension_words(dimension);
  struct Fixed {
    const char *key, *units, *description;
  };
  static constexpr Fixed fixed[] = {
      {"backend", "text", "fire or dem"},
      {"contact", "text", "contact law (hertz or harmonic)"},
      {"minimiser", "text", "energy minimiser of the fire backend (empty for dem)"},
      {"seed", "index", "seed of the initial configuration (unsigned 64-bit)"},
      {"dimension", "1", "3: spheres in a periodic cube, X_S by volume (delta^3; absent: disks)"},
      {"delta", "1", "size ratio r_S / r_L"},
      {"xs", "1", "realised X_S = N_S {delta_d} / (N_L + N_S {delta_d})"},
      {"xs_requested", "1", "requested {area} fraction of the small {disks} X_S"},
      {"fn", "1", "realised number fraction of the small {disks} N_S / N"},
      {"N", "count", "number of {disks}"},
      {"N_L", "count", "number of large {disks}"},
      {"N_S", "count", "number of small {disks}"},
      {"converged", "flag", "1: every minimisation or stage reached its criterion"},
      {"transitions", "count", "jamming transitions found (0 never jammed, 1 or 2)"},
      {"phi_J1", "1", "packing fraction of the first jamming transition"},
      {"phi_J2", "1", "packing fraction of the second jamming transition (NaN: one)"},
      {"n_S1_window", "1",
       "n_S at phi_J1 as the second-transition rule read it (median over a window of states)"},
      {"wall_s", "s", "wall-clock time of the run"},
      {"force_evaluations", "count", "force evaluations of the run"},
      {"minimisations", "count", "energy minimisations (fire)"},
      {"steps", "count", "integration steps (dem)"},
      {"warnings", "text", "the run's warnings, joined by \"; \""},
  };
  for (const Fixed& f : fixed)
    if (key == f.key)
      return {f.units, in_words(f.description, words)};
  // Per transition k: the stem, k, then the qualifier (n_L1, n_L1_of_all, Z1_backbone).
  struct PerTransition {
    const char *stem, *qualifier, *units, *description;
  };
  static constexpr PerTransition per[] = {
      {"n_L", "", "1", "large {disks}' backbone fraction N_L^c / N_L"},
      {"n_S", "", "1", "small {disks}' backbone fraction N_S^c / N_S"},
      {"n_L", "_of_all", "1", "large backbone {disks} over all {disks} N_L^c / N"},
      {"n_S", "_of_all", "1", "small backbone {disks} over all {disks} N_S^c / N"},
      {"alpha", "", "d_L", "mean overlap sum alpha / (d_L N_c)"},
      {"Z", "", "1", "mean contact number over all {disks}"},
      {"Z", "_backbone", "1", "mean contact number of the backbone {disks} among themselves"},
      {"P", "", "{pressure}", "virial pressure"},
      {"E", "", "F_0 d_L", "elastic energy per {disk}"},
      {"rattlers", "", "1", "fraction of the {disks} that are rattlers"},
      {"backbone_disks", "", "count", "backbone {disks} N'"},
      {"backbone_contacts", "", "count", "contacts among the backbone {disks}"},
      {"isostatic_contacts", "", "count",
       "{isostatic}, the contacts of an isostatic periodic packing"},
  };
  for (int k = 1; k <= 2; ++k)
    for (const PerTransition& q : per)
      if (key == fmt::format("{}{}{}", q.stem, k, q.qualifier))
        return {in_words(q.units, words),
                fmt::format("{} at phi_J{}", in_words(q.description, words), k)};
  return {};
}

} // namespace bijam
