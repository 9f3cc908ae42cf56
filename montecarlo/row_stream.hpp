#pragma once
// The rows of a running sweep on disk: DIR/samples.partial.csv, appended in index order as
// the rows complete (montecarlo/pool.hpp's parallel_stream), so memory does not grow with n
// and a killed sweep loses at most the rows still in the writer's buffer.
//
// Which rows a resume trusts (read_trusted_rows): the header must be exactly the one
// write_csv writes for the sweep's columns; then every line that ends with '\n' must parse as
// a row (parse_csv_row), pass the row check (status and metric domains) and carry the next
// index of the slice (begin, begin + 1, ...). A last line without '\n' was torn by the kill
// (the file is cut back to the end of the previous line); any other defect is refused
// (InvalidParameter naming file:line and the field), never silently skipped.
#include <cstdint>
#include <fstream>
#include <string>

#include "montecarlo/table.hpp"

namespace ftaudit::montecarlo {

struct TrustedRows {
  std::uint64_t rows = 0;   ///< complete rows with the index sequence intact
  std::uint64_t bytes = 0;  ///< length of the header and those rows
  bool torn = false;        ///< a partial last line was found (and is discarded)
};

/// Reads path's trusted prefix (see above) for a slice starting at `begin` of at most
/// `max_rows` rows; on_row gets each trusted row in order (it may be empty).
TrustedRows read_trusted_rows(const std::string& path, const SweepTable& header, std::uint64_t begin,
                              std::uint64_t max_rows, const RowCheck& check, const RowSink& on_row);

/// Appends rows to a partial file: a buffered stream flushed to the kernel at least every
/// flush_rows rows or 64 KiB (a kill loses at most those), and by flush().
class RowFile {
 public:
  /// A new file holding the header (fresh), or an existing one cut to keep_bytes and
  /// appended to (resume).
  RowFile(std::string path, const SweepTable& header, bool fresh, std::uint64_t keep_bytes = 0);
  void append(const SampleRecord& r);
  void flush();
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::string buf_;
  std::uint64_t pending_ = 0;
};

}  // namespace ftaudit::montecarlo
