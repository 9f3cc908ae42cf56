#pragma once
// The sampled closed loop of the numerical example (Sec. 4.1) and of the single-link arm
// (Sec. 4.2), n = 2, enclosed.
//
// What is proved (docs/certify.md). For the paper's initial state, every trajectory of the
// sampled-data loop (trigger checked at t_k = k Ts, u held between samples) whose parameters lie
// in their enclosures satisfies, on [0, horizon]:
//   * the barrier constraints -ka1 < e1 < kb1, -ka2 < e2 < kb2 at every instant (each whole
//     step's range of e1, e2 is enclosed and its margins are proved positive);
//   * the trigger decision at every sample up to the horizon is the reported one (fires / holds
//     for every state of the enclosure), hence the event count and instants are the reported ones.
// Certification stops at the first sample where a decision is undecided (the condition's
// enclosure contains 0), where e1's enclosure contains 0 (alpha_1' = d/dt alpha_1 is unbounded
// there: sig^{0.7} is not differentiable at 0), where a barrier margin is undecided, or where
// the integrator fails or the widths exceed the limit.
// Parameters: every scenario double p is enclosed as hull(p, decimal(shortest(p))), and the
// frequencies 0.4 pi, 0.7 pi as hull(double, 0.4 * [pi]): both the paper's decimal plant and the
// simulator's doubles are inside. The plant's f_i, g_i are the simulator's templates
// (src/model/example_formulas.hpp: f1_numerical, ..., f2_arm, g2_arm with enclosed J, B, mgl) on
// interval Taylor series, the truth's scaled by PlantParams::*_scale, the controller's model
// unscaled, as src/model/plant.hpp does; the arm's lumped disturbance is d / J. The control law, the thresholds,
// varpi and the trigger condition are evaluated in interval arithmetic here (the simulator's
// law branches on signs, which an interval cannot do).
// FTDO: the error d~ = d - d_hat of the literal observer obeys the scalar ODE
//   d~' = d'(t) - kd (c1 sig^iota(d~) + c2 sig^varsigma(d~)),
// non-Lipschitz at 0 but non-increasing in d~, so solutions are unique forward in time and the
// comparison principle holds; it is enclosed step by step between a sub- and a super-solution
// (certify_loop.cpp, observer_step).
#include <array>
#include <string>
#include <vector>

#include "lemmas/interval/interval.hpp"
#include "src/model/params.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::lemmas::reach {

struct CertifyOptions {
  double t_end = 1.0;
  sim::TriggerMode trigger = sim::TriggerMode::aetm;
  int order = 12;                // Taylor order of the plant integrator
  int substeps = 16;             // plant steps per sampling period
  int observer_substeps = 1000;  // FTDO comparison steps per sampling period
  double max_width = 1e-2;       // stop when a state's enclosure is wider
};

struct CertifiedEvent {
  long sample;
  double t;
  ia::Interval u;
};

/// The enclosure of the state at one sample, before its decision (x1, x2, the held u, d~), the
/// errors e1, e2 there, and the ranges of e1, e2 over the whole period [t_k, t_k + Ts] that follows
/// (the hull of the whole-step ranges: the tube).
struct SampleBox {
  long sample;
  ia::Interval x1, x2, u, dtilde;
  ia::Interval e1{0.0}, e2{0.0}, e1_period{0.0}, e2_period{0.0};
};

/// A proved barrier violation: over the time interval t (a sub-step's end instant, or a whole
/// sub-step, or a sampling instant), the margin of `barrier` (e.g. "kb1 - e1") is enclosed in
/// `margin`, whose upper bound is < 0.
struct Violation {
  long sample = -1;  // the sampling period [t_k, t_k + Ts] it lies in
  ia::Interval t{0.0};
  std::string barrier;
  ia::Interval margin{0.0};
};

struct CertifyResult {
  double horizon = 0.0;  // certified on [0, horizon]
  long samples = 0;      // sampling instants decided
  bool reached_t_end = false;
  std::string stop_cause;  // "" when t_end was reached
  std::string stop_detail;
  long stop_sample = -1;
  double stop_t = 0.0;               // the stop sample's instant k Ts (midpoint of its enclosure)
  ia::Interval stop_condition{0.0};  // the trigger condition's enclosure where undecided
  bool violation_proved = false;     // stop_cause "barrier_violated": see violation
  Violation violation;
  double decided_until = 0.0;  // decisions certified on [0, decided_until] (>= horizon: after an
                               // undecided margin the loop goes on, to prove a violation)
  std::vector<CertifiedEvent> events;
  std::vector<SampleBox> tube;                         // every decided sample
  double min_margin_e1 = 0.0, min_margin_e2 = 0.0;     // lower bounds over [0, horizon]
  ia::Interval x1{0.0}, x2{0.0}, u{0.0}, dtilde{0.0};  // at the horizon
  double max_width_x = 0.0;                            // widest x enclosure met
};

/// Certifies the sampled loop of `example` (numerical or robot_arm) from its default scenario
/// (trigger o.trigger).
CertifyResult certify_example(sim::Example example, const CertifyOptions& o);
/// certify_example(numerical, o).
CertifyResult certify_numerical(const CertifyOptions& o);

/// Certifies the sampled loop of the scenario s (numerical or robot-arm example, its parameters
/// and initial state; o.trigger is ignored: s.trigger.mode, aetm or fixed). Call
/// uncertifiable_key() first.
CertifyResult certify_scenario(const sim::Scenario& s, const CertifyOptions& o);

/// Certifies the loop of s from every initial state of the box e1(0) in e1, e2(0) in e2,
/// d_hat(0) in dhat (x1(0) = e1(0), x2(0) = alpha_1(x1(0), 0) + e2(0), the sweep's coordinates).
CertifyResult certify_initial_box(const sim::Scenario& s, const CertifyOptions& o, const ia::Interval& e1,
                                  const ia::Interval& e2, const ia::Interval& dhat);

/// The initial errors (e1(0), e2(0)) of s's initial state, enclosed (e2 = x2 - alpha_1(x1, 0)).
std::array<ia::Interval, 2> initial_errors(const sim::Scenario& s);

/// Box mode: adaptive bisection of a box of (e1(0), e2(0)) into boxes certified safe on [0, t_end]
/// (every trajectory from the box stays inside both barriers and every decision is decided),
/// certified violating (every trajectory from the box leaves a barrier: a margin's enclosure over
/// the whole box is < 0 at some instant), or undecided (a box whose certification stopped
/// otherwise is split in two across its relatively wider side, until max_depth or max_boxes
/// certifications). Deterministic order (breadth first, lower half first).
enum class BoxOutcome { safe, violating, undecided };
struct BoxOptions {
  ia::Interval e1{0.0}, e2{0.0}, dhat{0.0};
  int max_depth = 8;
  long max_boxes = 128;
};
struct BoxLeaf {
  ia::Interval e1, e2;
  int depth;
  BoxOutcome outcome;
  std::string cause, detail;  // the stop of its certification (undecided and violating boxes)
  double horizon;
};
std::vector<BoxLeaf> certify_boxes(const sim::Scenario& s, const CertifyOptions& o, const BoxOptions& b);

/// "" if the certified loop models s; else the first scenario key (with its value) whose value
/// the certifier does not model: another example (numerical and robot-arm are), design,
/// reference, the numerical example's sign flips, observer form, BLF
/// exponent r, trigger mode other than aetm | fixed, or monitoring other than sampled (when
/// require_sampled). Keys of the simulator's numerics (solver, tolerances, output grid, guards)
/// and of the baseline designs are irrelevant to the certified loop and are accepted.
std::string uncertifiable_key(const sim::Scenario& s, bool require_sampled);

}  // namespace ftaudit::lemmas::reach
