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
// Every accepted step n stores CVODE's interpolating polynomial on [t_{n-1}, t_n]
// (CVodeGetDky, k = 0..q at t_n); value(t) evaluates it, so d_hat(t) is exactly
// what CVodeGetDky would return for CVODE's own observer solution.
// Integration advances on demand (ensure(t)); queries must lie in [0, reached()].
#include <string>
#include <vector>

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "src/control/observer.hpp"
#include "src/plant/plant.hpp"

namespace ftaudit::sim {

class ObserverTrack {
 public:
  struct Tuning {
    long lsetup_frequency = 1;    // CVodeSetLSetupFrequency (CVODE default 20)
    double nonlin_conv_coef = 0.1;  // CVodeSetNonlinConvCoef (CVODE default 0.1)
  };
  ObserverTrack(SUNContext ctx, const Observer& obs, const Plant& truth, double dhat0, double rtol, double atol,
                double t_end, long max_steps, Tuning tuning);
  ObserverTrack(const ObserverTrack&) = delete;
  ObserverTrack& operator=(const ObserverTrack&) = delete;
  ~ObserverTrack();

  /// Integrates until reached() >= min(t, t_end). false on a CVODE failure (see code(), message()).
  bool ensure(double t);
  /// d~(t) and d_hat(t) = d(t) - d~(t) for 0 <= t <= reached().
  double dtilde(double t) const;
  double dhat(double t) const { return truth_.d(t) - dtilde(t); }
  double reached() const { return t_.empty() ? 0.0 : t_.back(); }

  int code() const { return code_; }
  const std::string& message() const { return msg_; }
  long steps() const { return static_cast<long>(t_.size()) - 1; }
  long rhs_evals() const { return rhs_evals_; }

  // CVODE callbacks (public for the C trampolines).
  void rhs(double t, double y, double& yd);
  double jac(double t, double y) const;
  double weight(double t, double y) const;
  void* mem() const { return mem_; }
  std::string cvode_msg;

 private:
  bool record();

  Observer obs_;
  Plant truth_;
  double rtol_, atol_, t_end_;
  long max_steps_;
  SUNContext ctx_;
  N_Vector y_ = nullptr, dky_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  int code_ = 0;
  std::string msg_;
  long rhs_evals_ = 0;
  // step n: polynomial sum_k c_[off_[n] + k] (t - t_[n])^k, valid on [t_[n-1], t_[n]].
  std::vector<double> t_, c_;
  std::vector<std::size_t> off_;
  mutable std::size_t cursor_ = 0;
};

}  // namespace ftaudit::sim
