#pragma once
// Text helpers shared by every layer: trimming, KEY=VALUE splitting, lossless doubles and
// strict number parsing.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ftaudit {

/// x without leading and trailing white space (std::isspace).
inline std::string trim(std::string_view x) {
  std::size_t a = 0, b = x.size();
  while (a < b && std::isspace(static_cast<unsigned char>(x[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(x[b - 1]))) --b;
  return std::string(x.substr(a, b - a));
}

/// "KEY=VALUE" split at the first '=' (KEY non-empty), or nothing.
inline std::optional<std::pair<std::string, std::string>> split_key_value(std::string_view kv) {
  const auto eq = kv.find('=');
  if (eq == std::string_view::npos || eq == 0) return std::nullopt;
  return std::pair{std::string(kv.substr(0, eq)), std::string(kv.substr(eq + 1))};
}

/// The shortest of %.15g, %.16g, %.17g that reads back to the same double (lossless).
inline std::string format_lossless(double x) {
  char buf[40];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

/// %.17g (always 17 significant digits: the sweep tables' fixed format).
inline std::string format_17g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// The whole of t as a decimal double (strtod syntax without hex, leading blanks, or an
/// underflow of a non-zero number to 0 or a subnormal), or false. inf and nan parse; callers
/// that need a finite number check std::isfinite.
inline bool parse_double(const std::string& t, double& out) {
  if (t.empty() || std::isspace(static_cast<unsigned char>(t.front()))) return false;
  if (t.find_first_of("xXpP") != std::string::npos) return false;  // hexadecimal floats
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  if (errno == ERANGE && std::fabs(out) < 2.2250738585072014e-308) return false;  // underflow
  return end == t.c_str() + t.size();
}

/// The whole of t as a decimal unsigned 64-bit integer (digits only: no sign, no blanks, no
/// overflow), or false.
inline bool parse_u64(const std::string& t, std::uint64_t& out) {
  if (t.empty() || t.size() > 20) return false;
  for (char c : t)
    if (c < '0' || c > '9') return false;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size();
}

/// x as one word of a POSIX shell command line: unchanged if every character is one of
/// A-Z a-z 0-9 _ @ % + = : , . / -, else in single quotes (each ' written '\''), so that a
/// printed command (a replay) can be pasted whatever the directory's name.
inline std::string shell_word(std::string_view x) {
  const bool plain = !x.empty() && std::all_of(x.begin(), x.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_@%+=:,./-").find(c) != std::string_view::npos;
  });
  if (plain) return std::string(x);
  std::string out = "'";
  for (const char c : x) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// argv as one POSIX shell command line: each word through shell_word, joined by spaces, so
/// that every printed command (a replay, a reproduce line, a resume) runs as printed.
inline std::string shell_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& w : argv) {
    if (!out.empty()) out += ' ';
    out += shell_word(w);
  }
  return out;
}

/// Levenshtein distance (insertions, deletions, substitutions) between a and b.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The whole of t as a decimal long, or false.
inline bool parse_long(const std::string& t, long& out) {
  const char* b = t.data();
  const char* e = b + t.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && !t.empty();
}

}  // namespace ftaudit
