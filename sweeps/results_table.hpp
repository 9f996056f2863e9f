#pragma once

#include "backbone/run_result.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_record.hpp"
#include "sweeps/grid.hpp"

#include <string>
#include <vector>

namespace bijam {

// One row of a sweep's table: the task, how it ended, and the run's summary
// (run_summary's keys plus N_S/N_L and n_S2 - n_S1).
struct TableRow {
  std::size_t task = 0;
  std::string status; // "ok", "unconverged" or "failed"
  std::string error;  // why a failed task failed
  Summary values;

  const SummaryValue* find(const std::string& key) const;
  // The value as a number, or NaN when absent or not numeric.
  double number(const std::string& key) const;
  std::string text(const std::string& key) const;
  // An unsigned value (a seed) exactly; 0 when absent.
  std::uint64_t unsigned_number(const std::string& key) const;
};

TableRow row_from_result(const Task& task, const RunResult& result);
TableRow row_from_failure(const Task& task, const Grid& grid, const std::string& error);

// The table's columns in order, each with how it is stored.
enum class ColumnKind { Int, UInt, Double, Text }; // UInt: seeds, all 64 bits
struct Column {
  const char* name;
  ColumnKind kind;
  // The dataset's `units` and `description` (a wording of io/dimension_words.hpp); null for
  // a summary key, which takes summary_key_doc's.
  const char* units = nullptr;
  const char* description = nullptr;
};
// A table of spheres has a `dimension` column (3) after `minimiser`; one of disks has none, its
// columns those of the tables before 3D. Throws InputError for a dimension other than 2 or 3.
const std::vector<Column>& table_columns(int dimension = 2);

// The dimension of a table's runs: 3 where a row says so (its `dimension` value), else 2.
int table_dimension(const std::vector<TableRow>& rows);

// Column datasets under `group` (one per column, rows in task order). Absent
// numbers are stored as NaN, the missing-value marker h5py and pandas expect. The columns
// and their `units` and `description` are those of the rows' dimension (table_dimension).
void write_table(hdf5::Group& group, const std::vector<TableRow>& rows);
std::vector<TableRow> read_table(const hdf5::Group& group);

} // namespace bijam
