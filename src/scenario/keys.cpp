// The scenario's dotted keys (src/scenario/keys.hpp) and the functions that read and write
// one key as text: set_value(), key_values(), key_help().
#include "src/scenario/keys.hpp"

#include <algorithm>
#include <cmath>

#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/scenario/enum_tables.hpp"

namespace ftaudit::sim {
namespace detail {
namespace {

/// A real key on element I of an array member (the order-n steps 3..6).
#define FT_REAL_AT(key, member, I, help)                                      \
  Key {                                                                       \
    key, Kind::real, help, [](Scenario& s) -> double& { return s.member[I]; } \
  }

#define FT_REAL(key, member, help)                                         \
  Key {                                                                    \
    key, Kind::real, help, [](Scenario& s) -> double& { return s.member; } \
  }

/// A choice key over the enum that ref(scenario) reaches, named by a static table. One template
/// serves every choice key: Key holds plain function pointers, so the table and the member
/// access are template arguments and the lambdas capture nothing.
template <auto& table, auto ref>
Key choice_key(const char* name, const char* help) {
  Key e{name, Kind::choice, help};
  e.get_choice = [](const Scenario& s) { return name_of(table, ref(s)); };
  e.set_choice = [](Scenario& s, std::string_view x) {
    const auto v = parse_name(table, x);
    if (v) ref(s) = *v;
    return v.has_value();
  };
  static const std::string names = names_of(table);
  e.choices = names.c_str();
  return e;
}

}  // namespace

const std::vector<Key>& keys() {
  static const std::vector<Key> k = [] {
    std::vector<Key> v;
    v.push_back(choice_key<kExamples, [](auto& s) -> auto& { return s.example; }>(
        "example", "plant: numerical (Sec. 4.1) | robot-arm (Sec. 4.2) | chain (order plant.n) | motor-arm (n = 3)"));
    {
      Key e{"plant.n", Kind::integer, "order n of the chain example, 2..6 (the other examples fix it) (2; chain 3)"};
      e.integer = [](Scenario& s) -> int& { return s.plant.n; };
      v.push_back(e);
    }
    v.push_back(FT_REAL("plant.J", plant.J, "arm inertia J > 0 (default 0.5)"));
    v.push_back(FT_REAL("plant.B", plant.B, "arm damping B >= 0 (default 1)"));
    v.push_back(FT_REAL("plant.mgl", plant.mgl, "arm gravity term mgl (default 9.8)"));
    v.push_back(FT_REAL("plant.motor_M", plant.motor.M, "motor-arm: inertia term M > 0 (0.0642, Dawson et al. 1994)"));
    v.push_back(FT_REAL("plant.motor_N", plant.motor.N, "motor-arm: gravity term N (2.2816)"));
    v.push_back(FT_REAL("plant.motor_B", plant.motor.B, "motor-arm: damping B >= 0 (0.01806)"));
    v.push_back(FT_REAL("plant.motor_L", plant.motor.L, "motor-arm: armature inductance L > 0 (0.025)"));
    v.push_back(FT_REAL("plant.motor_R", plant.motor.R, "motor-arm: armature resistance R >= 0 (5)"));
    v.push_back(FT_REAL("plant.motor_KB", plant.motor.KB, "motor-arm: back-emf constant K_B (0.9)"));
    v.push_back(FT_REAL("plant.f1_scale", plant.f1_scale, "true f1 = scale * model f1 (default 1)"));
    v.push_back(FT_REAL("plant.g1_scale", plant.g1_scale, "true g1 = scale * model g1, > 0 (default 1)"));
    v.push_back(FT_REAL("plant.f2_scale", plant.f2_scale, "true f2 = scale * model f2 (default 1)"));
    v.push_back(FT_REAL("plant.g2_scale", plant.g2_scale, "true g2 = scale * model g2, > 0 (default 1)"));
    {
      Key e{"plant.sign_flips", Kind::integer,
            "numerical example: bit k negates term k of f1 (sin, cos), g1 (sin, cos), f2 (sin, cos), g2 (sin, cos), "
            "0..255 (0 = the printed signs)"};
      e.integer = [](Scenario& s) -> int& { return s.plant.sign_flips; };
      v.push_back(e);
    }
    v.push_back(FT_REAL("barrier.ka1", barrier.ka1, "lower bound of e1: e1 > -ka1, ka1 > 0 (0.9)"));
    v.push_back(FT_REAL("barrier.kb1", barrier.kb1, "upper bound of e1: e1 < kb1, kb1 > 0 (0.9)"));
    v.push_back(FT_REAL("barrier.ka2", barrier.ka2, "lower bound of e2, > 0 (6)"));
    v.push_back(FT_REAL("barrier.kb2", barrier.kb2, "upper bound of e2, > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.ka3", barrier.ka_hi, 0, "lower bound of e3 (order n >= 3), > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.kb3", barrier.kb_hi, 0, "upper bound of e3, > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.ka4", barrier.ka_hi, 1, "lower bound of e4 (order n >= 4), > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.kb4", barrier.kb_hi, 1, "upper bound of e4, > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.ka5", barrier.ka_hi, 2, "lower bound of e5 (order n >= 5), > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.kb5", barrier.kb_hi, 2, "upper bound of e5, > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.ka6", barrier.ka_hi, 3, "lower bound of e6 (order n = 6), > 0 (6)"));
    v.push_back(FT_REAL_AT("barrier.kb6", barrier.kb_hi, 3, "upper bound of e6, > 0 (6)"));
    v.push_back(FT_REAL("control.k11", control.k11, "gain of the v-term of alpha1, > 0 (5)"));
    v.push_back(FT_REAL("control.k12", control.k12, "gain of the w-term of alpha1, > 0 (7)"));
    v.push_back(FT_REAL("control.k21", control.k21, "gain of the v-term of u_bar, > 0 (4)"));
    v.push_back(FT_REAL("control.k22", control.k22, "gain of the w-term of u_bar, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k31", control.k1_hi, 0, "order n >= 3: v-term gain of step 3, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k32", control.k2_hi, 0, "order n >= 3: w-term gain of step 3, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k41", control.k1_hi, 1, "order n >= 4: v-term gain of step 4, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k42", control.k2_hi, 1, "order n >= 4: w-term gain of step 4, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k51", control.k1_hi, 2, "order n >= 5: v-term gain of step 5, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k52", control.k2_hi, 2, "order n >= 5: w-term gain of step 5, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k61", control.k1_hi, 3, "order n = 6: v-term gain of step 6, > 0 (4)"));
    v.push_back(FT_REAL_AT("control.k62", control.k2_hi, 3, "order n = 6: w-term gain of step 6, > 0 (4)"));
    {
      Key e{"control.r", Kind::integer, "BLF exponent r, positive integer (1)"};
      e.integer = [](Scenario& s) -> int& { return s.control.r; };
      v.push_back(e);
    }
    v.push_back(FT_REAL("control.v", control.v, "exponent v in (0, 1) (0.7)"));
    v.push_back(FT_REAL("control.w", control.w, "exponent w > 1 (2)"));
    {
      Key e = FT_REAL("control.sig_eps", control.sig_eps,
                      "order-n examples, a departure from the paper: eps in [0, 1] of the regularisation |e|^{r(v-1)} "
                      "-> (e^2 + eps^2)^{r(v-1)/2} of every step's v-term (0 = the paper's design)");
      e.only_order_n = true;
      v.push_back(e);
    }
    v.push_back(choice_key<kDesigns, [](auto& s) -> auto& { return s.control.design; }>(
        "control.design",
        "fixed-time (paper) | finite-time (no w-terms) | rbfnn | fts | fteso (the comparison baselines, "
        "docs/baselines.md; sampled and fixed-step monitoring)"));
    auto only = [](Key key, Design d) {
      key.only_design = static_cast<int>(d);
      return key;
    };
    v.push_back(only(FT_REAL("rbfnn.c1", baseline.nn_c1, "rbfnn: linear gain of step 1, > 0 (5)"), Design::rbfnn));
    v.push_back(only(FT_REAL("rbfnn.c2", baseline.nn_c2, "rbfnn: linear gain of step 2, > 0 (4)"), Design::rbfnn));
    v.push_back(only(FT_REAL("rbfnn.gamma", baseline.nn_gamma, "rbfnn: adaptation gain Gamma, in (0, 1e4] (20)"),
                     Design::rbfnn));
    v.push_back(only(FT_REAL("rbfnn.sigma", baseline.nn_sigma, "rbfnn: sigma-modification, in (0, 100] (0.05)"),
                     Design::rbfnn));
    v.push_back(only(FT_REAL("rbfnn.tau", baseline.nn_tau, "rbfnn: surface filter time constant, >= Ts/2 (0.02)"),
                     Design::rbfnn));
    {
      Key e{"rbfnn.nodes", Kind::integer, "rbfnn: RBF nodes per input dimension, 2..15 (7)"};
      e.integer = [](Scenario& s) -> int& { return s.baseline.nn_nodes; };
      v.push_back(only(e, Design::rbfnn));
    }
    v.push_back(
        only(FT_REAL("fteso.alpha", baseline.eso_alpha, "fteso: exponent alpha in (2/3, 1] (0.9)"), Design::fteso));
    v.push_back(only(
        FT_REAL("fteso.gamma", baseline.eso_gamma, "fteso: exponent gamma in [1, 4/3] (1.2; 1: no fixed-time part)"),
        Design::fteso));
    v.push_back(
        only(FT_REAL("fteso.omega", baseline.eso_omega, "fteso: bandwidth omega in (0, 1e3] (20)"), Design::fteso));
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
    v.push_back(FT_REAL_AT("init.e3", init.e_hi, 0, "order n >= 3: e3(0) = x3(0) - alpha2(0) in (-ka3, kb3) (0.1)"));
    v.push_back(FT_REAL_AT("init.e4", init.e_hi, 1, "order n >= 4: e4(0) in (-ka4, kb4) (0.1)"));
    v.push_back(FT_REAL_AT("init.e5", init.e_hi, 2, "order n >= 5: e5(0) in (-ka5, kb5) (0.1)"));
    v.push_back(FT_REAL_AT("init.e6", init.e_hi, 3, "order n = 6: e6(0) in (-ka6, kb6) (0.1)"));
    v.push_back(FT_REAL("init.dhat", init.dhat, "d_hat(0) (0)"));
    v.push_back(choice_key<kMonitors, [](auto& s) -> auto& { return s.sim.monitor; }>(
        "sim.monitor", "continuous | sampled | fixed-step"));
    v.push_back(choice_key<kIntegrators, [](auto& s) -> auto& { return s.sim.integrator; }>(
        "sim.integrator", "fixed-step method: euler | rk4 (rk4)"));
    v.push_back(choice_key<kLmms, [](auto& s) -> auto& { return s.sim.lmm; }>(
        "sim.lmm",
        "CVODE family: auto | adams | bdf (auto: adams with the literal FTDO integrated on its own and for "
        "the comparison baselines, bdf for the coupled, stiff implementable FTDO)"));
    v.push_back(choice_key<kSolvers, [](auto& s) -> auto& { return s.sim.solver; }>(
        "sim.solver",
        "plant integrator between events: cvode | erk | dopri5 (cvode; erk = ARKODE Dormand-Prince 5(4), "
        "restart-free at events; dopri5 = the same method in Boost.Odeint, roots by TOMS 748)"));
    v.push_back(choice_key<kObserverSolvers, [](auto& s) -> auto& { return s.sim.observer_solver; }>(
        "sim.observer_solver",
        "literal FTDO's integrator when it runs on its own: cvode | radau5 (cvode = CVODE BDF; radau5 = "
        "scalar Radau IIA(5), Newton in s = sig^iota(d~), src/solvers/radau5_scalar.hpp)"));
    v.push_back(choice_key<kTrigMaths, [](auto& s) -> auto& { return s.sim.trig; }>(
        "sim.trig",
        "sin and cos in the loop's hot path: libm | libmvec (libm = glibc's scalar functions, correctly "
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
      Key e{"sim.event_checks", Kind::integer,
            "K = 0 or 2..64: the plant solver also evaluates the root functions (event condition, barrier "
            "margins) at K - 1 instants inside each step and locates a crossing that the step-end test "
            "misses (continuous and sampled monitoring; 0: step ends only, as CVODE)"};
      e.integer = [](Scenario& s) -> int& { return s.sim.event_checks; };
      e.only_nonzero = true;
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

bool key_applies(const Key& k, const Scenario& s) {
  if (k.only_order_n && !is_order_n(s.example)) return false;
  if (k.only_nonzero && k.integer && k.integer(const_cast<Scenario&>(s)) == 0) return false;
  return k.only_design < 0 || k.only_design == static_cast<int>(s.control.design);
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

/// "unknown key kd; did you mean observer.kd? (known keys: ...)": the key whose last part
/// equals the name, else the nearest key by edit distance.
std::string unknown_key_hint(const std::string& name) {
  const Key* best = nullptr;
  std::size_t best_d = 0;
  for (const auto& k : keys()) {
    const std::string_view full = k.name;
    const auto dot = full.rfind('.');
    const std::string_view last = dot == std::string_view::npos ? full : full.substr(dot + 1);
    const std::size_t d = last == name ? 0 : edit_distance(name, full);
    if (!best || d < best_d) best = &k, best_d = d;
  }
  std::string hint = "unknown key";
  if (!name.empty()) hint += " " + name;
  if (best && best_d <= std::max<std::size_t>(3, name.size() / 2))
    hint += std::string("; did you mean ") + best->name + "?";
  return hint + " (known keys: " + all_key_names() + ")";
}

}  // namespace detail

using namespace detail;

void set_value(Scenario& s, std::string_view key_in, std::string_view value_in) {
  const std::string key = trim(key_in);
  const std::string val = trim(value_in);
  const Key* k = find_key(key);
  if (!k) throw InvalidParameter(key.empty() ? std::string("<key>") : key, val, unknown_key_hint(key));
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
      if (val == "true" || val == "1")
        k->boolean(s) = true;
      else if (val == "false" || val == "0")
        k->boolean(s) = false;
      else
        throw InvalidParameter(key, val, "true | false");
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

namespace detail {
std::string key_text(const Key& k, const Scenario& s_in) {
  Scenario s = s_in;  // the accessors take a mutable scenario
  switch (k.kind) {
    case Kind::real:
      return format_lossless(k.real(s));
    case Kind::integer:
      return k.integer ? std::to_string(k.integer(s)) : std::to_string(k.longint(s));
    case Kind::boolean:
      return k.boolean(s) ? "true" : "false";
    case Kind::choice:
      break;
  }
  return k.get_choice(s);
}
}  // namespace detail

std::vector<std::pair<std::string, std::string>> key_values(const Scenario& s) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys())
    if (key_applies(k, s)) out.emplace_back(k.name, key_text(k, s));
  return out;
}

std::vector<std::pair<std::string, std::string>> key_help() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : keys()) out.emplace_back(k.name, k.help);
  return out;
}

}  // namespace ftaudit::sim
