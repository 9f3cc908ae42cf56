#pragma once
// Splitting one line of the CSV files ftaudit writes (samples.csv, events.csv):
// fields separated by ',', no quoting (ftaudit never writes commas inside a
// field), '\r' and '\n' dropped. One splitter for every reader (simulate
// --replay in src/cli, the sweep table reader in montecarlo/).
#include <string>
#include <vector>

namespace ftaudit {

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r' && c != '\n') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace ftaudit
