#pragma once
// The two integrators of the literal FTDO's error on its own (eq. 18 with d_hat = d - d~):
//
//   d~' = d'(t) - kd phi2(d~),   phi2(x) = c1 sig^iota(x) + c2 sig^varsigma(x),
//
// with the local error test of the coupled loop on d_hat, w = 1 / (rtol |d(t) - d~| + atol).
// Each takes one accepted step towards t_end per call and appends the step's polynomial to a
// PiecewisePoly (ObserverTrack, sim.observer_solver):
//  - FtdoCvodeStepper: CVODE BDF, user error weights (CVodeWFtolerances), Newton with the exact
//    Jacobian -kd phi2'(d~) (capped as in Observer::dphi2). Each step stores CVODE's
//    interpolating polynomial on [t_{n-1}, t_n] (CVodeGetDky, k = 0..q at t_n), so the stored
//    d~(t) is exactly what CVodeGetDky would return.
//  - FtdoRadau5Stepper: scalar Radau IIA(5) (src/solvers/radau5_scalar.hpp) with Newton in
//    s = sig^iota(d~), where F = d' - kd (c1 s + c2 sig^{varsigma/iota}(s)) is smooth although
//    d~' is not Lipschitz in d~ at 0. Each step stores the collocation cubic of s.
// Failures are codes numbered as CVODE's (CV_* for cvode, RADAU5_* for radau5).
#include <cmath>
#include <limits>
#include <string>

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include "src/control/observer.hpp"
#include "src/model/plant.hpp"
#include "src/observer/piecewise_poly.hpp"
#include "src/solvers/radau5_scalar.hpp"

namespace ftaudit::sim {

/// What both steppers integrate: the observer, the true plant's d(t), the tolerances.
struct FtdoProblem {
  Observer obs;
  Plant truth;
  double rtol = 0.0, atol = 0.0, t_end = 0.0;
  long max_steps = 1;  // >= 1
};

// Radau5's failures, numbered as CVODE's (ObserverTrack::code_name()).
inline constexpr int kRadauTooMuchWork = CV_TOO_MUCH_WORK, kRadauErrFailure = CV_ERR_FAILURE,
                     kRadauConvFailure = CV_CONV_FAILURE;

class FtdoCvodeStepper {
 public:
  /// CVODE BDF from d~(0) = y0; a failing set-up sets code (CV_*) and msg.
  FtdoCvodeStepper(SUNContext ctx, const FtdoProblem& p, double y0, long lsetup_frequency, double nonlin_conv_coef,
                   int& code, std::string& msg);
  FtdoCvodeStepper(const FtdoCvodeStepper&) = delete;
  FtdoCvodeStepper& operator=(const FtdoCvodeStepper&) = delete;
  ~FtdoCvodeStepper();

  /// One CV_ONE_STEP step, stored in poly; tn, yn: its end and d~ there. false: code, msg set.
  bool step(PiecewisePoly& poly, double& tn, double& yn, int& code, std::string& msg);
  long rhs_evals() const { return rhs_evals_; }

  // CVODE callbacks (public for the C trampolines).
  void rhs(double t, double y, double& yd);
  double jac(double t, double y) const;
  double weight(double t, double y) const;
  void* mem() const { return mem_; }
  std::string cvode_msg;

 private:
  bool record(PiecewisePoly& poly);
  const FtdoProblem& p_;
  N_Vector y_ = nullptr, dky_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  long rhs_evals_ = 0;
};

/// radau5: the FTDO error equation in s = sig^iota(d~) (src/solvers/radau5_scalar.hpp's P).
struct FtdoInS {
  Observer O;
  Plant P;
  double rtol, atol, p,
      q;  // p = 1/iota (d~ = sig^p(s)), q = varsigma/iota (sig^varsigma(d~) = sig^q(s))
  double Y(double s) const { return sigpow(s, p); }
  double dY(double s) const { return p * upow(std::fabs(s), p - 1.0); }
  double S(double y) const { return sigpow(y, O.p.iota); }
  double F(double t, double s) const { return ddot(t) - O.p.kd * (O.p.c1 * s + O.p.c2 * sigpow(s, q)); }
  /// d'(t), remembered for the last three instants: every Newton iteration of a step asks for
  /// it at the same three stage times (and f0 of the next step at the last one).
  double ddot(double t) const {
    for (int k = 0; k < 3; ++k)
      if (memo_t[k] == t) return memo_v[k];
    memo_next = (memo_next + 1) % 3;
    memo_t[memo_next] = t;
    memo_v[memo_next] = P.ddot(t);
    return memo_v[memo_next];
  }
  // std::numeric_limits, not NAN: NAN is a float (clang's -Wdouble-promotion).
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  mutable double memo_t[3] = {kNaN, kNaN, kNaN}, memo_v[3] = {0.0, 0.0, 0.0};
  mutable int memo_next = 0;
  double dF_ds(double, double s) const { return -O.p.kd * (O.p.c1 + O.p.c2 * q * upow(std::fabs(s), q - 1.0)); }
  double dfdy(double, double y) const { return -O.p.kd * O.dphi2(y); }  // capped at 1e12 (Observer)
  double scale(double t, double y) const { return rtol * std::fabs(P.d(t) - y) + atol; }
};

class FtdoRadau5Stepper {
 public:
  /// Radau IIA(5) in s from d~(0) = y0.
  FtdoRadau5Stepper(const FtdoProblem& p, double y0);
  /// s(0) = sig^iota(y0), the constant of step 0.
  double s0() const { return s0_; }
  /// One accepted step, its cubic in s stored in poly; tn, yn: its end and d~ there.
  /// false: code (RADAU5_*), msg set.
  bool step(PiecewisePoly& poly, double& tn, double& yn, int& code, std::string& msg);
  long rhs_evals() const { return R_.rhs_evals(); }

 private:
  double t_end_;
  double s0_;
  ScalarRadau5<FtdoInS> R_;
};

}  // namespace ftaudit::sim
