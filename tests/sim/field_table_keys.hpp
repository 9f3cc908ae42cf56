#pragma once
// The keys of a JSON object and the names of a record's field table (with or without its
// failure-only fields; without an opt-in's counts, which a record of zeros omits), for the
// tests of the records' JSON writers.
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace ftaudit::sim::testing {

inline std::set<std::string> keys_of(const nlohmann::json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

template <class Fields>
std::set<std::string> table_names(const Fields& fields, bool with_failure_fields) {
  std::set<std::string> k;
  for (const auto& f : fields)
    if ((with_failure_fields || !f.failure_only) && !f.nonzero_only) k.insert(f.info.name);
  return k;
}

}  // namespace ftaudit::sim::testing
