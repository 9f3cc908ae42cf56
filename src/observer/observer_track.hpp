#pragma once
// The literal FTDO (eq. 18) integrated on its own, as CVODE's dense output.
//
//   d_hat' = kd ( c1 sig^iota(d~) + c2 sig^varsigma(d~) ),   d~ = d - d_hat,
//
// depends only on the known disturbance d(t) and on d_hat(0): neither the plant
// state nor the held input u enters it (the paper's simulation must have fed it
// the true d). So it needs no restart at the control events, and the plant's
// integrator, which is restarted at every event, need not carry its stiff,
// non-Lipschitz dynamics (6 473 of the coupled loop's steps).
//
// State: d~ itself, d~' = d'(t) - kd phi2(d~), so that the exactly known part d(t)
// of d_hat = d(t) - d~ is not integrated. The local error test is the one of the
// coupled loop on d_hat (a user error-weight function, CVodeWFtolerances):
//   w = 1 / (rtol |d(t) - d~| + atol),
// and an error in d~ is, with the opposite sign, the same error in d_hat.
// Newton: exact Jacobian -kd phi2'(d~) (capped as in Observer::dphi2), refreshed
// at every step because it varies like |d~|^{iota-1} (docs/performance.md).
//
// Two integrators (sim.observer_solver; ftdo_steppers.hpp), the steps stored as polynomials
// (piecewise_poly.hpp):
//  - cvode: CVODE BDF. Every accepted step n stores CVODE's interpolating polynomial on
//    [t_{n-1}, t_n] (CVodeGetDky, k = 0..q at t_n), so d_hat(t) is exactly what CVodeGetDky
//    would return for CVODE's own observer solution.
//  - radau5: Radau IIA of order 5 for this one scalar equation (src/solvers/radau5_scalar.hpp),
//    Newton in s = sig^iota(d~), where F = d' - kd (c1 s + c2 sig^{varsigma/iota}(s)) is smooth
//    although d~' is not Lipschitz in d~ at 0. Each step stores the collocation cubic of s, and
//    d~(t) = sig^{1/iota}(s(t)): s is smooth through a zero of d~ (there d~ ~ sig^{1/iota}(d'/(kd
//    c1))), where a cubic in d~ itself is not accurate. A step is accepted only if RADAU5's error
//    estimate and the gap between the two cubics (of d~ and of s) are both below one local
//    tolerance (w above). Measured against CVODE at rtol 1e-12 (docs/performance.md): 10-20x
//    fewer steps than cvode and a smaller error at the same rtol.
// Integration advances on demand (ensure(t)); queries must lie in [0, reached()].
//
// Splice (sim.observer_splice, for sweeps): the error dynamics d~' = d'(t) - kd phi2(d~)
// have a right-hand side that is non-increasing in d~ (phi2 is increasing), so for any
// two solutions d/dt |d~_a - d~_b| = -kd |phi2(d~_a) - phi2(d~_b)| <= 0: they never
// separate, and they cannot cross. A track given a reference (the solution from d~(0) = 0
// with the same d, observer gains and tolerances, integrated once and shared) stops
// integrating at the first step end t_s where |d~(t_s) - d~_ref(t_s)| <= rtol |d_hat| + atol,
// one local tolerance, and answers every t > t_s from the reference. The hand-over
// adds at most that one tolerance to the error, and it does not grow afterwards.
// The result depends only on the scenario: a reference is a deterministic function of
// (d, gains, tolerances, t_end), so a cached one (reference_cache.hpp) and a fresh one give
// the same bits.
// Feed (RunOptions::threads = 2): a track may take its steps, in order, from an identically
// constructed track integrating on another thread instead of integrating them itself.
#include <array>
#include <memory>
#include <string>

#include <sundials/sundials_context.h>

#include "src/control/observer.hpp"
#include "src/model/params.hpp"
#include "src/model/plant.hpp"
#include "src/observer/ftdo_steppers.hpp"
#include "src/observer/piecewise_poly.hpp"

namespace ftaudit::sim {

class ObserverTrack {
 public:
  struct Tuning {
    ObserverSolver solver = ObserverSolver::cvode;
    long lsetup_frequency = 1;      // cvode: CVodeSetLSetupFrequency (CVODE default 20)
    double nonlin_conv_coef = 0.1;  // cvode: CVodeSetNonlinConvCoef (CVODE default 0.1)
  };
  struct Settings {
    double dhat0 = 0.0;  // d_hat(0)
    double rtol = 0.0, atol = 0.0;
    double t_end = 0.0;
    long max_steps = 1;  // steps in total (at least 1 is allowed)
    Tuning tuning{};
  };
  ObserverTrack(SUNContext ctx, const Observer& obs, const Plant& truth, const Settings& s);
  ObserverTrack(const ObserverTrack&) = delete;
  ObserverTrack& operator=(const ObserverTrack&) = delete;
  ~ObserverTrack();

  /// Integrates until reached() >= min(t, t_end). false on a CVODE failure (see code(), message()).
  bool ensure(double t);
  /// d~(t) and d_hat(t) = d(t) - d~(t) for 0 <= t <= reached().
  double dtilde(double t) const {
    return spliced() && t > poly_.back() ? ref_->eval(t, ref_cursor_) : eval(t, cursor_);
  }
  double dhat(double t) const { return p_.truth.d(t) - dtilde(t); }
  double reached() const { return spliced() ? p_.t_end : (poly_.empty() ? 0.0 : poly_.back()); }
  /// The stored polynomial at t with a caller-owned cursor (thread-safe on a const track).
  double eval(double t, std::size_t& cursor) const;

  /// Hands over to ref (same d, gains, tolerances, t_end; fully integrated) once the
  /// two solutions agree to one local tolerance (see the header comment).
  void set_reference(std::shared_ptr<const ObserverTrack> ref) { ref_ = std::move(ref); }
  bool spliced() const { return splice_t_ >= 0.0; }
  double splice_time() const { return splice_t_; }
  /// Frees the integrator once the track is complete (the polynomials stay).
  void release_solver();

  /// One stored step, as an integrating track hands it to a fed one (RunOptions::threads = 2:
  /// the FTDO integrated on the second thread): its end time, its polynomial's coefficients,
  /// the right-hand-side evaluations so far; or, code != 0, the integration's failure.
  struct StepRecord {
    double t = 0.0;
    std::array<double, 6> c{};  // cvode: order <= 5; radau5: the cubic
    int nc = 0;
    int code = 0;
    long rhs_evals = 0;
  };
  /// The last stored step of this (integrating) track.
  StepRecord last_step() const;
  /// Where a fed track takes its steps from, in order.
  struct Feed {
    virtual StepRecord next() = 0;              // blocks until the next step is there
    virtual std::string failure_message() = 0;  // after a record with code != 0
    virtual ~Feed() = default;
  };
  /// From now on ensure() takes its steps from feed instead of integrating them. The feed
  /// must give the steps an identically constructed track integrates (no reference: no
  /// splice), so that every query, count and failure is the same as without it.
  void feed_from(Feed* feed);

  int code() const { return code_; }
  /// code() by name: CVODE's (CV_TOO_MUCH_WORK, ...) or RADAU5_* numbered as CVODE's.
  std::string code_name() const;
  const std::string& message() const { return msg_; }
  ObserverSolver solver() const { return solver_; }
  long steps() const { return poly_.steps(); }
  long rhs_evals() const { return rhs_evals_; }

 private:
  bool advance_fed(double& tn);
  Feed* feed_ = nullptr;

  ObserverSolver solver_;
  FtdoProblem p_;                             // what the steppers integrate (max_steps >= 1)
  std::unique_ptr<FtdoCvodeStepper> cvode_;   // refers to p_
  std::unique_ptr<FtdoRadau5Stepper> radau_;  // has its own copy
  double s_exp_ = 1.0;                        // radau5: d~ = sig^{s_exp_}(stored polynomial), s_exp_ = 1/iota; cvode: 1

  int code_ = 0;
  std::string msg_;
  long rhs_evals_ = 0;
  PiecewisePoly poly_;
  mutable std::size_t cursor_ = 0, ref_cursor_ = 0;
  std::shared_ptr<const ObserverTrack> ref_;
  double splice_t_ = -1.0;
};

}  // namespace ftaudit::sim
