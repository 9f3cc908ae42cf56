// The sampled closed loop of the numerical example and of the single-link arm, enclosed; see
// certify_loop.hpp.
#include "lemmas/reach/certify_loop.hpp"

#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>

#include "lemmas/reach/enclosed_law.hpp"
#include "lemmas/reach/enclosed_plant.hpp"
#include "lemmas/reach/lohner.hpp"
#include "lemmas/reach/observer_enclosure.hpp"
#include "src/core/error.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::lemmas::reach {
using namespace closed_loop;
namespace {

/// Mean-value forms at a sample over the Lohner set x = c + A r (c its centre): with g = varpi or
/// the trigger condition, g(x) in g(c) + ([Dg](X) A) [r] (rho, h: the hulls possible over X, the
/// same at c and over X, so the form holds for each of their values). The condition
/// |varpi - u| - (rho |u| + h) is differentiable where the signs of varpi - u and u are decided.
/// ok = false where the gradient does not exist (the sign of e2 undecided: sig^{0.7} at 0).
struct MeanValue {
  bool ok = false, cond_ok = false;
  I cond{0.0}, varpi_c{0.0};
  std::array<I, 3> varpi_row{};  // [D varpi](X) A
};
MeanValue mean_value(const Params& P, const I& t, const LohnerSet<3>& set, const IVec<3>& X, const I& dhat,
                     const Thresholds& th) {
  MeanValue mv;
  try {
    const Law<G3> Lg = law_at<G3>(P, t, G3::seed(X[0], 0), G3::seed(X[1], 1), G3::seed(X[2], 2), dhat);
    const G3 vg = varpi<G3>(P, Lg.e2, Lg.ubar, th.rho);
    const I c0(set.u[0]), c1(set.u[1]), c2(set.u[2]);
    const Law<I> Lc = law_at<I>(P, t, c0, c1, c2, dhat);
    mv.varpi_c = varpi<I>(P, Lc.e2, Lc.ubar, th.rho);
    for (int j = 0; j < 3; ++j) {
      I acc(0.0);
      for (int i = 0; i < 3; ++i) acc += vg.d[i] * I(set.A(i, j));
      mv.varpi_row[j] = acc;
    }
    mv.ok = true;
    const I diff = vg.v - X[2];
    const bool s1_ok = diff.lower() > 0.0 || diff.upper()<0.0, s2_ok = X[2].lower()> 0.0 || X[2].upper() < 0.0;
    if (s1_ok && s2_ok) {
      const I s1(diff.lower() > 0.0 ? 1.0 : -1.0), s2(X[2].lower() > 0.0 ? 1.0 : -1.0);
      I cond = s1 * (mv.varpi_c - c2) - th.rho * s2 * c2 - th.h;
      std::array<I, 3> grad{};
      for (int i = 0; i < 3; ++i) grad[i] = s1 * vg.d[i];
      grad[2] = grad[2] - s1 - th.rho * s2;
      for (int j = 0; j < 3; ++j) {
        I acc(0.0);
        for (int i = 0; i < 3; ++i) acc += grad[i] * I(set.A(i, j));
        cond += acc * set.r[j];
      }
      mv.cond = cond;
      mv.cond_ok = true;
    }
  } catch (const std::domain_error&) {
    mv.ok = false;
  }
  return mv;
}

/// The event's reset (x1, x2, u) -> (x1, x2, varpi(x1, x2, u)) on the Lohner set in mean-value form,
/// re-wrapped by Lohner's QR step so that u keeps its correlation with the state. False (set
/// unchanged) where the mean-value form is not available or no tighter than the plain box.
bool reset(LohnerSet<3>& set, const MeanValue& mv, const I& vp) {
  if (!mv.ok) return false;
  IVec<3> z{I(set.u[0]), I(set.u[1]), mv.varpi_c};
  typename Lohner<3>::IMat M{};
  for (int j = 0; j < 3; ++j) {
    M[0][j] = I(set.A(0, j));
    M[1][j] = I(set.A(1, j));
    M[2][j] = mv.varpi_row[j];
  }
  IVec<3> hull;
  LohnerSet<3> next = set;
  if (!Lohner<3>::rewrap(next, z, M, hull)) return false;
  if (!(ia::width(hull[2]) < ia::width(vp))) return false;
  set = next;
  return true;
}

constexpr int kMaxHalvings = 12;     // a plant step is split down to Ts / substeps / 4096 at most
constexpr double kMaxApriori = 0.5;  // widest a-priori box of x1, x2 a step is accepted with

double max_width(const IVec<3>& x) {
  return std::max(ia::width(x[0]), ia::width(x[1]));
}

/// The four barrier margins kb1 - e1, e1 + ka1, kb2 - e2, e2 + ka2 over a box of the state at
/// the times T (e2 = x2 - alpha_1(x1, T): only where e1 is proved inside its barrier, else the e2
/// margins are unknown, [-inf, inf]).
struct Margins {
  I e1{0.0}, e2{0.0};
  std::array<I, 4> m{};
  bool e2_known = false;
  I min1() const { return ia::min(m[0], m[1]); }
  I min2() const { return ia::min(m[2], m[3]); }
};
const char* const kBarrierNames[4] = {"kb1 - e1", "e1 + ka1", "kb2 - e2", "e2 + ka2"};

Margins margins(const Params& P, const I& x1, const I& x2, const I& T) {
  Margins M;
  M.e1 = x1 - ia::sin(T);
  M.m[0] = P.kb1 - M.e1;
  M.m[1] = M.e1 + P.ka1;
  const I whole(-HUGE_VAL, HUGE_VAL);
  M.m[2] = M.m[3] = M.e2 = whole;
  if (M.m[0].lower() > 0.0 && M.m[1].lower() > 0.0) {
    try {
      const I a = alpha1<I>(P, TS<I>(x1), TS<I>(ia::sin(T)), TS<I>(ia::cos(T)))[0];
      M.e2 = ia::checked(x2 - a);
      M.m[2] = P.kb2 - M.e2;
      M.m[3] = M.e2 + P.ka2;
      M.e2_known = true;
    } catch (const std::exception&) {
      M.m[2] = M.m[3] = M.e2 = whole;
    }
  }
  return M;
}
/// The first margin proved negative (upper bound < 0), or -1.
int violated(const Margins& M) {
  for (int b = 0; b < 4; ++b)
    if (M.m[b].upper() < 0.0) return b;
  return -1;
}

}  // namespace

std::string uncertifiable_key(const sim::Scenario& s, bool require_sampled) {
  if (s.example != sim::Example::numerical && s.example != sim::Example::robot_arm)
    return "example = " + sim::to_string(s.example);
  if (s.trigger.mode != sim::TriggerMode::aetm && s.trigger.mode != sim::TriggerMode::fixed)
    return "trigger.mode = " + sim::to_string(s.trigger.mode);
  if (require_sampled && s.sim.monitor != sim::Monitor::sampled)
    return "sim.monitor = " + sim::to_string(s.sim.monitor);
  // read by the certified loop (make_params, the initial state, Ts, the monitoring checked above)
  static const char* const modelled[] = {
      "barrier.ka1",     "barrier.kb1",     "barrier.ka2",     "barrier.kb2",     "control.k11",
      "control.k12",     "control.k21",     "control.k22",     "control.v",       "control.w",
      "observer.kd",     "observer.c1",     "observer.c2",     "observer.iota",   "observer.varsigma",
      "trigger.mode",    "trigger.rho",     "trigger.h",       "trigger.kappa",   "trigger.lambda1",
      "trigger.lambda2", "trigger.lambda3", "trigger.lambda4", "trigger.epsilon", "trigger.Phi",
      "disturbance.a1",  "disturbance.w1",  "disturbance.a2",  "disturbance.w2",  "init.x1",
      "init.x2",         "init.dhat",       "sim.Ts",          "sim.monitor",     "plant.f1_scale",
      "plant.g1_scale",  "plant.f2_scale",  "plant.g2_scale",  "plant.J",         "plant.B",
      "plant.mgl"};
  // irrelevant to the certified loop: the simulator's numerics and guards, the baselines' and
  // the higher orders' and the motor-arm's parameters (n = 2), the implementable observer's gain
  auto irrelevant = [](const std::string& k) {
    static const char* const prefixes[] = {
        "sim.", "rbfnn.", "fteso.", "init.e", "observer.l", "trigger.allow_zero_threshold", "plant.motor_"};
    for (const char* p : prefixes)
      if (k.rfind(p, 0) == 0) return true;
    for (const char* hi : {"barrier.ka", "barrier.kb", "control.k"}) {
      const std::string h(hi);
      if (k.rfind(h, 0) == 0 && k.size() > h.size() && k[h.size()] >= '3' && k[h.size()] <= '9') return true;
    }
    return false;
  };
  // by key (a design's own keys are listed only under it, so the two lists need not align)
  std::map<std::string, std::string> base;
  for (auto& kv : sim::key_values(sim::default_scenario(s.example))) base.insert(std::move(kv));
  for (const auto& [k, v] : sim::key_values(s)) {
    bool known = false;
    for (const char* m : modelled) known = known || k == m;
    if (known || irrelevant(k)) continue;
    const auto it = base.find(k);
    if (it == base.end() || it->second != v) return k + " = " + v;
  }
  return "";
}

CertifyResult certify_example(sim::Example example, const CertifyOptions& o) {
  sim::Scenario s = sim::default_scenario(example);
  s.trigger.mode = o.trigger;
  return certify_scenario(s, o);
}

CertifyResult certify_numerical(const CertifyOptions& o) {
  return certify_example(sim::Example::numerical, o);
}

namespace {
CertifyResult certify_from(const sim::Scenario& s, const CertifyOptions& o, const Params& P, const I& x1_0,
                           const I& x2_0, const I& dhat_0);
}  // namespace

CertifyResult certify_scenario(const sim::Scenario& s, const CertifyOptions& o) {
  const Params P = make_params(s);
  return certify_from(s, o, P, enc(s.init.x1), enc(s.init.x2), enc(s.init.dhat));
}

std::array<ia::Interval, 2> initial_errors(const sim::Scenario& s) {
  const Params P = make_params(s);
  const I x1 = enc(s.init.x1);
  const I a = alpha1<I>(P, TS<I>(x1), TS<I>(I(0.0)), TS<I>(I(1.0)))[0];
  return {x1, ia::checked(enc(s.init.x2) - a)};
}

CertifyResult certify_initial_box(const sim::Scenario& s, const CertifyOptions& o, const ia::Interval& e1,
                                  const ia::Interval& e2, const ia::Interval& dhat) {
  const Params P = make_params(s);
  // x_d(0) = sin 0 = 0: x1(0) = e1(0); x2(0) = alpha_1(x1(0), 0) + e2(0) over the whole box (the
  // sweep's map, montecarlo/sim_model.cpp, in intervals)
  const I x1 = e1;
  const I a = alpha1<I>(P, TS<I>(x1), TS<I>(I(0.0)), TS<I>(I(1.0)))[0];
  return certify_from(s, o, P, x1, ia::checked(a + e2), dhat);
}

namespace {
CertifyResult certify_from(const sim::Scenario& s, const CertifyOptions& o, const Params& P, const I& x1_0,
                           const I& x2_0, const I& dhat_0) {
  const PlantRhs rhs{&P};
  LohnerOptions lo;
  lo.order = o.order;
  const Lohner<3> lohner(lo);
  auto set = LohnerSet<3>::box({x1_0, x2_0, I(0.0)});  // u = 0 before t = 0
  I dtilde = dist(P, I(0.0)) - dhat_0;                 // d(0) - d_hat(0)
  const long K = static_cast<long>(std::ceil(o.t_end / s.sim.Ts - 1e-9));
  const I hs = P.Ts / I(static_cast<double>(o.substeps));
  const I ho = P.Ts / I(static_cast<double>(o.observer_substeps));
  CertifyResult R;
  R.min_margin_e1 = R.min_margin_e2 = HUGE_VAL;
  auto stop = [&](long k, const char* cause, const std::string& detail) {
    R.stop_sample = k;
    R.stop_t = ia::median(I(static_cast<double>(k)) * P.Ts);
    R.stop_cause = cause;
    R.stop_detail = detail;
  };
  auto margins_text = [](const Margins& M) {
    return "e1 margin " + ia::to_string(M.min1()) + ", e2 margin " + ia::to_string(M.min2());
  };
  // After the first step whose margins are not proved positive (the first undecided margin,
  // `undecided`), safety is no longer certified (the horizon ends before that period), but the
  // loop goes on while every decision is decided, to prove a violation later: a margin whose
  // upper bound is < 0 at some instant.
  bool undecided = false;
  std::string undecided_detail;
  long undecided_sample = -1;
  auto prove = [&](long k, const I& T, const Margins& M, int b) {
    R.violation_proved = true;
    R.violation = {k, T, kBarrierNames[b], M.m[static_cast<std::size_t>(b)]};
    stop(k, "barrier_violated",
         std::string(kBarrierNames[b]) + " in " + ia::to_string(M.m[static_cast<std::size_t>(b)]) + " at t in " +
             ia::to_string(T));
  };
  for (long k = 0; k < K; ++k) {
    const I t = I(static_cast<double>(k)) * P.Ts;
    IVec<3> X = set.hull();
    R.max_width_x = std::max(R.max_width_x, max_width(X));
    if (max_width(X) > o.max_width) {
      stop(k, "width_blow_up",
           "state enclosure wider than max_width " + ia::to_string(X[0]) + ", " + ia::to_string(X[1]));
      break;
    }
    if (undecided) {  // the barrier at the sampling instant itself: the law needs e1, e2 inside
      const Margins M = margins(P, X[0], X[1], t);
      if (const int b = violated(M); b >= 0) {
        prove(k, t, M, b);
        break;
      }
      if (!(M.min1().lower() > 0.0) || !(M.min2().lower() > 0.0)) {
        stop(undecided_sample, "barrier_margin_undecided",
             undecided_detail + "; at sample " + std::to_string(k) + " " + margins_text(M));
        break;
      }
    }
    const I dhat = dist(P, t) - dtilde;
    const I e1 = X[0] - ia::sin(t);
    if (ia::zero_in(e1)) {
      stop(k, "e1_contains_zero", "e1 in " + ia::to_string(e1) + ": alpha_1' is unbounded at e1 = 0");
      break;
    }
    const Law<I> L = law_at<I>(P, t, X[0], X[1], X[2], dhat);
    const Thresholds th = thresholds(P, L);
    const I vp = varpi<I>(P, L.e2, L.ubar, th.rho);
    I cond = ia::abs(vp - X[2]) - (th.rho * ia::abs(X[2]) + th.h);
    const MeanValue mv = mean_value(P, t, set, X, dhat, th);
    if (mv.cond_ok && boost::numeric::overlap(cond, mv.cond)) cond = ia::intersect(cond, mv.cond);
    const bool fire = k == 0 || cond.lower() >= 0.0;
    if (!fire && !(cond.upper() < 0.0)) {
      R.stop_condition = cond;
      stop(k, "undecided_trigger", "trigger condition in " + ia::to_string(cond));
      break;
    }
    SampleBox box{k, X[0], X[1], X[2], dtilde, L.e1, L.e2, L.e1, L.e2};
    if (fire) {
      if (!reset(set, mv, vp)) set = LohnerSet<3>::box({X[0], X[1], vp});
      R.events.push_back({k, ia::median(t), set.hull()[2]});
    }
    bool ok = true;
    // Each of the period's `substeps` steps is tried whole; a step that fails, or whose end set is
    // much wider than its start set (a Taylor series that does not converge over h: after a
    // large u, x2' ~ 1e4), is halved, up to kMaxHalvings times. Every accepted piece is a sound
    // step; the choice only costs or saves width.
    struct Piece {
      I t0, h;
      int depth;
    };
    std::vector<Piece> todo;
    for (int i = o.substeps - 1; i >= 0; --i) todo.push_back({t + I(static_cast<double>(i)) * hs, hs, 0});
    while (ok && !todo.empty()) {
      const Piece pc = todo.back();
      todo.pop_back();
      LohnerStep<3> st;
      LohnerSet<3> trial = set;
      std::string why = "a-priori enclosure not verified";
      try {
        st = lohner.step(rhs, trial, pc.t0, pc.h);
      } catch (const std::exception& e) {  // an unbounded enclosure (an overflow of the series)
        st.ok = false;
        why = std::string("enclosure not finite: ") + e.what();
      }
      const IVec<3> H0 = set.hull(), H1 = trial.hull();
      // the a-priori box of x1, x2 at most kMaxApriori wide: sin and cos of it, hence the Taylor
      // remainder, stay small (after an event with |u| ~ 1e4 a whole substep sweeps x2 over many
      // radians); and no component more than 100 times wider than before the step (an overflow)
      bool accept = st.ok && ia::width(st.apriori[0]) <= kMaxApriori && ia::width(st.apriori[1]) <= kMaxApriori;
      for (int c = 0; c < 3; ++c)  // u too: it is constant, but its hull can grow with the wrapping
        accept = accept && ia::width(H1[c]) <=
                               std::max(100.0 * ia::width(H0[c]),
                                        1e-6 * (1.0 + std::max(std::fabs(H0[c].lower()), std::fabs(H0[c].upper()))));
      if (!accept && pc.depth < kMaxHalvings) {
        const I h2 = pc.h / I(2.0);
        todo.push_back({pc.t0 + h2, h2, pc.depth + 1});
        todo.push_back({pc.t0, h2, pc.depth + 1});
        continue;
      }
      if (!st.ok) {
        stop(k, "integrator_failed",
             why + " on a step of " + ia::to_string(pc.h) + " s from t in " + ia::to_string(pc.t0) + " (u in " +
                 ia::to_string(set.hull()[2]) + ")");
        ok = false;
        break;
      }
      set = trial;
      const I T = pc.t0 + I(0.0, pc.h.upper());
      const Margins W = margins(P, st.whole[0], st.whole[1], T);  // over the whole step
      box.e1_period = ia::hull(box.e1_period, W.e1);
      box.e2_period = ia::hull(box.e2_period, W.e2);
      if (!undecided) {
        R.min_margin_e1 = std::min(R.min_margin_e1, W.min1().lower());
        R.min_margin_e2 = std::min(R.min_margin_e2, W.min2().lower());
      }
      if (W.min1().lower() > 0.0 && W.min2().lower() > 0.0) continue;
      if (const int b = violated(W); b >= 0) {  // negative over the whole step
        prove(k, T, W, b);
        ok = false;
        break;
      }
      const I te = pc.t0 + pc.h;  // the step's end instant: the end set, tighter than the whole step
      const IVec<3> E = set.hull();
      const Margins M = margins(P, E[0], E[1], te);
      if (const int b = violated(M); b >= 0) {
        prove(k, te, M, b);
        ok = false;
        break;
      }
      if (!undecided) {
        undecided = true;
        undecided_sample = k;
        undecided_detail = "from t in " + ia::to_string(T) + ": " + margins_text(W);
      }
    }
    R.tube.push_back(box);  // a period cut short by a stop: its ranges up to the stop
    if (!ok) break;
    for (int j = 0; j < o.observer_substeps; ++j)
      dtilde = observer_step(P, dtilde, t + I(static_cast<double>(j)) * ho, ho);
    R.samples = k + 1;
    R.decided_until = (I(static_cast<double>(k + 1)) * P.Ts).lower();
    if (undecided) continue;
    R.horizon = R.decided_until;
    const IVec<3> Y = set.hull();
    R.x1 = Y[0];
    R.x2 = Y[1];
    R.u = Y[2];
    R.dtilde = dtilde;
  }
  if (undecided && R.stop_cause.empty())
    stop(undecided_sample, "barrier_margin_undecided", undecided_detail + " (no violation proved before t_end)");
  R.reached_t_end = R.stop_cause.empty();
  if (R.reached_t_end) R.horizon = R.decided_until = o.t_end;
  return R;
}
}  // namespace

std::vector<BoxLeaf> certify_boxes(const sim::Scenario& s, const CertifyOptions& o, const BoxOptions& b) {
  struct Todo {
    I e1, e2;
    int depth;
  };
  std::vector<BoxLeaf> leaves;
  std::deque<Todo> todo{{b.e1, b.e2, 0}};  // breadth first, lower half first: a deterministic order
  const double w1 = ia::width(b.e1), w2 = ia::width(b.e2);
  long certified = 0;
  while (!todo.empty()) {
    const Todo t = todo.front();
    todo.pop_front();
    BoxLeaf leaf{t.e1, t.e2, t.depth, BoxOutcome::undecided, "", "", 0.0};
    CertifyResult r;
    ++certified;
    try {
      r = certify_initial_box(s, o, t.e1, t.e2, b.dhat);
    } catch (const std::exception& e) {  // alpha_1 undefined over the box (e1 at its barrier)
      r.stop_cause = "initial_state_not_enclosed";
      r.stop_detail = e.what();
    }
    leaf.horizon = r.horizon;
    leaf.cause = r.stop_cause;
    leaf.detail = r.stop_detail;
    if (r.violation_proved) {
      leaf.outcome = BoxOutcome::violating;
    } else if (r.reached_t_end) {
      leaf.outcome = BoxOutcome::safe;
    } else if (t.depth < b.max_depth && certified + static_cast<long>(todo.size()) + 2 <= b.max_boxes) {
      // split the side that is wider relative to the whole box's
      const bool cut1 = w2 <= 0.0 || (w1 > 0.0 && ia::width(t.e1) / w1 >= ia::width(t.e2) / w2);
      const I& c = cut1 ? t.e1 : t.e2;
      const double m = ia::median(c);
      const I lo(c.lower(), m), hi(m, c.upper());
      todo.push_back(cut1 ? Todo{lo, t.e2, t.depth + 1} : Todo{t.e1, lo, t.depth + 1});
      todo.push_back(cut1 ? Todo{hi, t.e2, t.depth + 1} : Todo{t.e1, hi, t.depth + 1});
      continue;
    }
    leaves.push_back(leaf);
  }
  return leaves;
}

}  // namespace ftaudit::lemmas::reach
