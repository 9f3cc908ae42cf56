// Scenarios from and to TOML: tables plant, barrier, control, ..., sim and the top-level
// `example`, every leaf set through set_value(); to_toml() is lossless.
#include <toml++/toml.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/scenario/keys.hpp"

namespace ftaudit::sim {

using namespace detail;

namespace {
void apply_table(Scenario& s, const toml::table& t, const std::string& prefix, const std::string& origin) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      if (!prefix.empty()) throw InvalidParameter(key, "<table>", "a known key: " + all_key_names());
      apply_table(s, *sub, key, origin);
      continue;
    }
    std::string text;
    if (auto d = node.value_exact<double>())
      text = format_lossless(*d);
    else if (auto i = node.value_exact<int64_t>())
      text = std::to_string(*i);
    else if (auto b = node.value_exact<bool>())
      text = *b ? "true" : "false";
    else if (auto str = node.value_exact<std::string>())
      text = *str;
    else
      throw InvalidParameter(key, "<unsupported TOML value> in " + origin, "number | string | boolean");
    // integer TOML values are accepted for real keys (set_value parses them).
    set_value(s, key, text);
  }
}
}  // namespace

Scenario parse_scenario_toml(std::string_view text, Scenario base, const std::string& origin,
                             const std::string& field) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << e.description() << " at line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InvalidParameter(field, origin, "a valid TOML file (" + os.str() + ")");
  }
  apply_table(base, tbl, "", origin);
  return base;
}

Scenario load_scenario_toml(const std::filesystem::path& file, Scenario base, const std::string& field) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InvalidParameter(field, file.string(), "a readable TOML file, not a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidParameter(field, file.string(), "a readable TOML file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario_toml(ss.str(), std::move(base), file.string(), field);
}

std::string to_toml(const Scenario& s) {
  std::ostringstream os;
  std::string section;
  const auto kvs = key_values(s);
  for (const auto& [key, val] : kvs) {
    const Key* k = find_key(key);
    const auto dot = key.find('.');
    const std::string sec = dot == std::string::npos ? "" : key.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
    if (sec != section) {
      os << "\n[" << sec << "]\n";
      section = sec;
    }
    os << leaf << " = ";
    if (k->kind == Kind::choice)
      os << '"' << val << '"';
    else if (k->kind == Kind::real && val.find_first_of(".eEn") == std::string::npos)
      os << val << ".0";
    else
      os << val;
    os << '\n';
  }
  return os.str();
}

}  // namespace ftaudit::sim
