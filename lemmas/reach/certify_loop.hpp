#pragma once
// The sampled closed loop of the numerical example (Sec. 4.1, n = 2), enclosed.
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
// (src/model/example_formulas.hpp) on interval Taylor series; the control law, the thresholds,
// varpi and the trigger condition are evaluated in interval arithmetic here (the simulator's
// law branches on signs, which an interval cannot do).
// FTDO: the error d~ = d - d_hat of the literal observer obeys the scalar ODE
//   d~' = d'(t) - kd (c1 sig^iota(d~) + c2 sig^varsigma(d~)),
// non-Lipschitz at 0 but non-increasing in d~, so solutions are unique forward in time and the
// comparison principle holds; it is enclosed step by step between a sub- and a super-solution
// (certify_loop.cpp, observer_step).
#include <string>
#include <vector>

#include "lemmas/interval/interval.hpp"
#include "src/model/params.hpp"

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

/// The enclosure of the state at one sample, before its decision (x1, x2, the held u, d~).
struct SampleBox {
  long sample;
  ia::Interval x1, x2, u, dtilde;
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
  std::vector<CertifiedEvent> events;
  std::vector<SampleBox> tube;                         // every decided sample
  double min_margin_e1 = 0.0, min_margin_e2 = 0.0;     // lower bounds over [0, horizon]
  ia::Interval x1{0.0}, x2{0.0}, u{0.0}, dtilde{0.0};  // at the horizon
  double max_width_x = 0.0;                            // widest x enclosure met
};

/// Certifies the sampled loop of the numerical example from its default scenario.
CertifyResult certify_numerical(const CertifyOptions& o);

}  // namespace ftaudit::lemmas::reach
