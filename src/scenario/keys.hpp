#pragma once
// The table of dotted scenario keys (internal to src/scenario/): one entry per key with its
// kind, help text and member access. set_value(), key_values(), to_toml() and to_json()
// all read it, so a key exists in every format or in none.
#include <string>
#include <vector>

#include "src/scenario/scenario.hpp"

namespace ftaudit::sim::detail {

enum class Kind { real, integer, boolean, choice };

struct Key {
  const char* name;
  Kind kind;
  const char* help;
  double& (*real)(Scenario&) = nullptr;
  int& (*integer)(Scenario&) = nullptr;
  long& (*longint)(Scenario&) = nullptr;
  bool& (*boolean)(Scenario&) = nullptr;
  // choice: get/set through strings
  std::string (*get_choice)(const Scenario&) = nullptr;
  bool (*set_choice)(Scenario&, std::string_view) = nullptr;
  const char* choices = "";
  // A baseline's own key (rbfnn.*, fteso.*): read and written (to_json, to_toml,
  // key_values) only when control.design is that design; settable always.
  int only_design = -1;
  // An order-n example's key (control.sig_eps): read and written only for those examples.
  bool only_order_n = false;
  // An opt-in key (sim.event_checks): written only when it is set away from its default 0,
  // so the runs that do not use it keep their files.
  bool only_nonzero = false;
};

/// false for a baseline's key when control.design is another design.
bool key_applies(const Key& k, const Scenario& s);
/// The value of key k in s as text (%.17g for reals), whether or not it applies.
std::string key_text(const Key& k, const Scenario& s);

const std::vector<Key>& keys();
const Key* find_key(std::string_view name);
/// "example, plant.J, ..." for error messages.
std::string all_key_names();
/// "unknown key NAME; did you mean KEY? (known keys: ...)" (nearest key by last part, then edit distance).
std::string unknown_key_hint(const std::string& name);

}  // namespace ftaudit::sim::detail
