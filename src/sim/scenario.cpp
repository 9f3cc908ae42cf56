#include "src/sim/scenario.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "src/control/virtual_law.hpp"
#include "src/core/error.hpp"

namespace ftaudit::sim {
namespace {

// Shortest of %.15g, %.16g, %.17g that reads back to the same double (lossless).
std::string fmt17(double x) {
  char buf[40];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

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
};

#define FT_REAL(key, member, help) \
  Key { key, Kind::real, help, [](Scenario& s) -> double& { return s.member; } }

/// One value of a choice key: its name, and another spelling accepted on input.
template <class E>
struct Choice {
  const char* name;
  E value;
  const char* alias = nullptr;
};

constexpr Choice<Example> kExamples[] = {{"numerical", Example::numerical},
                                         {"robot-arm", Example::robot_arm, "robot_arm"}};
constexpr Choice<Design> kDesigns[] = {{"fixed-time", Design::fixed_time}, {"finite-time", Design::finite_time}};
constexpr Choice<ObserverForm> kObserverForms[] = {{"literal", ObserverForm::literal},
                                                   {"implementable", ObserverForm::implementable}};
constexpr Choice<TriggerMode> kTriggerModes[] = {
    {"aetm", TriggerMode::aetm}, {"fixed", TriggerMode::fixed}, {"ttm", TriggerMode::ttm}};
constexpr Choice<Monitor> kMonitors[] = {{"continuous", Monitor::continuous},
                                         {"sampled", Monitor::sampled},
                                         {"fixed-step", Monitor::fixed_step, "fixed_step"}};
constexpr Choice<FixedStepMethod> kIntegrators[] = {{"euler", FixedStepMethod::euler}, {"rk4", FixedStepMethod::rk4}};
constexpr Choice<Lmm> kLmms[] = {{"auto", Lmm::automatic}, {"adams", Lmm::adams}, {"bdf", Lmm::bdf}};
constexpr Choice<Solver> kSolvers[] = {{"cvode", Solver::cvode}, {"erk", Solver::erk}, {"dopri5", Solver::dopri5}};
constexpr Choice<ObserverSolver> kObserverSolvers[] = {{"cvode", ObserverSolver::cvode},
                                                       {"radau5", ObserverSolver::radau5}};
constexpr Choice<TrigMath> kTrigMaths[] = {{"libm", TrigMath::libm}, {"libmvec", TrigMath::libmvec}};

template <class E, std::size_t N>
std::string name_of(const Choice<E> (&table)[N], E v) {
  for (const auto& c : table)
    if (c.value == v) return c.name;
  return "?";
}

/// A choice key over the enum that ref(scenario) reaches, named by a static table. One template
/// serves every choice key: Key holds plain function pointers, so the table and the member
/// access are template arguments and the lambdas capture nothing.
template <auto& table, auto ref>
Key choice_key(const char* name, const char* help) {
  Key e{name, Kind::choice, help};
  e.get_choice = [](const Scenario& s) { return name_of(table, ref(s)); };
  e.set_choice = [](Scenario& s, std::string_view x) {
    for (const auto& c : table)
      if (x == c.name || (c.alias && x == c.alias)) {
        ref(s) = c.value;
        return true;
      }
    return false;
  };
  static const std::string names = [] {
    std::string n;
    for (const auto& c : table) n += (n.empty() ? "" : " | ") + std::string(c.name);
    return n;
  }();
  e.choices = names.c_str();
  return e;
}

std::string example_name(Example e) { return name_of(kExamples, e); }

const std::vector<Key>& keys() {
  static const std::vector<Key> k = [] {
    std::vector<Key> v;
    v.push_back(choice_key<kExamples, [](auto& s) -> auto& { return s.example; }>(
        "example", "plant: numerical (Sec. 4.1) | robot-arm (Sec. 4.2)"));
    v.push_back(FT_REAL("plant.J", plant.J, "arm inertia J > 0 (default 0.5)"));
    v.push_back(FT_REAL("plant.B", plant.B, "arm damping B >= 0 (default 1)"));
    v.push_back(FT_REAL("plant.mgl", plant.mgl, "arm gravity term mgl (default 9.8)"));
    v.push_back(FT_REAL("plant.f1_scale", plant.f1_scale, "true f1 = scale * model f1 (default 1)"));
    v.push_back(FT_REAL("plant.g1_scale", plant.g1_scale, "true g1 = scale * model g1, > 0 (default 1)"));
    v.push_back(FT_REAL("plant.f2_scale", plant.f2_scale, "true f2 = scale * model f2 (default 1)"));
    v.push_back(FT_REAL("plant.g2_scale", plant.g2_scale, "true g2 = scale * model g2, > 0 (default 1)"));
    v.push_back(FT_REAL("barrier.ka1", barrier.ka1, "lower bound of e1: e1 > -ka1, ka1 > 0 (0.9)"));
    v.push_back(FT_REAL("barrier.kb1", barrier.kb1, "upper bound of e1: e1 < kb1, kb1 > 0 (0.9)"));
    v.push_back(FT_REAL("barrier.ka2", barrier.ka2, "lower bound of e2, > 0 (6)"));
    v.push_back(FT_REAL("barrier.kb2", barrier.kb2, "upper bound of e2, > 0 (6)"));
    v.push_back(FT_REAL("control.k11", control.k11, "gain of the v-term of alpha1, > 0 (5)"));
    v.push_back(FT_REAL("control.k12", control.k12, "gain of the w-term of alpha1, > 0 (7)"));
    v.push_back(FT_REAL("control.k21", control.k21, "gain of the v-term of u_bar, > 0 (4)"));
    v.push_back(FT_REAL("control.k22", control.k22, "gain of the w-term of u_bar, > 0 (4)"));
    {
      Key e{"control.r", Kind::integer, "BLF exponent r, positive integer (1)"};
      e.integer = [](Scenario& s) -> int& { return s.control.r; };
      v.push_back(e);
    }
    v.push_back(FT_REAL("control.v", control.v, "exponent v in (0, 1) (0.7)"));
    v.push_back(FT_REAL("control.w", control.w, "exponent w > 1 (2)"));
    v.push_back(choice_key<kDesigns, [](auto& s) -> auto& { return s.control.design; }>(
        "control.design", "fixed-time (paper) | finite-time (no w-terms)"));
    v.push_back(FT_REAL("reference.amplitude", reference.amplitude, "x_d = A sin(omega t): A (1)"));
    v.push_back(FT_REAL("reference.omega", reference.omega, "x_d = A sin(omega t): omega (1)"));
    v.push_back(choice_key<kObserverForms, [](auto& s) -> auto& { return s.observer.form; }>(
        "observer.form", "literal (needs true d) | implementable (from x2)"));
    v.push_back(FT_REAL("observer.kd", observer.kd, "FTDO gain kd > 0 (15)"));
    v.push_back(FT_REAL("observer.c1", observer.c1, "FTDO gain c1 > 0 (2)"));
    v.push_back(FT_REAL("observer.c2", observer.c2, "FTDO gain c2 > 0 (2)"));
    v.push_back(FT_REAL("observer.iota", observer.iota, "FTDO exponent iota in (0, 1) (0.5, not in paper)"));
    v.push_back(FT_REAL("observer.varsigma", observer.varsigma, "FTDO exponent varsigma > 1 (1.5, not in paper)"));
    v.push_back(FT_REAL("observer.l", observer.l, "implementable FTDO: gain l > 0 of the x2 copy (4)"));
    v.push_back(choice_key<kTriggerModes, [](auto& s) -> auto& { return s.trigger.mode; }>(
        "trigger.mode", "aetm (eqs. 48-49) | fixed (rho, h) | ttm (every Ts)"));
    v.push_back(FT_REAL("trigger.rho", trigger.rho, "fixed relative threshold rho in [0, 1) (0.2)"));
    v.push_back(FT_REAL("trigger.h", trigger.h, "fixed absolute threshold h > 0 (0.4)"));
    v.push_back(FT_REAL("trigger.kappa", trigger.kappa, "tanh smoothing kappa > 0 (0.6)"));
    v.push_back(FT_REAL("trigger.lambda1", trigger.lambda1, "aetm rho for |e2| > Phi, in (0, 1) (0.2)"));
    v.push_back(FT_REAL("trigger.lambda2", trigger.lambda2, "aetm rho for |e2| <= Phi, in (0, 1) (0.1)"));
    v.push_back(FT_REAL("trigger.lambda3", trigger.lambda3, "aetm h for |e2| > Phi, > 0 (0.4)"));
    v.push_back(FT_REAL("trigger.lambda4", trigger.lambda4, "aetm h for |e2| <= Phi, > 0 (0.2)"));
    v.push_back(FT_REAL("trigger.epsilon", trigger.epsilon, "aetm factor eps in (0, 1), lambda1,2/eps < 1 (0.8)"));
    v.push_back(FT_REAL("trigger.Phi", trigger.Phi, "aetm switching threshold on |e2|, > 0 (0.01)"));
    {
      Key e{"trigger.allow_zero_threshold", Kind::boolean, "permit h = 0 with rho = 0 (Zeno twin only) (false)"};
      e.boolean = [](Scenario& s) -> bool& { return s.trigger.allow_zero_threshold; };
      v.push_back(e);
    }
    v.push_back(FT_REAL("disturbance.a1", disturbance.a1, "d = a1 sin(w1 t) + a2 cos(w2 t): a1 (0.1)"));
    v.push_back(FT_REAL("disturbance.w1", disturbance.w1, "w1 (0.4 pi)"));
    v.push_back(FT_REAL("disturbance.a2", disturbance.a2, "a2 (0.1)"));
    v.push_back(FT_REAL("disturbance.w2", disturbance.w2, "w2 (0.7 pi)"));
    v.push_back(FT_REAL("init.x1", init.x1, "x1(0), e1(0) inside (-ka1, kb1) (0.6; arm 0.5)"));
    v.push_back(FT_REAL("init.x2", init.x2, "x2(0), e2(0) inside (-ka2, kb2) (0)"));
    v.push_back(FT_REAL("init.dhat", init.dhat, "d_hat(0) (0)"));
    v.push_back(choice_key<kMonitors, [](auto& s) -> auto& { return s.sim.monitor; }>(
        "sim.monitor", "continuous | sampled | fixed-step"));
    v.push_back(choice_key<kIntegrators, [](auto& s) -> auto& { return s.sim.integrator; }>(
        "sim.integrator", "fixed-step method: euler | rk4 (rk4)"));
    v.push_back(choice_key<kLmms, [](auto& s) -> auto& { return s.sim.lmm; }>(
        "sim.lmm", "CVODE family: auto | adams | bdf (auto: adams with the literal FTDO integrated on its own, bdf "
            "for the coupled, stiff implementable FTDO)"));
    v.push_back(choice_key<kSolvers, [](auto& s) -> auto& { return s.sim.solver; }>(
        "sim.solver", "plant integrator between events: cvode | erk | dopri5 (cvode; erk = ARKODE Dormand-Prince 5(4), "
            "restart-free at events; dopri5 = the same method in Boost.Odeint, roots by TOMS 748)"));
    v.push_back(choice_key<kObserverSolvers, [](auto& s) -> auto& { return s.sim.observer_solver; }>(
        "sim.observer_solver", "literal FTDO's integrator when it runs on its own: cvode | radau5 (cvode = CVODE BDF; radau5 = "
            "scalar Radau IIA(5), Newton in s = sig^iota(d~), src/sim/radau5_scalar.hpp)"));
    v.push_back(choice_key<kTrigMaths, [](auto& s) -> auto& { return s.sim.trig; }>(
        "sim.trig", "sin and cos in the loop's hot path: libm | libmvec (libm = glibc's scalar functions, correctly "
            "rounded, the same bits on every machine; libmvec = glibc's AVX2 vector functions, <= 4 ulp, "
            "about 15 % faster, libm where the CPU lacks AVX2)"));
    v.push_back(FT_REAL("sim.Ts", sim.Ts, "sampling period Ts > 0 (0.01)"));
    v.push_back(FT_REAL("sim.t_end", sim.t_end, "final time > 0, <= 1e4 (20)"));
    v.push_back(FT_REAL("sim.rtol", sim.rtol, "CVODE relative tolerance in [1e-14, 1e-2] (1e-8)"));
    v.push_back(FT_REAL("sim.atol", sim.atol, "CVODE absolute tolerance in (0, 1e-2] (1e-10)"));
    v.push_back(FT_REAL("sim.output_dt", sim.output_dt, "trajectory/metrics grid, in (0, t_end] (0.01)"));
    v.push_back(FT_REAL("sim.settle_band", sim.settle_band, "e1 band / max|x_d|, in (0, 1) (0.005)"));
    v.push_back(FT_REAL("sim.observer_band", sim.observer_band, "d~ band / max|d|, in (0, 1) (0.005)"));
    v.push_back(FT_REAL("sim.zeno_window", sim.zeno_window, "Zeno guard window [s] > 0 (1e-3)"));
    {
      Key e{"sim.zeno_max_events", Kind::integer, "Zeno guard: max events per window, >= 2 (200)"};
      e.integer = [](Scenario& s) -> int& { return s.sim.zeno_max_events; };
      v.push_back(e);
    }
    {
      Key e{"sim.max_events", Kind::integer, "max events per run, >= 1 (1000000)"};
      e.longint = [](Scenario& s) -> long& { return s.sim.max_events; };
      v.push_back(e);
    }
    {
      Key e{"sim.observer_splice", Kind::boolean,
            "literal FTDO: hand over to a shared reference solution once they agree to one local tolerance "
            "(exact by contraction; the sweep's default) (false)"};
      e.boolean = [](Scenario& s) -> bool& { return s.sim.observer_splice; };
      v.push_back(e);
    }
    {
      Key e{"sim.max_steps", Kind::integer, "max CVODE steps per run, >= 1 (5000000)"};
      e.longint = [](Scenario& s) -> long& { return s.sim.max_steps; };
      v.push_back(e);
    }
    return v;
  }();
  return k;
}

const Key* find_key(std::string_view name) {
  for (const auto& k : keys())
    if (name == k.name) return &k;
  return nullptr;
}

std::string all_key_names() {
  std::string s;
  for (const auto& k : keys()) {
    if (!s.empty()) s += ", ";
    s += k.name;
  }
  return s;
}

std::string trim(std::string_view x) {
  std::size_t a = 0, b = x.size();
  while (a < b && std::isspace(static_cast<unsigned char>(x[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(x[b - 1]))) --b;
  return std::string(x.substr(a, b - a));
}

bool parse_double(const std::string& t, double& out) {
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

bool parse_long(const std::string& t, long& out) {
  const char* b = t.data();
  const char* e = b + t.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && !t.empty();
}

}  // namespace

std::string to_string(Example e) { return example_name(e); }
std::string to_string(Monitor m) { return name_of(kMonitors, m); }
std::string to_string(TriggerMode m) { return name_of(kTriggerModes, m); }
Example parse_example(std::string_view x) {
  for (const auto& c : kExamples)
    if (x == c.name || (c.alias && x == c.alias)) return c.value;
  throw InvalidParameter("example", std::string(x), "numerical | robot-arm");
}

Scenario default_scenario(Example ex) {
  Scenario s;
  s.example = ex;
  if (ex == Example::robot_arm) s.init.x1 = 0.5;
  return s;
}

void set_value(Scenario& s, std::string_view key_in, std::string_view value_in) {
  const std::string key = trim(key_in);
  const std::string val = trim(value_in);
  const Key* k = find_key(key);
  if (!k) throw InvalidParameter(key.empty() ? std::string("<key>") : key, val, "a known key: " + all_key_names());
  switch (k->kind) {
    case Kind::real: {
      double x;
      if (!parse_double(val, x) || !std::isfinite(x))
        throw InvalidParameter(key, val, std::string("a finite real number; ") + k->help);
      k->real(s) = x;
      return;
    }
    case Kind::integer: {
      long x;
      if (!parse_long(val, x)) throw InvalidParameter(key, val, std::string("an integer; ") + k->help);
      if (k->integer) {
        if (x < -2147483647L || x > 2147483647L) throw InvalidParameter(key, val, k->help);
        k->integer(s) = static_cast<int>(x);
      } else {
        k->longint(s) = x;
      }
      return;
    }
    case Kind::boolean: {
      if (val == "true" || val == "1") k->boolean(s) = true;
      else if (val == "false" || val == "0") k->boolean(s) = false;
      else throw InvalidParameter(key, val, "true | false");
      return;
    }
    case Kind::choice: {
      std::string v = val;
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      if (!k->set_choice(s, v)) throw InvalidParameter(key, val, k->choices);
      return;
    }
  }
}

std::vector<std::pair<std::string, std::string>> key_values(const Scenario& s_in) {
  Scenario s = s_in;
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys()) {
    std::string v;
    switch (k.kind) {
      case Kind::real: v = fmt17(k.real(s)); break;
      case Kind::integer: v = k.integer ? std::to_string(k.integer(s)) : std::to_string(k.longint(s)); break;
      case Kind::boolean: v = k.boolean(s) ? "true" : "false"; break;
      case Kind::choice: v = k.get_choice(s); break;
    }
    out.emplace_back(k.name, v);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> key_help() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys()) out.emplace_back(k.name, k.help);
  return out;
}

namespace {
void apply_table(Scenario& s, const toml::table& t, const std::string& prefix, const std::string& origin) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      if (!prefix.empty()) throw InvalidParameter(key, "<table>", "a known key: " + all_key_names());
      apply_table(s, *sub, key, origin);
      continue;
    }
    std::string text;
    if (auto d = node.value_exact<double>()) text = fmt17(*d);
    else if (auto i = node.value_exact<int64_t>()) text = std::to_string(*i);
    else if (auto b = node.value_exact<bool>()) text = *b ? "true" : "false";
    else if (auto str = node.value_exact<std::string>()) text = *str;
    else throw InvalidParameter(key, "<unsupported TOML value> in " + origin, "number | string | boolean");
    // integer TOML values are accepted for real keys (set_value parses them).
    set_value(s, key, text);
  }
}
}  // namespace

Scenario parse_scenario_toml(std::string_view text, Scenario base, const std::string& origin) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << e.description() << " at line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InvalidParameter("config", origin, "a valid TOML file (" + os.str() + ")");
  }
  apply_table(base, tbl, "", origin);
  return base;
}

Scenario load_scenario_toml(const std::filesystem::path& file, Scenario base) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidParameter("config", file.string(), "a readable TOML file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario_toml(ss.str(), std::move(base), file.string());
}

void validate(const Scenario& s) {
  auto R = [](const char* f, double x, bool ok, const char* allowed) { FTAUDIT_THROW_UNLESS(ok, f, x, allowed); };
  auto pos = [&](const char* f, double x) { R(f, x, std::isfinite(x) && x > 0.0, "(0, inf)"); };
  pos("plant.J", s.plant.J);
  R("plant.B", s.plant.B, s.plant.B >= 0.0, "[0, inf)");
  R("plant.mgl", s.plant.mgl, std::isfinite(s.plant.mgl), "finite");
  pos("plant.g1_scale", s.plant.g1_scale);
  pos("plant.g2_scale", s.plant.g2_scale);
  pos("barrier.ka1", s.barrier.ka1);
  pos("barrier.kb1", s.barrier.kb1);
  pos("barrier.ka2", s.barrier.ka2);
  pos("barrier.kb2", s.barrier.kb2);
  pos("control.k11", s.control.k11);
  pos("control.k12", s.control.k12);
  pos("control.k21", s.control.k21);
  pos("control.k22", s.control.k22);
  FTAUDIT_THROW_UNLESS(s.control.r >= 1 && s.control.r <= 10, "control.r", s.control.r, "integer in [1, 10]");
  R("control.v", s.control.v, s.control.v > 0.0 && s.control.v < 1.0, "(0, 1)");
  R("control.w", s.control.w, s.control.w > 1.0 && s.control.w <= 10.0, "(1, 10]");
  R("reference.amplitude", s.reference.amplitude, s.reference.amplitude >= 0.0, "[0, inf)");
  R("reference.omega", s.reference.omega, s.reference.omega >= 0.0, "[0, inf)");
  pos("observer.kd", s.observer.kd);
  pos("observer.c1", s.observer.c1);
  pos("observer.c2", s.observer.c2);
  R("observer.iota", s.observer.iota, s.observer.iota > 0.0 && s.observer.iota < 1.0, "(0, 1)");
  R("observer.varsigma", s.observer.varsigma, s.observer.varsigma > 1.0 && s.observer.varsigma <= 5.0, "(1, 5]");
  pos("observer.l", s.observer.l);
  pos("trigger.kappa", s.trigger.kappa);
  if (s.trigger.mode == TriggerMode::fixed || s.trigger.mode == TriggerMode::ttm) {
    R("trigger.rho", s.trigger.rho, s.trigger.rho >= 0.0 && s.trigger.rho < 1.0, "[0, 1)");
    if (s.trigger.allow_zero_threshold && s.trigger.rho == 0.0)
      R("trigger.h", s.trigger.h, s.trigger.h >= 0.0, "[0, inf) (allow_zero_threshold with rho = 0)");
    else
      R("trigger.h", s.trigger.h, s.trigger.h > 0.0, "(0, inf) (h = 0 needs rho = 0 and trigger.allow_zero_threshold)");
  } else {
    R("trigger.rho", s.trigger.rho, s.trigger.rho >= 0.0 && s.trigger.rho < 1.0, "[0, 1)");
    R("trigger.h", s.trigger.h, s.trigger.h >= 0.0, "[0, inf)");
    R("trigger.epsilon", s.trigger.epsilon, s.trigger.epsilon > 0.0 && s.trigger.epsilon < 1.0, "(0, 1)");
    const double e = s.trigger.epsilon;
    R("trigger.lambda1", s.trigger.lambda1, s.trigger.lambda1 > 0.0 && s.trigger.lambda1 < e,
      "(0, epsilon) so that rho = lambda1/epsilon < 1");
    R("trigger.lambda2", s.trigger.lambda2, s.trigger.lambda2 > 0.0 && s.trigger.lambda2 < e,
      "(0, epsilon) so that rho = lambda2/epsilon < 1");
    pos("trigger.lambda3", s.trigger.lambda3);
    pos("trigger.lambda4", s.trigger.lambda4);
    pos("trigger.Phi", s.trigger.Phi);
  }
  for (auto [f, x] : {std::pair{"disturbance.a1", s.disturbance.a1}, {"disturbance.w1", s.disturbance.w1},
                      {"disturbance.a2", s.disturbance.a2}, {"disturbance.w2", s.disturbance.w2},
                      {"init.x2", s.init.x2}, {"init.dhat", s.init.dhat}, {"plant.f1_scale", s.plant.f1_scale},
                      {"plant.f2_scale", s.plant.f2_scale}})
    R(f, x, std::isfinite(x), "finite");
  pos("sim.Ts", s.sim.Ts);
  R("sim.t_end", s.sim.t_end, s.sim.t_end > 0.0 && s.sim.t_end <= 1e4, "(0, 1e4]");
  R("sim.Ts", s.sim.Ts, s.sim.Ts <= s.sim.t_end && s.sim.t_end / s.sim.Ts <= 1e8, "(0, t_end], t_end/Ts <= 1e8");
  R("sim.rtol", s.sim.rtol, s.sim.rtol >= 1e-14 && s.sim.rtol <= 1e-2, "[1e-14, 1e-2]");
  R("sim.atol", s.sim.atol, s.sim.atol > 0.0 && s.sim.atol <= 1e-2, "(0, 1e-2]");
  R("sim.output_dt", s.sim.output_dt, s.sim.output_dt > 0.0 && s.sim.output_dt <= s.sim.t_end &&
                                          s.sim.t_end / s.sim.output_dt <= 1e7, "(0, t_end], t_end/output_dt <= 1e7");
  R("sim.settle_band", s.sim.settle_band, s.sim.settle_band > 0.0 && s.sim.settle_band < 1.0, "(0, 1)");
  R("sim.observer_band", s.sim.observer_band, s.sim.observer_band > 0.0 && s.sim.observer_band < 1.0, "(0, 1)");
  pos("sim.zeno_window", s.sim.zeno_window);
  FTAUDIT_THROW_UNLESS(s.sim.zeno_max_events >= 2, "sim.zeno_max_events", s.sim.zeno_max_events, "[2, 2^31)");
  FTAUDIT_THROW_UNLESS(s.sim.max_events >= 1, "sim.max_events", s.sim.max_events, "[1, 2^63)");
  FTAUDIT_THROW_UNLESS(s.sim.max_steps >= 1, "sim.max_steps", s.sim.max_steps, "[1, 2^63)");
  // Initial state inside the barrier: e1(0) = x1(0) - x_d(0), e2(0) = x2(0) - alpha1(x1(0), 0).
  R("init.x1", s.init.x1, std::isfinite(s.init.x1), "finite");
  const double xd0 = s.reference.amplitude * std::sin(0.0);
  const double e10 = s.init.x1 - xd0;
  if (!(e10 > -s.barrier.ka1 && e10 < s.barrier.kb1)) {
    std::ostringstream os;
    os.precision(17);
    os << "e1(0) = x1(0) - x_d(0) in (-ka1, kb1) = (" << -s.barrier.ka1 << ", " << s.barrier.kb1 << "), i.e. x1(0) in ("
       << xd0 - s.barrier.ka1 << ", " << xd0 + s.barrier.kb1 << ")";
    throw InvalidParameter("init.x1", fmt17(s.init.x1), os.str());
  }
  const VirtualLaw law = VirtualLaw::from(s);
  const double a10 = law.alpha1(s.init.x1, 0.0);
  const double e20 = s.init.x2 - a10;
  if (!(e20 > -s.barrier.ka2 && e20 < s.barrier.kb2)) {
    std::ostringstream os;
    os.precision(17);
    os << "e2(0) = x2(0) - alpha1(0) in (-ka2, kb2) = (" << -s.barrier.ka2 << ", " << s.barrier.kb2
       << "), alpha1(0) = " << a10 << ", i.e. x2(0) in (" << a10 - s.barrier.ka2 << ", " << a10 + s.barrier.kb2 << ")";
    throw InvalidParameter("init.x2", fmt17(s.init.x2), os.str());
  }
}

std::string to_toml(const Scenario& s) {
  std::ostringstream os;
  std::string section;
  const auto kvs = key_values(s);
  for (const auto& [key, val] : kvs) {
    const Key* k = find_key(key);
    const auto dot = key.find('.');
    const std::string sec = dot == std::string::npos ? "" : key.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
    if (sec != section) {
      os << "\n[" << sec << "]\n";
      section = sec;
    }
    os << leaf << " = ";
    if (k->kind == Kind::choice) os << '"' << val << '"';
    else if (k->kind == Kind::real && val.find_first_of(".eEn") == std::string::npos) os << val << ".0";
    else os << val;
    os << '\n';
  }
  return os.str();
}

nlohmann::json to_json(const Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  Scenario c = s;
  for (const auto& k : keys()) {
    switch (k.kind) {
      case Kind::real: j[k.name] = k.real(c); break;
      case Kind::integer: j[k.name] = k.integer ? static_cast<long>(k.integer(c)) : k.longint(c); break;
      case Kind::boolean: j[k.name] = k.boolean(c); break;
      case Kind::choice: j[k.name] = k.get_choice(c); break;
    }
  }
  return j;
}

}  // namespace ftaudit::sim
