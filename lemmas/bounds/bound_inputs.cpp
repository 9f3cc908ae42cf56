// Inputs of the settling-time bounds; see bound_inputs.hpp.
#include "lemmas/bounds/bound_inputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "lemmas/bounds/interval_ops.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

using ia::Interval;

struct BoundsOnlyKey {
  const char* key;
  const char* def;
  const char* allowed;
};

constexpr BoundsOnlyKey kBoundsOnly[] = {
    {"bounds.young_eps", "0.5", "(0, 1)"}, {"bounds.barrier_frac", "0.9", "(0, 1)"}, {"lemma1.gamma1", "1", "> 0"},
    {"lemma1.gamma2", "1", "> 0"},         {"lemma1.alpha", "0.5", "(0, 1)"},        {"lemma1.beta", "2", "> 1"},
    {"lemma1.vartheta", "0.1", "> 0"},
};

std::string shortest(double d) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, res.ptr);
}

Interval enclose(const std::string& field, const std::string& text) {
  try {
    return ia::enclose_decimal(text);
  } catch (const InvalidParameter&) {
    throw InvalidParameter(field, text, "a finite decimal number or [lo,hi]");
  }
}

Interval hull(const Interval& a, const Interval& b) {
  return boost::numeric::hull(a, b);
}

std::string joined_interval_keys() {
  std::string out;
  for (const auto& k : interval_keys()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// Certain range checks for the bounds-only keys (whole interval inside).
void check_bounds_only(const std::string& key, const std::string& value, const Interval& x) {
  const double lo = x.lower(), hi = x.upper();
  bool ok = false;
  std::string allowed;
  for (const auto& b : kBoundsOnly) {
    if (key != b.key) continue;
    allowed = b.allowed;
    if (allowed == "(0, 1)") ok = lo > 0.0 && hi < 1.0;
    if (allowed == "> 0") ok = lo > 0.0 && std::isfinite(hi);
    if (allowed == "> 1") ok = lo > 1.0 && std::isfinite(hi);
  }
  if (!ok) throw InvalidParameter(key, value, allowed);
}

const std::string* find_value(const std::vector<std::pair<std::string, std::string>>& kv, const std::string& key) {
  for (const auto& [k, v] : kv) {
    if (k == key) return &v;
  }
  return nullptr;
}

// Interval of w (rad/s): the double itself and its shortest decimal, hulled with
// c * pi when w is the closed loop's double for c * pi (the paper's 0.4 pi, 0.7 pi).
std::array<double, 2> frequency_box(double w, const char* c) {
  Interval box = hull(Interval(w, w), ia::enclose_decimal(shortest(w)));
  const Interval exact = ia::enclose_decimal(c) * ia::pi();
  const double approx = std::stod(c) * 3.14159265358979323846;
  if (std::fabs(w - approx) <= 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(approx)) {
    box = hull(box, exact);
  }
  return {box.lower(), box.upper()};
}

std::array<double, 2> amplitude_box(double a) {
  const Interval x = hull(Interval(a, a), ia::enclose_decimal(shortest(a)));
  return {x.lower(), x.upper()};
}

}  // namespace

const std::vector<std::string>& interval_keys() {
  static const std::vector<std::string> keys = {
      "observer.kd",     "observer.c1",     "observer.c2", "observer.iota",  "observer.varsigma", "control.k11",
      "control.k12",     "control.k21",     "control.k22", "control.v",      "control.w",         "barrier.ka1",
      "barrier.kb1",     "barrier.ka2",     "barrier.kb2", "trigger.kappa",  "trigger.h",         "trigger.lambda3",
      "trigger.lambda4", "trigger.epsilon", "plant.J",     "plant.g2_scale", "control.k31",       "control.k32",
      "control.k41",     "control.k42",     "control.k51", "control.k52",    "control.k61",       "control.k62",
      "barrier.ka3",     "barrier.kb3",     "barrier.ka4", "barrier.kb4",    "barrier.ka5",       "barrier.kb5",
      "barrier.ka6",     "barrier.kb6"};
  return keys;
}

std::string why_bounds_unread(const BoundInputs& in, BoundsOutput what, std::string_view key) {
  if (key == "example") return "";
  if (what == BoundsOutput::closed_loop && !sim::unread_by_the_loop(in.scenario, key)) return "";
  const int i = sim::step_of_key(key);
  const bool gain = i > 0 && key.substr(0, 9) == "control.k", barrier = i > 0 && key.substr(0, 9) == "barrier.k";
  const std::string n = std::to_string(in.n);
  if (what == BoundsOutput::n_table) {
    if (gain || key == "control.v" || key == "control.w") return "";
    return "--n-table reads the gains control.k11 ... control.k62, control.v and control.w only";
  }
  const std::string none =
      what == BoundsOutput::closed_loop
          ? "neither the bounds at --n " + n + " nor the closed loop of --simulate read it"
          : "the bounds at --n " + n + " do not read it" +
                (sim::unread_by_the_loop(in.scenario, key) ? "" : "; the closed loop of --simulate does");
  if (gain) return i <= std::max(2, std::min(in.n, 6)) ? "" : none;
  if (barrier) return i <= 2 || (i == in.n && in.n <= 6) ? "" : none + "; rho is over the last step's barrier";
  static const std::string_view kRead[] = {
      "observer.kd",    "observer.c1",      "observer.c2",         "observer.iota",  "observer.varsigma",
      "disturbance.a1", "disturbance.w1",   "disturbance.a2",      "disturbance.w2", "sim.t_end",
      "control.v",      "control.w",        "control.r",           "trigger.kappa",  "trigger.mode",
      "plant.g2_scale", "bounds.young_eps", "bounds.barrier_frac", "lemma1.gamma1",  "lemma1.gamma2",
      "lemma1.alpha",   "lemma1.beta",      "lemma1.vartheta"};
  if (std::find(std::begin(kRead), std::end(kRead), key) != std::end(kRead)) return "";
  if (key == "plant.J") return in.scenario.example == sim::Example::robot_arm ? "" : none;
  const bool aetm = in.scenario.trigger.mode == sim::TriggerMode::aetm;
  if (key == "trigger.h")
    return aetm ? none + "; under trigger.mode = aetm h is bounded by lambda3, lambda4, epsilon" : "";
  if (key == "trigger.lambda3" || key == "trigger.lambda4" || key == "trigger.epsilon")
    return aetm ? "" : none + "; under trigger.mode = " + sim::to_string(in.scenario.trigger.mode) + " h is trigger.h";
  return none;
}

bool parse_bracket(std::string_view text, std::string& lo, std::string& hi) {
  const std::string t = trim(text);
  if (t.size() < 2 || t.front() != '[' || t.back() != ']') return false;
  const std::string body = t.substr(1, t.size() - 2);
  const auto comma = body.find(',');
  if (comma == std::string::npos || body.find(',', comma + 1) != std::string::npos) return false;
  lo = trim(body.substr(0, comma));
  hi = trim(body.substr(comma + 1));
  return !lo.empty() && !hi.empty();
}

BoundInputs make_inputs(sim::Example ex, const std::vector<std::pair<std::string, std::string>>& sets) {
  BoundInputs in;
  in.scenario = sim::default_scenario(ex);
  for (const auto& b : kBoundsOnly) in.intervals[b.key] = ia::enclose_decimal(b.def);
  std::map<std::string, std::pair<std::string, std::string>> endpoints;
  for (const auto& set : sets) {
    const std::string& key = set.first;  // (not a structured binding: clang-14 cannot capture one)
    const std::string value = trim(set.second);
    in.given[key] = value;
    std::string lo, hi;
    const bool is_interval = parse_bracket(value, lo, hi);
    if (!is_interval && value.find('[') != std::string::npos) {
      throw InvalidParameter(key, value, "a number or [lo,hi]");
    }
    const bool bounds_only = std::any_of(std::begin(kBoundsOnly), std::end(kBoundsOnly),
                                         [&](const BoundsOnlyKey& b) { return key == b.key; });
    if (key.rfind("bounds.", 0) == 0 || key.rfind("lemma1.", 0) == 0) {
      if (!bounds_only) {
        std::string allowed;
        for (const auto& b : kBoundsOnly) allowed += (allowed.empty() ? "" : ", ") + std::string(b.key);
        throw InvalidParameter(key, value, "a known key: " + allowed);
      }
      Interval x = is_interval ? hull(enclose(key, lo), enclose(key, hi)) : enclose(key, value);
      if (is_interval && enclose(key, lo).lower() > enclose(key, hi).upper()) {
        throw InvalidParameter(key, value, "[lo,hi] with lo <= hi");
      }
      check_bounds_only(key, value, x);
      in.intervals[key] = x;
      continue;
    }
    if (!is_interval) {
      sim::set_value(in.scenario, key, value);
      in.intervals.erase(key);
      endpoints.erase(key);
      continue;
    }
    if (std::find(interval_keys().begin(), interval_keys().end(), key) == interval_keys().end()) {
      throw InvalidParameter(key, value, "a point value (intervals are accepted for: " + joined_interval_keys() + ")");
    }
    const Interval xl = enclose(key, lo), xh = enclose(key, hi);
    if (xl.lower() > xh.upper()) throw InvalidParameter(key, value, "[lo,hi] with lo <= hi");
    const Interval x = hull(xl, xh);
    sim::set_value(in.scenario, key, shortest(0.5 * x.lower() + 0.5 * x.upper()));
    in.intervals[key] = x;
    endpoints[key] = {lo, hi};
  }
  // Each endpoint of each interval must pass the scenario's own range checks; checked before
  // the point scenario (which holds the midpoints) so that kd=[-1,1] is reported as typed,
  // not as its midpoint kd = 0. A failure of another key is left to the check below.
  for (const auto& [key, ends] : endpoints) {
    for (const auto& e : {ends.first, ends.second}) {
      sim::Scenario s = in.scenario;
      sim::set_value(s, key, e);
      try {
        sim::validate(s);
      } catch (const InvalidParameter& err) {
        if (err.field() != key) continue;
        throw InvalidParameter(key, in.given[key],
                               "every point of the interval valid (" + std::string(err.what()) + ")");
      }
    }
  }
  sim::validate(in.scenario);
  return in;
}

int parse_bounds_order(const std::string& field, const std::string& text) {
  const std::string allowed =
      "an integer in [" + std::to_string(kMinBoundsOrder) + ", " + std::to_string(kMaxBoundsOrder) + "]";
  std::uint64_t v = 0;
  if (!parse_u64(text, v) || v < static_cast<std::uint64_t>(kMinBoundsOrder) ||
      v > static_cast<std::uint64_t>(kMaxBoundsOrder)) {
    throw InvalidParameter(field, text, allowed);
  }
  return static_cast<int>(v);
}

Interval param(const BoundInputs& in, const std::string& key) {
  if (auto it = in.intervals.find(key); it != in.intervals.end()) return it->second;
  const auto kv = sim::key_values(in.scenario);
  const std::string* v = find_value(kv, key);
  if (v == nullptr) throw InvalidParameter(key, "?", "a scenario key (see ftaudit simulate --help-keys)");
  const double d = std::stod(*v);
  return hull(Interval(d, d), ia::enclose_decimal(shortest(d)));
}

DisturbanceSpec disturbance_spec(const BoundInputs& in) {
  const auto& d = in.scenario.disturbance;
  DisturbanceSpec spec;
  spec.a1 = amplitude_box(d.a1);
  spec.a2 = amplitude_box(d.a2);
  spec.w1 = frequency_box(d.w1, "0.4");
  spec.w2 = frequency_box(d.w2, "0.7");
  spec.horizon = std::max(in.scenario.sim.t_end, 20.0);
  return spec;
}

Interval observer_D1(const BoundInputs& in, RateEnclosure* detail) {
  const RateEnclosure r = enclose_disturbance_rate(disturbance_spec(in));
  if (detail != nullptr) *detail = r;
  Interval D1(r.lo, r.hi);
  if (in.scenario.example == sim::Example::robot_arm) D1 = D1 / param(in, "plant.J");
  return D1;
}

ObserverParams<Interval> observer_params(const BoundInputs& in, const Interval& D1) {
  return {param(in, "observer.kd"),     param(in, "observer.c1"),       param(in, "observer.c2"),
          param(in, "observer.iota"),   param(in, "observer.varsigma"), D1,
          param(in, "bounds.young_eps")};
}

Interval gn_max(const BoundInputs& in) {
  const Interval scale = param(in, "plant.g2_scale");
  if (in.scenario.example == sim::Example::robot_arm) return scale / param(in, "plant.J");
  return scale * (Interval(1.0) + ia::sqrt(ia::enclose_decimal("0.2")));
}

Interval trigger_h_bound(const BoundInputs& in) {
  if (in.scenario.trigger.mode != sim::TriggerMode::aetm) return param(in, "trigger.h");
  const Interval eps = param(in, "trigger.epsilon");
  const Interval lam = boost::numeric::max(param(in, "trigger.lambda3"), param(in, "trigger.lambda4"));
  return lam * boost::numeric::max(eps, Interval(1.0) / eps);
}

ControllerParams<Interval> controller_params(const BoundInputs& in, const Interval& dtilde_bound) {
  ControllerParams<Interval> p;
  if (in.n < kMinBoundsOrder || in.n > kMaxBoundsOrder) {
    throw InvalidParameter(
        "--n", std::to_string(in.n),
        "an integer in [" + std::to_string(kMinBoundsOrder) + ", " + std::to_string(kMaxBoundsOrder) + "]");
  }
  // Step i >= 3: its own scenario key when given (i <= 6), else step 2's (see the header).
  auto step_key = [&](int i, const std::string& prefix, const std::string& suffix, const std::string& step2) {
    const std::string key = prefix + std::to_string(i) + suffix;
    if (i <= 6 && in.given.count(key) != 0) return param(in, key);
    return param(in, step2);
  };
  p.n = in.n;
  p.r = in.scenario.control.r;
  p.k1 = {param(in, "control.k11"), param(in, "control.k21")};
  p.k2 = {param(in, "control.k12"), param(in, "control.k22")};
  for (int i = 3; i <= in.n; ++i) {
    p.k1.push_back(step_key(i, "control.k", "1", "control.k21"));
    p.k2.push_back(step_key(i, "control.k", "2", "control.k22"));
  }
  p.v = param(in, "control.v");
  p.w = param(in, "control.w");
  p.ka_n = in.n == 2 ? param(in, "barrier.ka2") : step_key(in.n, "barrier.ka", "", "barrier.ka2");
  p.kb_n = in.n == 2 ? param(in, "barrier.kb2") : step_key(in.n, "barrier.kb", "", "barrier.kb2");
  p.gn_max = gn_max(in);
  p.kappa = param(in, "trigger.kappa");
  p.h = trigger_h_bound(in);
  p.barrier_frac = param(in, "bounds.barrier_frac");
  p.dtilde_bound = dtilde_bound;
  return p;
}

Lemma1Constants<Interval> lemma1_params(const BoundInputs& in) {
  return {param(in, "lemma1.gamma1"), param(in, "lemma1.gamma2"), param(in, "lemma1.alpha"), param(in, "lemma1.beta")};
}

}  // namespace ftaudit::lemmas::bounds
