#pragma once
// Inputs of the settling-time bounds (Lemma 1, Theorems 1-2 of Zhang et al.,
// Actuators 2025, 14, 231): the scenario of src/scenario/scenario.hpp is the source of
// truth for every parameter the bounds share with the closed loop, so
// `--set key=value` means the same in `ftaudit simulate` and `ftaudit bounds`.
//
// Each parameter enters the bounds as an interval:
//   * a point value d (a scenario double) as enclose_decimal(shortest(d)), the
//     enclosure of the shortest decimal that round-trips to d: it contains both
//     the double the closed loop uses and the decimal the paper prints (0.7);
//   * `--set key=[lo,hi]` as hull(enclose_decimal(lo), enclose_decimal(hi)); the
//     scenario receives the midpoint, and both endpoints are validated by the
//     scenario's own range checks before any work;
//   * the frequencies w1, w2 of d(t) at their defaults as exactly 0.4 pi, 0.7 pi.
// Keys only the bounds use (defaults in parentheses):
//   bounds.young_eps (0.5)     fraction of each observer gain spent on |dt| D1
//   bounds.barrier_frac (0.9)  rho is bounded over |e_n| <= barrier_frac k_n
//   lemma1.gamma1 (1), lemma1.gamma2 (1), lemma1.alpha (0.5), lemma1.beta (2),
//   lemma1.vartheta (0.1)      the stand-alone instance reported as id lemma1*
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lemmas/bounds/disturbance_rate.hpp"
#include "lemmas/bounds/theorem1.hpp"
#include "lemmas/bounds/theorem2.hpp"
#include "lemmas/interval/interval.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::lemmas::bounds {

/// Orders n accepted by `ftaudit bounds --n` (Theorem 2 for an n-th order system).
inline constexpr int kMinBoundsOrder = 2;
inline constexpr int kMaxBoundsOrder = 16;

struct BoundInputs {
  sim::Scenario scenario;                         // point values (closed loop)
  int n = 2;                                      // order of Theorem 2 (steps 1..n); see controller_params
  std::map<std::string, ia::Interval> intervals;  // keys given as [lo,hi] and bounds-only keys
  std::map<std::string, std::string> given;       // every --set as typed
};

/// "[lo,hi]" -> {lo, hi} texts; anything else -> nullopt-like empty pair flag.
bool parse_bracket(std::string_view text, std::string& lo, std::string& hi);

/// Scenario default for `ex` with the given `key=value` settings applied (point
/// or [lo,hi]). Throws InvalidParameter for an unknown key, an unparsable value,
/// an interval on a key that cannot take one, or a value out of range.
BoundInputs make_inputs(sim::Example ex, const std::vector<std::pair<std::string, std::string>>& sets);

/// The order n as typed ("3"): digits only, in [kMinBoundsOrder, kMaxBoundsOrder]; otherwise
/// InvalidParameter naming `field`, the text as typed and the range.
int parse_bounds_order(const std::string& field, const std::string& text);

/// Interval of one parameter (scenario key or bounds-only key).
ia::Interval param(const BoundInputs& in, const std::string& key);

/// Keys that accept an interval value.
const std::vector<std::string>& interval_keys();

/// What `ftaudit bounds` computes from its inputs, and so which keys it reads.
enum class BoundsOutput {
  report,       // Lemma 1, Theorems 1-2 at order in.n (the default, --json, --table)
  n_table,      // --n-table: gamma1, gamma2 and T of eqs. 66-68 over n = 2..16 and r = 1, 2
  closed_loop,  // --simulate: the report and the reference closed loop of order 2
};

/// Why `what` never reads `key` for `in` ("" when it reads it), from the formulas of
/// theorem1.hpp and theorem2.hpp and the parameter functions below:
///   * the report: the FTDO's observer.kd, c1, c2, iota, varsigma, the disturbance and
///     sim.t_end (D1 over [0, max(t_end, 20 s)]), bounds.young_eps; the gains control.k11 ...
///     k22, v, w, r and the steps 3..min(n, 6) (control.k{i}1, k{i}2); the barriers ka1, kb1,
///     ka2, kb2 and, for 3 <= n <= 6, barrier.ka{n}, kb{n} (rho is over the last step);
///     trigger.kappa, the mode and its h (trigger.h, or lambda3, lambda4, epsilon under aetm);
///     plant.g2_scale, plant.J on the robot-arm; bounds.barrier_frac, lemma1.*;
///   * the n-table: the gains of every step (k11 ... k62) and v, w only (it sets r itself);
///   * the closed loop: the report's keys and every key the closed loop reads
///     (sim::unread_by_the_loop).
std::string why_bounds_unread(const BoundInputs& in, BoundsOutput what, std::string_view key);

/// The disturbance seen by the observer: the scenario's d(t) (the arm sees d/J,
/// applied in observer_params) over [0, max(sim.t_end, 20 s)].
DisturbanceSpec disturbance_spec(const BoundInputs& in);

/// D1 of the observer's disturbance (robot arm: sup|d'|/J), enclosed.
ia::Interval observer_D1(const BoundInputs& in, RateEnclosure* detail = nullptr);

ObserverParams<ia::Interval> observer_params(const BoundInputs& in, const ia::Interval& D1);

/// g_nM: numerical example g2 = g2_scale (1 + 0.2 sin x2 + 0.4 cos x2) <= g2_scale (1 + sqrt(0.2));
/// robot arm g2 = g2_scale / J.
ia::Interval gn_max(const BoundInputs& in);

/// h used in rho: trigger mode fixed/ttm -> trigger.h; aetm -> max(lambda3, lambda4) * max(eps, 1/eps)
/// (covers h = lambda eps^(+-1) of eq. 49 whichever branch is active).
ia::Interval trigger_h_bound(const BoundInputs& in);

/// Theorem 2's parameters at order in.n. Steps 1, 2: control.k11, k12, k21, k22. A step i >= 3
/// takes control.k{i}1, k{i}2 when given by --set (i <= 6, the scenario's keys) and otherwise the
/// paper's step-2 gains k21, k22 (the design of Section 3.3 repeats step 2 for i = 3..n-1 and the
/// paper gives gains for n = 2 only). rho is taken over the last step: barrier.ka{n}, kb{n} when
/// given (n <= 6), otherwise ka2, kb2, and g_nM of the example's g_2 (the last step's input gain).
ControllerParams<ia::Interval> controller_params(const BoundInputs& in, const ia::Interval& dtilde_bound);

Lemma1Constants<ia::Interval> lemma1_params(const BoundInputs& in);

}  // namespace ftaudit::lemmas::bounds
