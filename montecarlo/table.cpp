#include "montecarlo/table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/csv.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/text.hpp"

namespace ftaudit::montecarlo {

int SweepTable::metric_column(const std::string& name) const {
  for (std::size_t k = 0; k < metric_names.size(); ++k)
    if (metric_names[k] == name) return static_cast<int>(k);
  return -1;
}

double SweepTable::metric(const SampleRecord& r, const std::string& name) const {
  const int c = metric_column(name);
  return c < 0 ? std::nan("") : r.metrics[static_cast<std::size_t>(c)];
}

std::vector<std::string> SweepTable::margin_metrics() const {
  std::vector<std::string> names;
  for (int i = 1; i <= 2 || metric_column("margin_e" + std::to_string(i)) >= 0; ++i)
    names.push_back("margin_e" + std::to_string(i));
  return names;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_17g(v);
}

double parse_number(const std::string& text, const std::string& field) {
  if (text.empty()) return std::nan("");
  if (text == "inf") return HUGE_VAL;
  if (text == "-inf") return -HUGE_VAL;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
    throw InvalidParameter(field, text, "a number printed with %.17g, inf, -inf or empty");
  return v;
}

void write_csv_header(std::ostream& os, const SweepTable& t) {
  os << "index";
  for (const auto& k : t.set_keys) os << ",set:" << k;
  for (const auto& k : t.coord_names) os << ",coord:" << k;
  for (const auto& k : t.metric_names) os << ',' << k;
  os << ",status\n";
}

void write_csv_row(std::ostream& os, const SampleRecord& r) {
  os << r.index;
  for (double v : r.set) os << ',' << format_number(v);
  for (double v : r.coords) os << ',' << format_number(v);
  for (double v : r.metrics) os << ',' << format_number(v);
  os << ',' << r.status << '\n';
}

void write_csv(std::ostream& os, const SweepTable& t) {
  write_csv_header(os, t);
  for (const auto& r : t.rows) write_csv_row(os, r);
}

SampleRecord parse_csv_row(const std::string& line, const SweepTable& header, const std::string& where) {
  const auto f = split_csv_line(line);
  const std::size_t want = 2 + header.set_keys.size() + header.coord_names.size() + header.metric_names.size();
  if (f.size() != want) throw InvalidParameter(where, std::to_string(f.size()) + " fields", std::to_string(want));
  SampleRecord r;
  char* end = nullptr;
  r.index = std::strtoull(f[0].c_str(), &end, 10);
  if (f[0].empty() || *end != '\0' || f[0][0] == '-' || f[0][0] == '+' || f[0][0] == ' ')
    throw InvalidParameter(where + " index", f[0], "a non-negative integer");
  std::size_t k = 1;
  for (std::size_t j = 0; j < header.set_keys.size(); ++j) r.set.push_back(parse_number(f[k++], where));
  for (std::size_t j = 0; j < header.coord_names.size(); ++j) r.coords.push_back(parse_number(f[k++], where));
  for (std::size_t j = 0; j < header.metric_names.size(); ++j) r.metrics.push_back(parse_number(f[k++], where));
  r.status = f[k];
  return r;
}

SweepTable read_csv_header(const std::string& line, const std::string& source) {
  SweepTable t;
  const auto head = split_csv_line(line);
  if (head.size() < 2 || head.front() != "index" || head.back() != "status")
    throw InvalidParameter(source + ":1", line, "header index,...,status");
  for (std::size_t k = 1; k + 1 < head.size(); ++k) {
    const auto& h = head[k];
    if (h.rfind("set:", 0) == 0) {
      if (!t.coord_names.empty() || !t.metric_names.empty())
        throw InvalidParameter(source + ":1", h, "set: columns first");
      t.set_keys.push_back(h.substr(4));
    } else if (h.rfind("coord:", 0) == 0) {
      if (!t.metric_names.empty()) throw InvalidParameter(source + ":1", h, "coord: columns before metrics");
      t.coord_names.push_back(h.substr(6));
    } else {
      t.metric_names.push_back(h);
    }
  }
  return t;
}

SweepTable stream_csv(std::istream& is, const std::string& source, const RowCheck& check, const RowSink& sink) {
  std::string line;
  if (!std::getline(is, line)) throw InvalidParameter(source, "(empty)", "a samples.csv with a header");
  const SweepTable t = read_csv_header(line, source);
  std::size_t lineno = 1;
  bool any = false;
  std::uint64_t last = 0;
  while (std::getline(is, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(lineno);
    SampleRecord r = parse_csv_row(line, t, where);
    if (any && r.index <= last)
      throw InvalidParameter(where + " index", std::to_string(r.index), "strictly increasing indices");
    if (check) check(t, r, where);
    any = true;
    last = r.index;
    if (sink) sink(std::move(r));
  }
  return t;
}

SweepTable read_csv(std::istream& is, const std::string& source, const RowCheck& check) {
  std::vector<SampleRecord> rows;
  SweepTable t = stream_csv(is, source, check, [&rows](SampleRecord&& r) { rows.push_back(std::move(r)); });
  t.rows = std::move(rows);
  return t;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidParameter("file", path, "a readable file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, text);
}

}  // namespace ftaudit::montecarlo
