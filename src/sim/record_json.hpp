#pragma once
// A record's JSON from its field table (src/core/field_table.hpp): every field under its
// table name, an empty optional as null, a RunStatus by its name. A failed run (status != ok)
// reports no saving over time-triggered control and no "constraints held" verdict (null; a
// violation seen before the stop stays false); failure-only fields appear only then, and an
// opt-in's count (nonzero_only) only where it is not 0.
#include <optional>
#include <type_traits>
#include <variant>

#include <nlohmann/json.hpp>

#include "src/sim/summary.hpp"

namespace ftaudit::sim::detail {

inline nlohmann::json field_json(const RunStatus& x) {
  return to_string(x);
}
inline nlohmann::json field_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}
template <class T>
nlohmann::json field_json(const T& x) {
  return x;
}

/// R: a record with status, saving_percent and constraints_ok; Fields: its table (rows with
/// .info, .member (a variant of member pointers) and .failure_only).
template <class R, class Fields>
nlohmann::json record_json(const R& rec, const Fields& fields) {
  nlohmann::json j;
  for (const auto& f : fields) {
    if (f.failure_only && rec.status == RunStatus::ok) continue;
    std::visit(
        [&](auto member) {
          const auto& v = rec.*member;
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, long>)
            if (f.nonzero_only && v == 0) return;
          j[f.info.name] = field_json(v);
        },
        f.member);
  }
  if (rec.status != RunStatus::ok) {
    j["saving_percent"] = nullptr;
    if (rec.constraints_ok) j["constraints_ok"] = nullptr;
  }
  return j;
}

}  // namespace ftaudit::sim::detail
