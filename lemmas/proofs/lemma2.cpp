// Lemma 2 (weighted Young inequality); see lemmas/proofs/lemma2.hpp.
#include "lemmas/proofs/lemma2.hpp"

#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::proofs {
namespace {

const Interval kOne(1.0);

/// The statement's slack RHS - LHS in the variables (x, y, q, a), x, y >= 0,
/// with weight w on the first term and exponent e of the second term.
enum class Variant { as_stated, half_weight, exponent_a };

Interval slack(const Box& b, Variant v) {
  const Interval& x = b[0];
  const Interval& y = b[1];
  const Interval& q = b[2];
  const Interval& a = b[3];
  const Interval bb = a / (a - kOne);  // conjugate exponent
  const Interval e = v == Variant::exponent_a ? a : bb;
  Interval first = ia::pow(q, a) / a * ia::pow(x, a);
  if (v == Variant::half_weight) first = first / Interval(2.0);
  const Interval second = ia::pow(y, e) / (e * ia::pow(q, e));
  return first + second - x * y;
}

EntrySpec twin(const std::string& id, const std::string& statement, Variant v, Interval a_range) {
  EntrySpec s;
  s.id = id;
  s.twin_of = "lemma2";
  s.expected = Status::refuted;
  s.statement = statement;
  s.domain = "x, y in [0, 2], q in [0.5, 2], a in " + ia::to_string(a_range) + ", b = a/(a-1)";
  s.reduction = "none: searched directly in the statement's variables";
  prover::Claim c;
  c.name = "RHS - x y >= 0";
  c.variables = {"x", "y", "q", "a"};
  c.domain = {Interval(0.0, 2.0), Interval(0.0, 2.0), Interval(0.5, 2.0), a_range};
  c.value = [v](const Box& b) { return slack(b, v); };
  s.parts.push_back({"statement's variables", c});
  s.witness_in_statement = [](std::size_t, const Box& w) { return prover::box_json(w, {"x", "y", "q", "a"}); };
  return s;
}

}  // namespace

std::vector<EntrySpec> lemma2_entries() {
  std::vector<EntrySpec> out;
  {
    EntrySpec s;
    s.id = "lemma2";
    s.statement = "x y <= (q^a/a)|x|^a + |y|^b/(b q^b)";
    s.domain = "x, y in R, q > 0, a > 1, 1/a + 1/b = 1";
    s.reduction =
        "|xy| <= |x||y|; X = q|x|, Y = |y|/q; u = X^a, v = Y^b, theta = 1/a; homogeneity "
        "r = u/v; r > 1 by symmetry (r -> 1/r, theta -> 1 - theta): "
        "H(r, theta) = theta(r-1) + 1 - r^theta >= 0 on [0,1]^2";
    prover::Claim c;
    c.name = "theta (r - 1) + (1 - r^theta) >= 0";
    c.variables = {"r", "theta"};
    c.domain = {Interval(0.0, 1.0), Interval(0.0, 1.0)};
    c.value = [](const Box& b) {
      const Interval& r = b[0];
      const Interval& t = b[1];
      return t * (r - kOne) + (kOne - ia::pow(r, t));
    };
    c.gradient = [](const Box& b) {
      const Interval& r = b[0];
      const Interval& t = b[1];
      const Interval dr = or_whole([&] { return t * (kOne - ia::pow(r, t - kOne)); });
      const Interval dt = or_whole([&] { return (r - kOne) - ia::pow(r, t) * ia::log(r); });
      return std::vector<Interval>{dr, dt};
    };
    s.parts.push_back({"weighted AM-GM on the unit square", c});
    out.push_back(std::move(s));
  }
  out.push_back(twin("lemma2_twin_half_weight", "x y <= (q^a/(2a))|x|^a + |y|^b/(b q^b)", Variant::half_weight,
                     Interval(1.5, 3.0)));
  out.push_back(
      twin("lemma2_twin_exponent_a", "x y <= (q^a/a)|x|^a + |y|^a/(a q^a)", Variant::exponent_a, Interval(2.5, 4.0)));
  return out;
}

}  // namespace ftaudit::lemmas::proofs
