#pragma once
// The per-sample result table of a sweep and its CSV form.
//
// Columns: `index`, then `set:<key>` (the sample's scenario overrides, e.g.
// `set:init.x1`: what `ftaudit simulate --replay DIR:INDEX` applies to
// DIR/scenario.toml), then `coord:<name>` (the sampled coordinates, e.g. e1(0),
// e2(0)), then the metrics, then `status`. Every number is printed with
// "%.17g", which round-trips IEEE doubles exactly, so a table read back from CSV
// gives bit-identical numbers (this is what makes `merge` equal a single run).
// Non-finite values are written `inf` / `-inf`; an undefined metric (for
// example the minimum inter-event time of a run with fewer than two events) is
// NaN in memory and an empty field in the CSV; it is never a silent number.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace ftaudit::montecarlo {

struct SampleRecord {
  std::uint64_t index = 0;
  std::vector<double> set;      ///< one per SweepTable::set_keys
  std::vector<double> coords;   ///< one per SweepTable::coord_names
  std::vector<double> metrics;  ///< one per SweepTable::metric_names
  std::string status;           ///< ok | solver_failure | non_finite | zeno_guard | ...
};

struct SweepTable {
  std::vector<std::string> set_keys;
  std::vector<std::string> coord_names;
  std::vector<std::string> metric_names;
  std::vector<SampleRecord> rows;  ///< in increasing index order

  /// Column of a metric, or -1.
  int metric_column(const std::string& name) const;
  /// The metric of a row by name (NaN if the column does not exist).
  double metric(const SampleRecord& r, const std::string& name) const;
  /// The barrier margins' metric names: margin_e1, margin_e2, then margin_e3 .. margin_en as far
  /// as the table has them (the models of order n).
  std::vector<std::string> margin_metrics() const;
};

/// "%.17g", "inf", "-inf"; NaN -> "" (undefined).
std::string format_number(double v);
/// Inverse of format_number; throws InvalidParameter(field, text, ...) on junk.
double parse_number(const std::string& text, const std::string& field);

void write_csv(std::ostream& os, const SweepTable& t);
/// The header line and one row line of write_csv (each ends with '\n').
void write_csv_header(std::ostream& os, const SweepTable& t);
void write_csv_row(std::ostream& os, const SampleRecord& r);

/// Receives the rows of a sweep in index order, one at a time.
using RowSink = std::function<void(SampleRecord&&)>;

/// Checks one row's values (status, metric domains); throws InvalidParameter naming `where`
/// (file:line) and the field.
using RowCheck = std::function<void(const SweepTable& header, const SampleRecord& r, const std::string& where)>;

/// Reads a table written by write_csv; throws InvalidParameter on malformed input, and on a
/// row check refuses (with check).
SweepTable read_csv(std::istream& is, const std::string& source, const RowCheck& check = {});
/// The same one row at a time: each row (indices strictly increasing, checked) goes to sink;
/// returns the header's columns (rows empty). Memory does not grow with the table.
SweepTable stream_csv(std::istream& is, const std::string& source, const RowCheck& check, const RowSink& sink);
/// The columns of a header line (rows empty); InvalidParameter naming source:1 otherwise.
SweepTable read_csv_header(const std::string& line, const std::string& source);
/// One row line (without '\n') under header; InvalidParameter naming where otherwise.
SampleRecord parse_csv_row(const std::string& line, const SweepTable& header, const std::string& where);

std::string read_text_file(const std::string& path);
/// Writes through a unique temporary and an atomic rename (src/core/out_dir.hpp).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace ftaudit::montecarlo
