// Lemma 3 (power sums); see lemmas/proofs/lemma3.hpp.
#include "lemmas/proofs/lemma3.hpp"

#include <limits>
#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::proofs {
namespace {

const Interval kOne(1.0);

prover::Claim bernoulli_part(Interval t_range) {
  prover::Claim c;
  c.name = "t^s - 1 - s (t - 1) >= 0";
  c.variables = {"t", "sigma2"};
  c.domain = {t_range, Interval(1.0, kLemma3SigmaMax)};
  c.value = [](const Box& b) {
    const Interval& t = b[0];
    const Interval& s = b[1];
    return ia::pow(t, s) - kOne - s * (t - kOne);
  };
  c.gradient = [](const Box& b) {
    const Interval& t = b[0];
    const Interval& s = b[1];
    const Interval dt = or_whole([&] { return s * (ia::pow(t, s - kOne) - kOne); });
    const Interval ds = or_whole([&] { return ia::pow(t, s) * ia::log(t) - (t - kOne); });
    return std::vector<Interval>{dt, ds};
  };
  return c;
}

/// sum_i xi_i^s - k (sum xi)^s for the twins, k = n^(s-1) or the reversed (i).
enum class Variant { n_pow_sigma_minus_1, concave_reversed };

Interval twin_slack(const Box& b, Variant v) {
  const std::size_t n = b.size() - 1;
  const Interval& s = b[n];
  Interval sum_pow(0.0), sum(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    sum_pow += ia::pow(b[i], s);
    sum += b[i];
  }
  const Interval nn(static_cast<double>(n));
  if (v == Variant::n_pow_sigma_minus_1) return sum_pow - ia::pow(nn, s - kOne) * ia::pow(sum, s);
  return ia::pow(sum, s) - sum_pow;  // claims sum xi^s <= (sum xi)^s
}

EntrySpec twin(const std::string& id, const std::string& statement, Variant v, std::size_t n, Interval s_range) {
  EntrySpec e;
  e.id = id;
  e.twin_of = "lemma3";
  e.expected = Status::refuted;
  e.statement = statement;
  e.domain = "n = " + std::to_string(n) + ", xi_i in [0, 1], sigma in " + ia::to_string(s_range);
  e.reduction = "none: searched directly in the statement's variables";
  prover::Claim c;
  c.name = v == Variant::n_pow_sigma_minus_1 ? "sum xi^s - n^(s-1)(sum xi)^s >= 0" : "(sum xi)^s - sum xi^s >= 0";
  for (std::size_t i = 0; i < n; ++i) {
    c.variables.push_back("xi" + std::to_string(i + 1));
    c.domain.push_back(Interval(0.0, 1.0));
  }
  c.variables.push_back("sigma");
  c.domain.push_back(s_range);
  c.value = [v](const Box& b) { return twin_slack(b, v); };
  const std::vector<std::string> vars = c.variables;
  e.parts.push_back({"statement's variables", c});
  e.witness_in_statement = [vars](std::size_t, const Box& w) { return prover::box_json(w, vars); };
  return e;
}

}  // namespace

std::vector<EntrySpec> lemma3_entries() {
  std::vector<EntrySpec> out;
  {
    EntrySpec s;
    s.id = "lemma3";
    s.statement =
        "(i) sum xi_i^s1 >= (sum xi_i)^s1 for 0 < s1 < 1; "
        "(ii) sum xi_i^s2 >= n^(1-s2) (sum xi_i)^s2 for s2 > 1";
    s.domain = "every n >= 1, xi_i >= 0; (i) s1 in (0, 1); (ii) s2 in (1, 1e6]";
    s.reduction =
        "homogeneity (sum xi = 1 or mean = 1); (i) xi^s1 >= xi on [0,1]; (ii) tangent line of "
        "t^s2 at the mean (Bernoulli): t^s - 1 - s(t-1) >= 0";
    prover::Claim c1;
    c1.name = "xi^s (1 - xi^(1-s)) >= 0";
    c1.variables = {"xi", "sigma1"};
    c1.domain = {Interval(0.0, 1.0), Interval(0.0, 1.0)};
    c1.value = [](const Box& b) { return ia::pow(b[0], b[1]) * (kOne - ia::pow(b[0], kOne - b[1])); };
    s.parts.push_back({"(i) xi^s1 >= xi on [0, 1]", c1});
    s.parts.push_back({"(ii) Bernoulli, t in [0, 1]", bernoulli_part(Interval(0.0, 1.0))});
    s.parts.push_back(
        {"(ii) Bernoulli, t in [1, inf]", bernoulli_part(Interval(1.0, std::numeric_limits<double>::infinity()))});
    out.push_back(std::move(s));
  }
  out.push_back(twin("lemma3_twin_n_pow_sigma_minus_1", "sum xi_i^s2 >= n^(s2-1) (sum xi_i)^s2 for s2 > 1",
                     Variant::n_pow_sigma_minus_1, 3, Interval(1.5, 3.0)));
  out.push_back(twin("lemma3_twin_concave_reversed", "sum xi_i^s1 <= (sum xi_i)^s1 for 0 < s1 < 1",
                     Variant::concave_reversed, 2, Interval(0.25, 0.75)));
  return out;
}

}  // namespace ftaudit::lemmas::proofs
