// to_json(Scenario): every key with its typed value (the "parameters" of a summary).
#include "src/scenario/keys.hpp"

#include <nlohmann/json.hpp>

namespace ftaudit::sim {

using namespace detail;

nlohmann::json to_json(const Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  Scenario c = s;
  for (const auto& k : keys()) {
    if (!key_applies(k, s)) continue;
    switch (k.kind) {
      case Kind::real:
        j[k.name] = k.real(c);
        break;
      case Kind::integer:
        j[k.name] = k.integer ? static_cast<long>(k.integer(c)) : k.longint(c);
        break;
      case Kind::boolean:
        j[k.name] = k.boolean(c);
        break;
      case Kind::choice:
        j[k.name] = k.get_choice(c);
        break;
    }
  }
  return j;
}

}  // namespace ftaudit::sim
