// The CVODE and Radau5 steps of the FTDO's error d~ (ftdo_steppers.hpp).
#include "src/observer/ftdo_steppers.hpp"

#include <algorithm>
#include <cstdio>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

namespace {
int track_rhs(sunrealtype t, N_Vector y, N_Vector yd, void* ud) {
  static_cast<FtdoCvodeStepper*>(ud)->rhs(t, NV_Ith_S(y, 0), NV_Ith_S(yd, 0));
  return 0;
}
int track_jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  SM_ELEMENT_D(J, 0, 0) = static_cast<FtdoCvodeStepper*>(ud)->jac(t, NV_Ith_S(y, 0));
  return 0;
}
int track_ewt(N_Vector y, N_Vector w, void* ud) {
  auto* T = static_cast<FtdoCvodeStepper*>(ud);
  sunrealtype t = 0.0;
  if (CVodeGetCurrentTime(T->mem(), &t) != CV_SUCCESS) return -1;
  NV_Ith_S(w, 0) = T->weight(t, NV_Ith_S(y, 0));
  return 0;
}
}  // namespace

void FtdoCvodeStepper::rhs(double t, double y, double& yd) {
  ++rhs_evals_;
  yd = p_.truth.ddot(t) - p_.obs.dhat_dot_literal(y);
}
double FtdoCvodeStepper::jac(double, double y) const {
  return -p_.obs.p.kd * p_.obs.dphi2(y);
}
double FtdoCvodeStepper::weight(double t, double y) const {
  return 1.0 / (p_.rtol * std::fabs(p_.truth.d(t) - y) + p_.atol);
}

FtdoCvodeStepper::FtdoCvodeStepper(SUNContext ctx, const FtdoProblem& p, double y0, long lsetup_frequency,
                                   double nonlin_conv_coef, int& code, std::string& msg)
    : p_(p) {
  y_ = N_VNew_Serial(1, ctx);
  dky_ = N_VNew_Serial(1, ctx);
  NV_Ith_S(y_, 0) = y0;
  mem_ = CVodeCreate(CV_BDF, ctx);
  auto ok = [&code, &msg](int flag, const char* what) {
    if (code == 0 && !cvode_ok(flag)) {
      code = flag;
      msg = std::string("observer ") + what + " returned " + cvode_name(flag);
    }
    return code == 0;
  };
  if (!mem_) {
    code = CV_MEM_FAIL;
    msg = "observer CVodeCreate failed";
    return;
  }
  A_ = SUNDenseMatrix(1, 1, ctx);
  LS_ = SUNLinSol_Dense(y_, A_, ctx);
  ok(CVodeSetErrHandlerFn(mem_, store_sundials_message, &cvode_msg), "CVodeSetErrHandlerFn") &&
      ok(CVodeInit(mem_, track_rhs, 0.0, y_), "CVodeInit") && ok(CVodeSetUserData(mem_, this), "CVodeSetUserData") &&
      ok(CVodeWFtolerances(mem_, track_ewt), "CVodeWFtolerances") &&
      ok(CVodeSetMaxNumSteps(mem_, p_.max_steps), "CVodeSetMaxNumSteps") &&
      ok(CVodeSetStopTime(mem_, p_.t_end), "CVodeSetStopTime") &&
      ok(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver") &&
      ok(CVodeSetJacFn(mem_, track_jac), "CVodeSetJacFn") &&
      ok(CVodeSetLSetupFrequency(mem_, lsetup_frequency), "CVodeSetLSetupFrequency") &&
      ok(CVodeSetNonlinConvCoef(mem_, nonlin_conv_coef), "CVodeSetNonlinConvCoef");
}

FtdoCvodeStepper::~FtdoCvodeStepper() {
  if (mem_) CVodeFree(&mem_);
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (dky_) N_VDestroy(dky_);
}

bool FtdoCvodeStepper::record(PiecewisePoly& poly) {
  sunrealtype tn = 0.0;
  int q = 0;
  if (!cvode_ok(CVodeGetCurrentTime(mem_, &tn)) || !cvode_ok(CVodeGetLastOrder(mem_, &q))) return false;
  // The order is changed only at the start of the next step, so the Nordsieck array
  // at return has the last step's order q: CVodeGetDky accepts k = 0..q.
  poly.begin_step();
  double fact = 1.0;
  for (int k = 0; k <= q; ++k) {
    if (k > 0) fact *= k;
    if (!cvode_ok(CVodeGetDky(mem_, tn, k, dky_))) return false;
    poly.push_coefficient(NV_Ith_S(dky_, 0) / fact);
  }
  poly.end_step(tn);
  return true;
}

bool FtdoCvodeStepper::step(PiecewisePoly& poly, double& tn, double& yn, int& code, std::string& msg) {
  sunrealtype tret = 0.0;
  cvode_msg.clear();
  const int flag = CVode(mem_, p_.t_end, y_, &tret, CV_ONE_STEP);
  if (!cvode_ok(flag)) {
    code = flag;
    msg = "observer CVode returned " + cvode_name(flag) + " at t = " + std::to_string(tret) +
          (cvode_msg.empty() ? "" : " (" + cvode_msg + ")");
    return false;
  }
  if (!record(poly)) {
    code = CV_MEM_NULL;
    msg = "observer dense output (CVodeGetCurrentTime/GetLastOrder/GetDky) failed";
    return false;
  }
  tn = poly.back();
  yn = NV_Ith_S(y_, 0);
  return true;
}

namespace {
FtdoInS in_s(const FtdoProblem& p) {
  return FtdoInS{p.obs, p.truth, p.rtol, p.atol, 1.0 / p.obs.p.iota, p.obs.p.varsigma / p.obs.p.iota};
}
}  // namespace

FtdoRadau5Stepper::FtdoRadau5Stepper(const FtdoProblem& p, double y0)
    : t_end_(p.t_end), s0_(in_s(p).S(y0)), R_(in_s(p), 0.0, y0) {}

bool FtdoRadau5Stepper::step(PiecewisePoly& poly, double& tn, double& yn, int& code, std::string& msg) {
  using R5 = ScalarRadau5<FtdoInS>;
  R5::Step st{};
  const R5::Status status = R_.step(t_end_, st);
  if (status != R5::Status::ok) {
    code = status == R5::Status::newton_failures ? kRadauConvFailure : kRadauErrFailure;
    char buf[160];
    std::snprintf(buf, sizeof buf, " at t = %.17g, d~ = %.17g: the step size fell below 16 eps |t|", R_.t(), R_.y());
    msg = "observer Radau5 returned " + cvode_numbered_name("RADAU5", code) + buf;
    return false;
  }
  poly.append(st.t1, st.spoly.begin(), st.spoly.end());
  tn = st.t1;
  yn = st.y1;
  return true;
}

}  // namespace ftaudit::sim
