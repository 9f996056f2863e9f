#include "sweeps/results_table.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Units as in the run file's traces (io/run_record.cpp): lengths in d_L, forces in
// F_0 (k d_L harmonic, E* d_L^2 Hertz), pressures in F_0 / d_L; "1" dimensionless.
std::vector<Column> make_columns() {
  using K = ColumnKind;
  return {
      {"task", K::Int, "index", "task number (delta-major, then composition, then seed)"},
      {"status", K::Text, "text",
       "ok, unconverged (a minimisation or stage did not converge) "
       "or failed"},
      {"error", K::Text, "text", "why a failed task failed (empty otherwise)"},
      {"backend", K::Text, "text", "fire or dem"},
      {"contact", K::Text, "text", "contact law (hertz or harmonic)"},
      {"minimiser", K::Text, "text", "energy minimiser of the fire backend (empty for dem)"},
      {"delta", K::Double, "1", "size ratio r_S / r_L"},
      {"xs_requested", K::Double, "1", "requested area fraction of the small disks X_S"},
      {"xs", K::Double, "1", "realised X_S = N_S delta^2 / (N_L + N_S delta^2)"},
      {"fn", K::Double, "1", "realised number fraction of the small disks N_S / N"},
      {"N", K::Int, "count", "number of disks"},
      {"N_L", K::Int, "count", "number of large disks"},
      {"N_S", K::Int, "count", "number of small disks"},
      {"NS_over_NL", K::Double, "1", "N_S / N_L"},
      {"seed", K::UInt, "index", "seed of the initial configuration (unsigned 64-bit)"},
      {"converged", K::Int, "flag", "1: every minimisation or stage reached its criterion"},
      {"transitions", K::Int, "count", "jamming transitions found (0 never jammed, 1 or 2)"},
      {"phi_J1", K::Double, "1", "packing fraction of the first jamming transition"},
      {"phi_J2", K::Double, "1", "packing fraction of the second jamming transition (NaN: one)"},
      {"n_L1", K::Double, "1", "large disks' backbone fraction N_L^c / N_L at phi_J1"},
      {"n_S1", K::Double, "1", "small disks' backbone fraction N_S^c / N_S at phi_J1"},
      {"n_L2", K::Double, "1", "N_L^c / N_L at phi_J2"},
      {"n_S2", K::Double, "1", "N_S^c / N_S at phi_J2"},
      {"dn_S", K::Double, "1", "n_S2 - n_S1, the small disks' jump at the second transition"},
      {"n_S1_of_all", K::Double, "1", "N_S^c / N at phi_J1 (the paper's normalisation)"},
      {"n_S2_of_all", K::Double, "1", "N_S^c / N at phi_J2 (the paper's normalisation)"},
      {"n_S1_window", K::Double, "1",
       "n_S at phi_J1 as the second-transition rule read it "
       "(median over a window of states)"},
      {"alpha1", K::Double, "d_L", "mean overlap sum alpha / (d_L N_c) at phi_J1"},
      {"alpha2", K::Double, "d_L", "mean overlap at phi_J2"},
      {"Z1", K::Double, "1", "mean contact number over all disks at phi_J1"},
      {"P1", K::Double, "F_0/d_L", "virial pressure at phi_J1"},
      {"backbone_disks1", K::Int, "count", "backbone disks N' at phi_J1"},
      {"backbone_contacts1", K::Int, "count", "contacts among the backbone disks at phi_J1"},
      {"isostatic_contacts1", K::Int, "count",
       "2 N' - 1, the contacts of an isostatic periodic "
       "packing of the backbone"},
      {"Z2", K::Double, "1", "mean contact number over all disks at phi_J2"},
      {"P2", K::Double, "F_0/d_L", "virial pressure at phi_J2"},
      {"wall_s", K::Double, "s", "wall-clock time of the run"},
      {"force_evaluations", K::Int, "count", "force evaluations of the run"},
      {"minimisations", K::Int, "count", "energy minimisations (fire)"},
      {"steps", K::Int, "count", "integration steps (dem)"},
      {"warnings", K::Text, "text", "the run's warnings, joined by \"; \""}};
}

double to_number(const ParameterValue& v) {
  return std::visit(
      [](const auto& x) -> double {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>)
          return nan;
        else
          return static_cast<double>(x);
      },
      v);
}

void put(Summary& s, const std::string& key, SummaryValue v) {
  for (auto& kv : s)
    if (kv.first == key) {
      kv.second = std::move(v);
      return;
    }
  s.emplace_back(key, std::move(v));
}

} // namespace

const std::vector<Column>& table_columns() {
  static const std::vector<Column> columns = make_columns();
  return columns;
}

const SummaryValue* TableRow::find(const std::string& key) const {
  for (const auto& kv : values)
    if (kv.first == key)
      return &kv.second;
  return nullptr;
}

double TableRow::number(const std::string& key) const {
  const SummaryValue* v = find(key);
  return v && *v ? to_number(**v) : nan;
}

std::string TableRow::text(const std::string& key) const {
  const SummaryValue* v = find(key);
  if (!v || !*v)
    return {};
  if (const auto* s = std::get_if<std::string>(&**v))
    return *s;
  if (const auto* u = std::get_if<std::uint64_t>(&**v))
    return std::to_string(*u);
  const double x = to_number(**v);
  return fmt::format("{:.10g}", x);
}

std::uint64_t TableRow::unsigned_number(const std::string& key) const {
  const SummaryValue* v = find(key);
  if (!v || !*v)
    return 0;
  if (const auto* u = std::get_if<std::uint64_t>(&**v))
    return *u;
  if (const auto* i = std::get_if<std::int64_t>(&**v))
    return *i < 0 ? 0 : static_cast<std::uint64_t>(*i);
  return 0;
}

TableRow row_from_result(const Task& task, const RunResult& result) {
  TableRow row;
  row.task = task.index;
  row.status = result.converged ? "ok" : "unconverged";
  row.values = run_summary(result);
  const auto& c = result.composition;
  put(row.values, "NS_over_NL",
      c.n_large > 0 ? SummaryValue(static_cast<double>(c.n_small) / static_cast<double>(c.n_large))
                    : SummaryValue());
  const double n1 = row.number("n_S1");
  const double n2 = row.number("n_S2");
  put(row.values, "dn_S",
      std::isfinite(n1) && std::isfinite(n2) ? SummaryValue(n2 - n1) : SummaryValue());
  return row;
}

TableRow row_from_failure(const Task& task, const Grid& grid, const std::string& error) {
  TableRow row;
  row.task = task.index;
  row.status = "failed";
  row.error = error;
  put(row.values, "backend", std::string(grid.backend));
  put(row.values, "delta", task.delta);
  put(row.values, grid.composition_key == "xs" ? "xs_requested" : "fn", task.composition);
  put(row.values, "N", static_cast<std::int64_t>(grid.n));
  put(row.values, "seed", std::uint64_t{task.seed});
  put(row.values, "transitions", std::int64_t{0});
  return row;
}

void write_table(hdf5::Group& group, const std::vector<TableRow>& rows) {
  std::string order;
  for (const Column& col : table_columns()) {
    const std::string name = col.name;
    const hdf5::Doc doc{col.units, col.description};
    order += (order.empty() ? "" : ",") + name;
    if (name == "task") {
      std::vector<std::int64_t> v;
      for (const auto& r : rows)
        v.push_back(static_cast<std::int64_t>(r.task));
      group.write_int64s(name, v, doc);
    } else if (name == "status" || name == "error") {
      std::vector<std::string> v;
      for (const auto& r : rows)
        v.push_back(name == "status" ? r.status : r.error);
      group.write_strings(name, v, doc);
    } else if (col.kind == ColumnKind::Text) {
      std::vector<std::string> v;
      for (const auto& r : rows)
        v.push_back(r.text(name));
      group.write_strings(name, v, doc);
    } else if (col.kind == ColumnKind::UInt) {
      std::vector<std::uint64_t> v;
      for (const auto& r : rows)
        v.push_back(r.unsigned_number(name));
      group.write_uint64s(name, v, doc);
    } else if (col.kind == ColumnKind::Int) {
      // Integers have no missing-value marker; -1 stands for absent (a failed task).
      std::vector<std::int64_t> v;
      for (const auto& r : rows) {
        const double x = r.number(name);
        v.push_back(std::isfinite(x) ? static_cast<std::int64_t>(std::llround(x)) : -1);
      }
      group.write_int64s(name, v, doc);
    } else {
      std::vector<double> v;
      for (const auto& r : rows)
        v.push_back(r.number(name));
      group.write_doubles(name, v, doc);
    }
  }
  group.set_string("columns", order);
  group.set_string("missing", "NaN in number columns, -1 in integer columns, \"\" in text");
}

std::vector<TableRow> read_table(const hdf5::Group& group) {
  std::vector<TableRow> rows;
  const auto tasks = group.read_int64s("task");
  rows.resize(tasks.size());
  for (std::size_t k = 0; k < tasks.size(); ++k)
    rows[k].task = static_cast<std::size_t>(tasks[k]);
  for (const Column& col : table_columns()) {
    const std::string name = col.name;
    if (name == "task" || !group.has(name))
      continue;
    if (col.kind == ColumnKind::Text) {
      const auto v = group.read_strings(name);
      for (std::size_t k = 0; k < rows.size() && k < v.size(); ++k) {
        if (name == "status")
          rows[k].status = v[k];
        else if (name == "error")
          rows[k].error = v[k];
        else
          rows[k].values.emplace_back(name, v[k].empty() ? SummaryValue() : SummaryValue(v[k]));
      }
    } else if (col.kind == ColumnKind::UInt) {
      const auto v = group.read_uint64s(name);
      for (std::size_t k = 0; k < rows.size() && k < v.size(); ++k)
        rows[k].values.emplace_back(name, SummaryValue(v[k]));
    } else if (col.kind == ColumnKind::Int) {
      const auto v = group.read_int64s(name);
      for (std::size_t k = 0; k < rows.size() && k < v.size(); ++k)
        rows[k].values.emplace_back(name, v[k] < 0 ? SummaryValue() : SummaryValue(v[k]));
    } else {
      const auto v = group.read_doubles(name);
      for (std::size_t k = 0; k < rows.size() && k < v.size(); ++k)
        rows[k].values.emplace_back(name,
                                    std::isfinite(v[k]) ? SummaryValue(v[k]) : SummaryValue());
    }
  }
  return rows;
}

} // namespace bijam
