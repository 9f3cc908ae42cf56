// Lemma 4 (logarithm bound); see lemmas/proofs/lemma4.hpp.
#include "lemmas/proofs/lemma4.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::proofs {
namespace {

const Interval kOne(1.0);
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Variant { reversed, no_denominator };

EntrySpec twin(const std::string& id, const std::string& statement, Variant v, int m) {
  EntrySpec e;
  e.id = id;
  e.twin_of = "lemma4";
  e.expected = Status::refuted;
  e.statement = statement;
  e.domain = "eta in [-0.99, 0.99], m = " + std::to_string(m);
  e.reduction = "none: searched directly in the statement's variables";
  prover::Claim c;
  c.variables = {"eta"};
  c.domain = {Interval(-0.99, 0.99)};
  c.name = v == Variant::reversed ? "log(1/(1-s)) - s/(1-s) >= 0, s = eta^(2m)" : "s - log(1/(1-s)) >= 0, s = eta^(2m)";
  c.value = [v, m](const Box& b) {
    const Interval s = ia::powi(b[0], 2 * m);
    const Interval lhs = ia::log(kOne / (kOne - s));
    if (v == Variant::reversed) return lhs - s / (kOne - s);
    return s - lhs;
  };
  e.parts.push_back({"statement's variables", c});
  e.witness_in_statement = [m](std::size_t, const Box& w) {
    nlohmann::json j = prover::box_json(w, {"eta"});
    j["m"] = m;
    return j;
  };
  return e;
}

}  // namespace

std::vector<EntrySpec> lemma4_entries() {
  std::vector<EntrySpec> out;
  {
    EntrySpec s;
    s.id = "lemma4";
    s.statement = "log(1/(1 - eta^(2m))) <= eta^(2m)/(1 - eta^(2m))";
    s.domain = "|eta| < 1, every integer m >= 1";
    s.reduction = "s = eta^(2m) covers [0, 1): F(s) = s/(1-s) + log(1-s) >= 0; s -> 1 via w = s/(1-s)";
    const double s1 = 1.0 - std::ldexp(1.0, -20);  // exact
    prover::Claim c1;
    c1.name = "s/(1-s) + log(1-s) >= 0";
    c1.variables = {"s"};
    c1.domain = {Interval(0.0, s1)};
    c1.value = [](const Box& b) { return b[0] / (kOne - b[0]) + ia::log(kOne - b[0]); };
    c1.gradient = [](const Box& b) {
      return std::vector<Interval>{or_whole([&] { return b[0] / ia::powi(kOne - b[0], 2); })};
    };
    s.parts.push_back({"s in [0, 1 - 2^-20] (equality at s = 0)", c1});
    prover::Claim c2;
    c2.name = "w - log(1 + w) >= 0, w = s/(1-s)";
    c2.variables = {"w"};
    const double w1 = std::ldexp(1.0, 20) - 1.0;  // s1/(1 - s1), exact
    c2.domain = {Interval(w1, kInf)};
    c2.value = [](const Box& b) { return b[0] - ia::log(kOne + b[0]); };
    c2.gradient = [](const Box& b) { return std::vector<Interval>{or_whole([&] { return b[0] / (kOne + b[0]); })}; };
    s.parts.push_back({"s in [1 - 2^-20, 1) (the s -> 1 end)", c2});
    out.push_back(std::move(s));
  }
  out.push_back(twin("lemma4_twin_reversed", "log(1/(1 - eta^(2m))) >= eta^(2m)/(1 - eta^(2m))", Variant::reversed, 2));
  out.push_back(twin("lemma4_twin_no_denominator", "log(1/(1 - eta^(2m))) <= eta^(2m)", Variant::no_denominator, 1));
  return out;
}

}  // namespace ftaudit::lemmas::proofs
