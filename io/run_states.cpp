#include "io/run_states.hpp"

#include "io/dimension_words.hpp"
#include "packing/dimension.hpp"
#include "packing/error.hpp"

#include <cmath>
#include <iterator>
#include <limits>

namespace bijam::detail {

namespace {

using hdf5::Group;

// One table of the StateObservables fields, so traces (columns) and states
// (attributes) use the same names and nothing is forgotten on either side. The
// names are the summary's (run --json, /result, the sweep table) without the
// transition number: n_L here is n_L1 at phi_J1 and n_L2 at phi_J2 there.
struct DoubleField {
  const char* name;
  const char* schema2_name; // what schemas 1 and 2 called it
  double StateObservables::*member;
  const char* units;
  const char* description;
};

// Units (docs/definitions.md, "Units and model"): lengths in d_L, the large-disk diameter; forces
// in F_0, the contact constant's unit (k d_L harmonic, E* d_L^2 Hertz); energies in F_0 d_L; the
// virial pressure in F_0 / d_L^(d-1). Units and descriptions are wordings of
// io/dimension_words.hpp, filled in with the words of the file's dimension.
constexpr DoubleField double_fields[] = {
    {"phi", "phi", &StateObservables::phi, "1",
     "packing fraction, sum of {disk} {areas} / box {area}"},
    {"P", "pressure", &StateObservables::pressure, "{pressure}",
     "virial pressure of the elastic contact forces"},
    {"E", "energy_per_particle", &StateObservables::energy_per_particle, "F_0 d_L",
     "elastic energy per {disk} (minimised energy for fire)"},
    {"K", "kinetic_per_particle", &StateObservables::kinetic_per_particle, "F_0 d_L",
     "kinetic energy per {disk} (0 for fire)"},
    {"Z", "z_mean", &StateObservables::z_mean, "1",
     "mean contact number over all {disks} (contacts above the energy floor)"},
    {"Z_backbone", "z_backbone", &StateObservables::z_backbone, "1",
     "2 x contacts between backbone {disks} / number of backbone {disks}"},
    {"n_L", "n_large", &StateObservables::n_large, "1",
     "backbone fraction of the large {disks}, N_L^c / N_L (the run's backbone rule)"},
    {"n_S", "n_small", &StateObservables::n_small, "1",
     "backbone fraction of the small {disks}, N_S^c / N_S (the run's backbone rule)"},
    {"n_L_of_all", "n_large_of_all", &StateObservables::n_large_of_all, "1",
     "large backbone {disks} over all {disks}, N_L^c / N (the paper's normalisation)"},
    {"n_S_of_all", "n_small_of_all", &StateObservables::n_small_of_all, "1",
     "small backbone {disks} over all {disks}, N_S^c / N (the paper's normalisation)"},
    {"alpha", "mean_overlap", &StateObservables::mean_overlap, "d_L",
     "mean overlap, sum of contact overlaps / (d_L N_c)"},
    {"alpha_max", "max_overlap", &StateObservables::max_overlap, "d_L", "largest contact overlap"},
    {"rattlers", "rattler_fraction", &StateObservables::rattler_fraction, "1",
     "fraction of the {disks} that are rattlers"},
    {"pruned_n_L", "pruned_n_large", &StateObservables::pruned_n_large, "1",
     "N_L^c / N_L under the pruned rule (rigid cluster, iterative removal of Z < {core})"},
    {"pruned_n_S", "pruned_n_small", &StateObservables::pruned_n_small, "1",
     "N_S^c / N_S under the pruned rule"},
    {"pruned_n_L_of_all", "pruned_n_large_of_all", &StateObservables::pruned_n_large_of_all, "1",
     "N_L^c / N under the pruned rule"},
    {"pruned_n_S_of_all", "pruned_n_small_of_all", &StateObservables::pruned_n_small_of_all, "1",
     "N_S^c / N under the pruned rule"},
    {"z4_n_L", "z4_n_large", &StateObservables::z4_n_large, "1",
     "N_L^c / N_L under the z4 rule (the paper's class Z >= {rigid})"},
    {"z4_n_S", "z4_n_small", &StateObservables::z4_n_small, "1", "N_S^c / N_S under the z4 rule"},
    {"z4_n_L_of_all", "z4_n_large_of_all", &StateObservables::z4_n_large_of_all, "1",
     "N_L^c / N under the z4 rule"},
    {"z4_n_S_of_all", "z4_n_small_of_all", &StateObservables::z4_n_small_of_all, "1",
     "N_S^c / N under the z4 rule"},
};
// The first fields every schema has; schema 1 files lack the per-rule ones after
// them, which then read as NaN (unknown, so no rule can act on them).
constexpr std::size_t schema1_fields = 13;
// Schema 3 renamed the observables to the summary's names, added the bisection
// flag and named the per-disk contact number as the configuration formats do.
constexpr std::int64_t renamed_schema = 3;
constexpr const char* contacts_field = "contacts";
constexpr const char* converged_field = "converged";
constexpr const char* bisection_field = "bisection";
constexpr const char* coordination_field = "coordination";

// The classes under each rule by name, beside `class` (the run's rule's).
struct RuleClasses {
  const char* dataset;
  std::vector<ParticleClass> FullState::*member;
  const char* description;
};
const RuleClasses rule_classes[] = {
    {"class_pruned", &FullState::cls_pruned,
     "0 rattler, 2 backbone under the pruned rule (k = {core} core; it has no marginal class)"},
    {"class_z4", &FullState::cls_z4,
     "0 rattler (Z < {marginal}), 1 marginal (Z = {marginal}), 2 backbone (Z >= {rigid}): the "
     "paper's classes"},
};

std::vector<std::uint8_t> class_codes(const std::vector<ParticleClass>& cls, std::size_t n,
                                      const std::string& state) {
  if (cls.size() != n)
    throw hdf5::Error(
        fmt::format("cannot store state {}: {} classes for {} disks", state, cls.size(), n));
  std::vector<std::uint8_t> codes(n);
  for (std::size_t k = 0; k < n; ++k)
    codes[k] = static_cast<std::uint8_t>(cls[k]);
  return codes;
}
constexpr const char* schema2_coordination_field = "z";

const char* stored_name(const DoubleField& f, std::int64_t schema) {
  return schema >= renamed_schema ? f.name : f.schema2_name;
}

void check_branch_name(const std::string& branch) {
  if (branch.empty() || branch == "." || branch.find('/') != std::string::npos)
    throw hdf5::Error(fmt::format(
        "cannot store trace '{}': a branch name must be non-empty, not '.', and hold no '/'",
        branch));
}

} // namespace

void write_trace(Group& traces, const Trace& t, int dimension) {
  check_branch_name(t.branch);
  const DimensionWords& words = dimension_words(dimension);
  if (traces.has(t.branch))
    throw hdf5::Error(fmt::format("cannot store two traces of branch '{}'", t.branch));
  Group g = traces.create_group(t.branch);
  std::vector<double> column(t.states.size());
  for (const DoubleField& f : double_fields) {
    for (std::size_t k = 0; k < t.states.size(); ++k)
      column[k] = t.states[k].*f.member;
    g.write_doubles(f.name, column, {in_words(f.units, words), in_words(f.description, words)});
  }
  std::vector<std::int64_t> contacts(t.states.size());
  std::vector<std::uint8_t> converged(t.states.size()), bisection(t.states.size());
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    contacts[k] = as_int64(t.states[k].contacts);
    converged[k] = t.states[k].converged ? 1 : 0;
    bisection[k] = t.states[k].bisection ? 1 : 0;
  }
  g.write_int64s(contacts_field, contacts,
                 {"1", "number of contacts N_c (overlapping pairs above the energy floor)"});
  g.write_uint8s(converged_field, converged,
                 {"flag", "1: the minimiser (or integrator) reached its criterion at this state"});
  g.write_uint8s(bisection_field, bisection,
                 {"flag", "1: a state added by the bisection that refines phi_J1 or phi_J2 "
                          "(appended after the branch's regular steps, so phi is not monotonic); "
                          "0: a state of the protocol's regular schedule"});
}

Trace read_trace(const Group& traces, const std::string& branch, std::int64_t schema) {
  const Group g = traces.open_group(branch);
  Trace t;
  t.branch = branch;
  std::size_t n = 0;
  bool first = true;
  auto check_length = [&](std::size_t len, const char* name) {
    if (first) {
      n = len;
      t.states.resize(n);
      first = false;
    } else if (len != n) {
      throw hdf5::Error(
          fmt::format("column {} of {} has {} rows, the others {}", name, g.path(), len, n));
    }
  };
  for (std::size_t field = 0; field < std::size(double_fields); ++field) {
    const DoubleField& f = double_fields[field];
    const char* name = stored_name(f, schema);
    if (field >= schema1_fields && !g.has(name)) {
      for (StateObservables& st : t.states)
        st.*f.member = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const std::vector<double> column = g.read_doubles(name);
    check_length(column.size(), name);
    for (std::size_t k = 0; k < n; ++k) {
      // Every observable of a state is a non-negative number, or NaN where it is undefined
      // (no small disks, an empty backbone): anything else is a damaged file, not a result.
      if (!(std::isnan(column[k]) || (std::isfinite(column[k]) && column[k] >= 0.0)))
        throw hdf5::Error(
            fmt::format("{}/{} holds {} at row {} (damaged)", g.path(), name, column[k], k));
      t.states[k].*f.member = column[k];
    }
  }
  const std::vector<std::int64_t> contacts = g.read_int64s(contacts_field);
  check_length(contacts.size(), contacts_field);
  const std::vector<std::uint8_t> converged = g.read_uint8s(converged_field);
  check_length(converged.size(), converged_field);
  // Files before schema 3 did not flag bisection states: read as regular ones.
  std::vector<std::uint8_t> bisection(n, 0);
  if (schema >= renamed_schema) {
    bisection = g.read_uint8s(bisection_field);
    check_length(bisection.size(), bisection_field);
  }
  for (std::size_t k = 0; k < n; ++k) {
    t.states[k].contacts = as_size(contacts[k], "a contact count");
    t.states[k].converged = converged[k] != 0;
    t.states[k].bisection = bisection[k] != 0;
  }
  return t;
}

namespace {

void write_observables(Group& g, const StateObservables& s) {
  for (const DoubleField& f : double_fields)
    g.set_double(f.name, s.*f.member);
  g.set_int64(contacts_field, as_int64(s.contacts));
  g.set_bool(converged_field, s.converged);
}

StateObservables read_observables(const Group& g, std::int64_t schema) {
  StateObservables s;
  for (std::size_t field = 0; field < std::size(double_fields); ++field) {
    const DoubleField& f = double_fields[field];
    const char* name = stored_name(f, schema);
    s.*f.member = field >= schema1_fields && !g.has_attribute(name)
                      ? std::numeric_limits<double>::quiet_NaN()
                      : g.get_double(name);
  }
  s.contacts = as_size(g.get_int64(contacts_field), "a contact count");
  s.converged = g.get_bool(converged_field);
  return s;
}

} // namespace

void write_state(Group& states, const std::string& name, const FullState& s) {
  const std::size_t n = s.packing.size();
  const auto d = static_cast<std::size_t>(s.packing.dimension);
  if (s.packing.pos.size() != d * n || s.packing.species.size() != n || s.z.size() != n ||
      s.cls.size() != n)
    throw hdf5::Error(fmt::format("cannot store state {}: its per-disk arrays differ in length "
                                  "(radii {}, positions {}, species {}, z {}, class {})",
                                  name, n, s.packing.pos.size(), s.packing.species.size(),
                                  s.z.size(), s.cls.size()));
  const DimensionWords& words = dimension_words(s.packing.dimension);
  Group g = states.create_group(name);
  g.set_double("box", s.packing.box);
  write_observables(g, s.observables);
  g.set_string("species_codes", "0 large, 1 small");
  g.set_string("class_codes", "0 rattler, 1 marginal, 2 backbone");
  g.write_matrix("positions", s.packing.pos, n, d,
                 {"d_L", in_words("{disk} centres, one row {xy} per {disk}; not wrapped into the "
                                  "box: a centre may lie outside [0, box), x mod box is its image "
                                  "inside",
                                  words)});
  g.write_doubles("radii", s.packing.radius,
                  {"d_L", in_words("{disk} radii (r_L = 1/2, r_S = delta/2)", words)});
  std::vector<std::uint8_t> species(n), cls(n);
  std::vector<std::int64_t> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    species[k] = static_cast<std::uint8_t>(s.packing.species[k]);
    cls[k] = static_cast<std::uint8_t>(s.cls[k]);
    z[k] = s.z[k];
  }
  g.write_uint8s("species", species, {"code", "0 large, 1 small"});
  g.write_int64s(
      coordination_field, z,
      {"1", in_words("contact number Z of each {disk} (contacts above the energy floor)", words)});
  g.write_uint8s("class", cls,
                 {"code", "0 rattler, 1 marginal, 2 backbone (the run's backbone rule)"});
  for (const RuleClasses& r : rule_classes)
    if (!(s.*r.member).empty())
      g.write_uint8s(r.dataset, class_codes(s.*r.member, n, name),
                     {"code", in_words(r.description, words)});
}

FullState read_state(const Group& states, const std::string& name, std::int64_t schema) {
  const Group g = states.open_group(name);
  FullState s;
  s.packing.box = g.get_double("box");
  s.observables = read_observables(g, schema);
  const hdf5::Matrix pos = g.read_matrix("positions");
  s.packing.radius = g.read_doubles("radii");
  const std::size_t n = s.packing.radius.size();
  if (!valid_dimension(static_cast<int>(pos.cols)) || pos.rows != n)
    throw hdf5::Error(fmt::format("{}/positions is {} x {}, expected {} x 2 (disks) or {} x 3 "
                                  "(spheres)",
                                  g.path(), pos.rows, pos.cols, n, n));
  s.packing.dimension = static_cast<int>(pos.cols);
  s.packing.pos = pos.data;
  // A damaged number must not reach a picture or an export as a NaN or a zero box.
  if (!(std::isfinite(s.packing.box) && s.packing.box > 0.0))
    throw hdf5::Error(fmt::format("{} has box {}", g.path(), s.packing.box));
  for (double r : s.packing.radius)
    if (!(std::isfinite(r) && r > 0.0 && r < s.packing.box))
      throw hdf5::Error(fmt::format("{}/radii holds {}", g.path(), r));
  for (double x : s.packing.pos)
    if (!std::isfinite(x))
      throw hdf5::Error(fmt::format("{}/positions holds {}", g.path(), x));
  const std::vector<std::uint8_t> species = g.read_uint8s("species");
  const std::vector<std::int64_t> z =
      g.read_int64s(schema >= renamed_schema ? coordination_field : schema2_coordination_field);
  const std::vector<std::uint8_t> cls = g.read_uint8s("class");
  if (species.size() != n || z.size() != n || cls.size() != n)
    throw hdf5::Error(fmt::format("the per-disk datasets of {} differ in length", g.path()));
  s.packing.species.resize(n);
  s.z.resize(n);
  s.cls.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (species[k] > 1)
      throw hdf5::Error(fmt::format("{}/species holds code {}", g.path(), species[k]));
    if (cls[k] > 2)
      throw hdf5::Error(fmt::format("{}/class holds code {}", g.path(), cls[k]));
    if (z[k] < 0 || static_cast<std::size_t>(z[k]) >= n)
      throw hdf5::Error(
          fmt::format("{}/coordination holds {} for one of {} disks (damaged)", g.path(), z[k], n));
    s.packing.species[k] = static_cast<Species>(species[k]);
    s.cls[k] = static_cast<ParticleClass>(cls[k]);
    s.z[k] = static_cast<int>(z[k]);
  }
  // Files before the per-rule classes lack them; the vectors then stay empty.
  for (const RuleClasses& r : rule_classes) {
    if (!g.has(r.dataset))
      continue;
    const std::vector<std::uint8_t> codes = g.read_uint8s(r.dataset);
    if (codes.size() != n)
      throw hdf5::Error(
          fmt::format("{}/{} holds {} codes for {} disks", g.path(), r.dataset, codes.size(), n));
    std::vector<ParticleClass>& out = s.*r.member;
    out.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (codes[k] > 2)
        throw hdf5::Error(fmt::format("{}/{} holds code {}", g.path(), r.dataset, codes[k]));
      out[k] = static_cast<ParticleClass>(codes[k]);
    }
  }
  return s;
}

} // namespace bijam::detail
