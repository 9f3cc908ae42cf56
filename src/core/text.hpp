#pragma once
// Text helpers shared by every layer: trimming, KEY=VALUE splitting, lossless doubles and
// strict number parsing.
#include <charconv>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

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

/// The whole of t as a double (strtod syntax), or false.
inline bool parse_double(const std::string& t, double& out) {
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

/// The whole of t as a decimal long, or false.
inline bool parse_long(const std::string& t, long& out) {
  const char* b = t.data();
  const char* e = b + t.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && !t.empty();
}

}  // namespace ftaudit
