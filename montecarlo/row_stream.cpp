#include "montecarlo/row_stream.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

namespace {
constexpr std::size_t kFlushBytes = 1 << 16;
constexpr std::uint64_t kFlushRows = 64;

std::string header_line(const SweepTable& header) {
  std::ostringstream os;
  write_csv_header(os, header);
  return os.str();
}
}  // namespace

TrustedRows read_trusted_rows(const std::string& path, const SweepTable& header, std::uint64_t begin,
                              std::uint64_t max_rows, const RowCheck& check, const RowSink& on_row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidParameter(path, "missing", "the rows of the interrupted sweep");
  const std::string want = header_line(header);
  std::string line;
  TrustedRows t;
  const bool got = static_cast<bool>(std::getline(in, line));
  if (!got || (in.eof() && want.compare(0, line.size(), line) == 0)) {
    t.torn = got;  // killed before the header was out: no rows (the header is rewritten)
    return t;
  }
  if (in.eof() || line + "\n" != want)
    throw InvalidParameter(path + ":1", line.substr(0, 200), "the header " + want.substr(0, want.size() - 1));
  t.bytes = want.size();
  std::uint64_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (in.eof()) {  // no '\n': the last line was torn by the kill
      t.torn = true;
      break;
    }
    const std::string where = path + ":" + std::to_string(lineno);
    SampleRecord r = parse_csv_row(line, header, where);
    const std::uint64_t expect = begin + t.rows;
    if (r.index != expect || t.rows >= max_rows)
      throw InvalidParameter(where + " index", std::to_string(r.index),
                             t.rows >= max_rows ? "no row after the slice's last index " + std::to_string(expect - 1)
                                                : "the next index of the slice, " + std::to_string(expect));
    if (check) check(header, r, where);
    t.bytes += line.size() + 1;
    ++t.rows;
    if (on_row) on_row(std::move(r));
  }
  return t;
}

RowFile::RowFile(std::string path, const SweepTable& header, bool fresh, std::uint64_t keep_bytes)
    : path_(std::move(path)) {
  if (fresh) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
    out_.open(path_, std::ios::binary | std::ios::trunc);
    if (!out_) throw CommandFailed("cannot write " + path_ + ": " + std::strerror(errno));
    out_ << header_line(header);
    out_.flush();
  } else {
    std::error_code ec;
    std::filesystem::resize_file(path_, keep_bytes, ec);  // drop a torn last line
    if (ec) throw CommandFailed("cannot truncate " + path_ + ": " + ec.message());
    out_.open(path_, std::ios::binary | std::ios::app);
    if (!out_) throw CommandFailed("cannot append to " + path_ + ": " + std::strerror(errno));
  }
}

void RowFile::append(const SampleRecord& r) {
  std::ostringstream os;
  write_csv_row(os, r);
  buf_ += os.str();
  if (++pending_ >= kFlushRows || buf_.size() >= kFlushBytes) flush();
}

void RowFile::flush() {
  if (!buf_.empty()) out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  out_.flush();
  if (!out_) throw CommandFailed("cannot write " + path_ + ": " + std::strerror(errno));
  buf_.clear();
  pending_ = 0;
}

void RowFile::close() {
  flush();
  out_.close();
}

}  // namespace ftaudit::montecarlo
