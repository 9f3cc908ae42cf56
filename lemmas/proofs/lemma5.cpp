// Lemma 5 (tanh bound) and its sharp constant; see lemmas/proofs/lemma5.hpp.
#include "lemmas/proofs/lemma5.hpp"

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::proofs {
namespace {

const Interval kOne(1.0);
constexpr double kInf = std::numeric_limits<double>::infinity();

Interval phi(const Interval& u) {
  return u - kOne - ia::exp(-u);
}

/// Claim c - h(x) >= 0 on [0, inf] (upper bound with constant c).
prover::Claim upper_claim(const Interval& c, const std::string& cname) {
  prover::Claim k;
  k.name = cname + " - x (1 - tanh x) >= 0";
  k.variables = {"x"};
  k.domain = {Interval(0.0, kInf)};
  k.value = [c](const Box& b) { return c - lemma5_h(b[0]); };
  k.gradient = [](const Box& b) { return std::vector<Interval>{or_whole([&] { return -lemma5_dh(b[0]); })}; };
  return k;
}

/// Claim h(x) - c >= 0 on [0, inf] (lower bound with constant c).
prover::Claim lower_claim(const Interval& c, const std::string& cname) {
  prover::Claim k;
  k.name = "x (1 - tanh x) - " + cname + " >= 0";
  k.variables = {"x"};
  k.domain = {Interval(0.0, kInf)};
  k.value = [c](const Box& b) { return lemma5_h(b[0]) - c; };
  k.gradient = [](const Box& b) { return std::vector<Interval>{or_whole([&] { return lemma5_dh(b[0]); })}; };
  return k;
}

/// The statement's slack (claimed >= 0) in its own variables (upsilon, tau).
using Slack = std::function<Interval(const Interval& upsilon, const Interval& tau)>;

/// Interval value of |upsilon| - upsilon tanh(upsilon/tau).
Interval middle(const Interval& u, const Interval& t) {
  return boost::numeric::abs(u) - u * ia::tanh(u / t);
}

EntrySpec twin(const std::string& id, const std::string& statement, prover::Claim claim, Slack slack) {
  EntrySpec e;
  e.id = id;
  e.twin_of = "lemma5";
  e.expected = Status::refuted;
  e.statement = statement;
  e.domain = "upsilon in R, tau > 0";
  e.reduction = "x = upsilon/tau (homogeneity), x >= 0 (symmetry); witness mapped back";
  e.parts.push_back({"x in [0, inf]", std::move(claim)});
  // The witness x is mapped to (upsilon, tau) = (x, 1) and (-3x, 3), and the
  // statement itself is evaluated there: the reduction is checked on the witness.
  e.witness_in_statement = [slack](std::size_t, const Box& w) {
    nlohmann::json j = nlohmann::json::array();
    bool confirmed = true;
    for (double tau : {1.0, 3.0}) {
      const Interval t(tau);
      const Interval u = tau == 1.0 ? w[0] : -(w[0] * t);
      const Interval sl = slack(u, t);
      confirmed = confirmed && sl.upper() < 0.0;
      j.push_back(
          {{"upsilon", prover::interval_json(u)}, {"tau", tau}, {"statement_slack", prover::interval_json(sl)}});
    }
    return nlohmann::json{{"points", j}, {"violated_in_statement", confirmed}};
  };
  return e;
}

}  // namespace

Interval lemma5_h(const Interval& x) {
  return x * (kOne - ia::tanh(x));
}

Interval lemma5_dh(const Interval& x) {
  const Interval t = ia::tanh(x);
  return (kOne - t) * (kOne - x * (kOne + t));
}

SharpConstant lemma5_sharp_constant() {
  SharpConstant sc;
  double a = 1.0, b = 2.0;
  sc.certified = phi(Interval(a)).upper() < 0.0 && phi(Interval(b)).lower() > 0.0;
  // phi(a) < 0 < phi(b) certainly; phi is continuous and strictly increasing
  // (phi' = 1 + e^(-u) > 0), so exactly one root lies in [a, b].
  while (sc.certified) {
    const double m = a / 2 + b / 2;
    if (!(m > a && m < b)) break;
    const Interval pm = phi(Interval(m));
    if (pm.upper() < 0.0) {
      a = m;
    } else if (pm.lower() > 0.0) {
      b = m;
    } else {
      break;  // sign not decidable at m: the root is still in [a, b]
    }
    ++sc.bisections;
  }
  sc.u = Interval(a, b);
  sc.maximiser = sc.u / Interval(2.0);
  const Interval v1 = sc.u - kOne;             // c* = u* - 1
  const Interval v2 = lemma5_h(sc.maximiser);  // c* = h(x*)
  const double lo = std::max(v1.lower(), v2.lower());
  const double hi = std::min(v1.upper(), v2.upper());
  if (lo <= hi) {
    sc.value = Interval(lo, hi);
  } else {
    sc.certified = false;  // the two enclosures disagree: report, never guess
    sc.value = Interval(std::min(v1.lower(), v2.lower()), std::max(v1.upper(), v2.upper()));
  }
  return sc;
}

std::vector<EntrySpec> lemma5_entries() {
  std::vector<EntrySpec> out;
  const Interval c = ia::enclose_decimal("0.2785");
  const SharpConstant sc = lemma5_sharp_constant();
  {
    EntrySpec s;
    s.id = "lemma5";
    s.statement = "upsilon tanh(upsilon/tau) >= 0 and 0 <= |upsilon| - upsilon tanh(upsilon/tau) <= 0.2785 tau";
    s.domain = "upsilon in R, tau > 0";
    s.reduction = "x = upsilon/tau (homogeneity), x >= 0 (g even): 0 <= x(1 - tanh x) <= 0.2785 on [0, inf]";
    prover::Claim nonneg;
    nonneg.name = "x tanh x >= 0";
    nonneg.variables = {"x"};
    nonneg.domain = {Interval(0.0, kInf)};
    nonneg.value = [](const Box& b) { return b[0] * ia::tanh(b[0]); };
    s.parts.push_back({"upsilon tanh(upsilon/tau) >= 0, x in [0, inf]", nonneg});
    s.parts.push_back({"lower bound, x in [0, inf]", lower_claim(Interval(0.0), "0")});
    s.parts.push_back({"upper bound, x in [0, inf]", upper_claim(c, "0.2785")});
    s.extra = [sc, c] {
      nlohmann::json j;
      j["sharp_constant"] = prover::interval_json(sc.value);
      j["sharp_constant_width"] = sc.value.upper() - sc.value.lower();
      j["maximiser"] = prover::interval_json(sc.maximiser);
      j["sharp_constant_certified"] = sc.certified;
      j["sharp_constant_method"] =
          "root of u - 1 - exp(-u) on [1, 2] by certified interval sign bisection; "
          "c* = u* - 1 intersected with h(u*/2)";
      const Interval margin = c - sc.value;
      j["constant_0.2785_exceeds_sharp"] = margin.lower() > 0.0;
      j["margin_0.2785_minus_sharp"] = prover::interval_json(margin);
      return j;
    };
    out.push_back(std::move(s));
  }
  out.push_back(twin("lemma5_twin_0.2784", "|upsilon| - upsilon tanh(upsilon/tau) <= 0.2784 tau",
                     upper_claim(ia::enclose_decimal("0.2784"), "0.2784"), [](const Interval& u, const Interval& t) {
                       return ia::enclose_decimal("0.2784") * t - middle(u, t);
                     }));
  {
    // Just below the sharp constant: a double certainly below c*_lo - 1e-10.
    const Interval below = Interval(sc.value.lower()) - ia::enclose_decimal("1e-10");
    const Interval cb(below.lower());
    out.push_back(twin("lemma5_twin_sharp_minus_1e-10",
                       "|upsilon| - upsilon tanh(upsilon/tau) <= (c* - 1e-10) tau, c* - 1e-10 = " + ia::to_string(cb),
                       upper_claim(cb, "(c* - 1e-10)"),
                       [cb](const Interval& u, const Interval& t) { return cb * t - middle(u, t); }));
  }
  out.push_back(twin("lemma5_twin_lower_0.001", "0.001 tau <= |upsilon| - upsilon tanh(upsilon/tau)",
                     lower_claim(ia::enclose_decimal("0.001"), "0.001"), [](const Interval& u, const Interval& t) {
                       return middle(u, t) - ia::enclose_decimal("0.001") * t;
                     }));
  return out;
}

}  // namespace ftaudit::lemmas::proofs
