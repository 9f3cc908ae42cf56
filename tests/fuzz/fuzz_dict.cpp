// Writes the libFuzzer dictionary of the front door to stdout (scripts/fuzz.sh passes it to
// every target with -dict=): each scenario key ("control.v"), its TOML table header and leaf
// ("[control]", "v"), the current defaults as text, the words of each key's help (choices such
// as "fixed", "sampled") and the separators of the other formats. Generated from key_help(),
// so it follows the keys without editing.
#include <cctype>
#include <iostream>
#include <set>
#include <string>

#include "src/scenario/scenario.hpp"

namespace {
void token(std::set<std::string>& out, const std::string& t) {
  if (t.empty() || t.size() > 64) return;
  std::string q = "\"";
  for (char c : t) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  out.insert(q + "\"");
}
}  // namespace

int main() {
  using namespace ftaudit::sim;
  std::set<std::string> out;
  for (const auto& [key, help] : key_help()) {
    token(out, key);
    token(out, key + "=");
    const auto dot = key.find('.');
    if (dot != std::string::npos) {
      token(out, "[" + key.substr(0, dot) + "]");
      token(out, key.substr(dot + 1) + " = ");
    }
    std::string word;
    for (char c : help + " ") {
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') {
        word += c;
      } else {
        if (word.size() >= 3) token(out, word);
        word.clear();
      }
    }
  }
  for (auto ex : {Example::numerical, Example::robot_arm, Example::chain, Example::motor_arm})
    for (const auto& kv : key_values(default_scenario(ex))) token(out, kv.second);
  for (const char* t : {"index",
                        "status",
                        "set:",
                        "coord:",
                        ",",
                        "=",
                        ":",
                        "[",
                        "]",
                        "off",
                        "inf",
                        "-inf",
                        "nan",
                        "true",
                        "false",
                        "e1",
                        "e2",
                        "ok",
                        "bounds.young_eps",
                        "bounds.barrier_frac",
                        "lemma1.gamma1",
                        "lemma1.gamma2",
                        "lemma1.alpha",
                        "lemma1.beta",
                        "lemma1.vartheta",
                        "robot-arm",
                        "numerical"})
    token(out, t);
  for (const auto& t : out) std::cout << t << "\n";
  return 0;
}
