#include "sweeps/results_table.hpp"

#include "io/dimension_words.hpp"
#include "packing/dimension.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace bijam {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Units as in the run file's traces (io/run_record.cpp); the summary's keys take
// theirs from summary_key_doc, the others are described here, in wordings of
// io/dimension_words.hpp. `dimension` is a column of 3D tables only, so that a 2D table
// is what it was before 3D.
std::vector<Column> make_columns(int dimension) {
  using K = ColumnKind;
  std::vector<Column> columns = {
      {"task", K::Int, "index", "task number (delta-major, then composition, then seed)"},
      {"status", K::Text, "text",
       "ok, unconverged (a minimisation or stage did not converge) "
       "or failed"},
      {"error", K::Text, "text", "why a failed task failed (empty otherwise)"},
      {"backend", K::Text},
      {"contact", K::Text},
      {"minimiser", K::Text},
      {"dimension", K::Int},
      {"delta", K::Double},
      {"xs_requested", K::Double},
      {"xs", K::Double},
      {"fn", K::Double},
      {"N", K::Int},
      {"N_L", K::Int},
      {"N_S", K::Int},
      {"NS_over_NL", K::Double, "1", "N_S / N_L"},
      {"seed", K::UInt},
      {"converged", K::Int},
      {"transitions", K::Int},
      {"phi_J1", K::Double},
      {"phi_J2", K::Double},
      {"n_L1", K::Double},
      {"n_S1", K::Double},
      {"n_L2", K::Double},
      {"n_S2", K::Double},
      {"dn_S", K::Double, "1", "n_S2 - n_S1, the small {disks}' jump at the second transition"},
      {"n_S1_of_all", K::Double},
      {"n_S2_of_all", K::Double},
      {"n_S1_window", K::Double},
      {"alpha1", K::Double},
      {"alpha2", K::Double},
      {"Z1", K::Double},
      {"P1", K::Double},
      {"backbone_disks1", K::Int},
      {"backbone_contacts1", K::Int},
      {"isostatic_contacts1", K::Int},
      {"Z2", K::Double},
      {"P2", K::Double},
      {"wall_s", K::Double},
      {"force_evaluations", K::Int},
      {"minimisations", K::Int},
      {"steps", K::Int},
      {"warnings", K::Text}};
  if (dimension == 2)
    std::erase_if(columns, [](const Column& c) { return std::string_view(c.name) == "dimension"; });
  return columns;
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

const std::vector<Column>& table_columns(int dimension) {
  check_dimension(dimension);
  static const std::vector<Column> columns[] = {make_columns(2), make_columns(3)};
  return columns[dimension - min_dimension];
}

int table_dimension(const std::vector<TableRow>& rows) {
  for (const TableRow& r : rows)
    if (r.number("dimension") == 3.0)
      return 3;
  return 2;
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
  // A failed run has no summary to carry its dimension: the grid's options give it, so a
  // 3D sweep whose runs all failed still has a table in the words of spheres.
  for (const auto& [key, value] : grid.options)
    if (key == "dimension" && value == "3")
      put(row.values, "dimension", std::int64_t{3});
  put(row.values, "delta", task.delta);
  put(row.values, grid.composition_key == "xs" ? "xs_requested" : "fn", task.composition);
  put(row.values, "N", static_cast<std::int64_t>(grid.n));
  put(row.values, "seed", std::uint64_t{task.seed});
  put(row.values, "transitions", std::int64_t{0});
  return row;
}

void write_table(hdf5::Group& group, const std::vector<TableRow>& rows) {
  const int dimension = table_dimension(rows);
  const DimensionWords& words = dimension_words(dimension);
  std::string order;
  for (const Column& col : table_columns(dimension)) {
    const std::string name = col.name;
    const SummaryKeyDoc described = col.units
                                        ? SummaryKeyDoc{col.units, in_words(col.description, words)}
                                        : summary_key_doc(name, dimension);
    const hdf5::Doc doc = described.doc();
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
  // Every column a table of any dimension may hold; a 2D table has no `dimension`.
  for (const Column& col : table_columns(max_dimension)) {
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
