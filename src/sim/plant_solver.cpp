#include "src/sim/plant_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "src/core/cvode_codes.hpp"

namespace ftaudit::sim {

std::string to_string(PlantSolverKind k) {
  switch (k) {
    case PlantSolverKind::cvode_adams: return "cvode-adams";
    case PlantSolverKind::cvode_bdf: return "cvode-bdf";
    case PlantSolverKind::erk: return "erk";
    case PlantSolverKind::naive: return "naive";
    case PlantSolverKind::dopri5: return "dopri5";
  }
  return "?";
}

namespace {

/// The message of every plant solver that has used up sim.max_steps.
std::string step_budget_message(long max_steps) {
  return "more than max_steps = " + std::to_string(max_steps) + " steps in total";
}

int sys_rhs(sunrealtype t, N_Vector y, N_Vector yd, void* ud) {
  static_cast<OdeSystem*>(ud)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yd));
  return 0;
}
int sys_root(sunrealtype t, N_Vector y, sunrealtype* g, void* ud) {
  return static_cast<OdeSystem*>(ud)->roots(t, N_VGetArrayPointer(y), g) ? 0 : -1;
}
int sys_jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  SUNMatZero(J);
  static_cast<OdeSystem*>(ud)->jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(J));
  return 0;
}

/// The system as a SUNDIALS solver sees it: the wrapped roots() writes the root functions
/// and then the switching functions, of which CVODE and ARKODE get the first part alone.
class WithoutSwitches final : public OdeSystem {
 public:
  WithoutSwitches(OdeSystem& sys, std::size_t nr, std::size_t nw) : sys_(sys), nr_(nr), g_(nr + nw) {}
  void rhs(double t, const double* y, double* yd) override { sys_.rhs(t, y, yd); }
  bool roots(double t, const double* y, double* g) override {
    const bool ok = sys_.roots(t, y, g_.data());
    std::copy_n(g_.begin(), nr_, g);
    return ok;
  }
  void jacobian(double t, const double* y, double* J) override { sys_.jacobian(t, y, J); }

 private:
  OdeSystem& sys_;
  std::size_t nr_;
  std::vector<double> g_;
};

/// Vector, matrix and linear solver shared by the implementations.
class Base : public PlantSolver {
 public:
  Base(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx)
      : s_(s), sys_(sys), ctx_(ctx), roots_only_(sys, s.root_directions.size(), s.switches) {
    y_ = N_VNew_Serial(s.n, ctx);
  }
  ~Base() override {
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (NLS_) SUNNonlinSolFree(NLS_);
    if (y_) N_VDestroy(y_);
    if (tmp_) N_VDestroy(tmp_);
  }
  Base(const Base&) = delete;
  Base& operator=(const Base&) = delete;
  double* y() override { return N_VGetArrayPointer(y_); }
  const std::string& message() const override { return msg_; }

 protected:
  void load(const double* y0) { std::copy(y0, y0 + s_.n, N_VGetArrayPointer(y_)); }
  N_Vector tmp() {
    if (!tmp_) tmp_ = N_VNew_Serial(s_.n, ctx_);
    return tmp_;
  }
  N_Vector tmp_ = nullptr;
  /// One-step mode: SUNDIALS counts its mxstep per call, so the run's budget is kept here.
  bool over_budget() {
    if (steps() < s_.max_steps) return false;
    msg_ = step_budget_message(s_.max_steps);
    return true;
  }
  /// The user data of the SUNDIALS callbacks.
  void* user_data() { return s_.switches ? static_cast<OdeSystem*>(&roots_only_) : &sys_; }
  PlantSolverSettings s_;
  OdeSystem& sys_;
  SUNContext ctx_;
  WithoutSwitches roots_only_;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  SUNNonlinearSolver NLS_ = nullptr;
  std::string msg_;
};

class Cvode final : public Base {
 public:
  using Base::Base;
  ~Cvode() override { free(); }

  int init(double t0, const double* y0) override {
    load(y0);
    mem_ = CVodeCreate(s_.kind == PlantSolverKind::cvode_adams ? CV_ADAMS : CV_BDF, ctx_);
    if (!mem_) return CV_MEM_FAIL;
    int f = CVodeSetErrHandlerFn(mem_, store_sundials_message, &msg_);
    if (f == CV_SUCCESS) f = CVodeInit(mem_, sys_rhs, t0, y_);
    if (f == CV_SUCCESS) f = CVodeSetUserData(mem_, user_data());
    if (f == CV_SUCCESS) f = CVodeSStolerances(mem_, s_.rtol, s_.atol);
    if (f == CV_SUCCESS) f = CVodeSetMaxNumSteps(mem_, std::max(1L, s_.max_steps));
    if (f == CV_SUCCESS && s_.kind == PlantSolverKind::cvode_adams) {
      if (!NLS_) NLS_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      f = CVodeSetNonlinearSolver(mem_, NLS_);
    } else if (f == CV_SUCCESS) {
      if (!A_) A_ = SUNDenseMatrix(s_.n, s_.n, ctx_);
      if (!LS_) LS_ = SUNLinSol_Dense(y_, A_, ctx_);
      f = CVodeSetLinearSolver(mem_, LS_, A_);
      if (f == CV_SUCCESS && s_.kind == PlantSolverKind::cvode_bdf) f = CVodeSetJacFn(mem_, sys_jac);
    }
    const int nr = static_cast<int>(s_.root_directions.size());
    if (f == CV_SUCCESS && nr > 0) {
      f = CVodeRootInit(mem_, nr, sys_root);
      std::vector<int> dir = s_.root_directions;
      if (f == CV_SUCCESS) f = CVodeSetRootDirection(mem_, dir.data());
      if (f == CV_SUCCESS) f = CVodeSetNoInactiveRootWarn(mem_);
    }
    return f;
  }
  int step(double tout, double& t) override {
    msg_.clear();
    if (over_budget()) return CV_TOO_MUCH_WORK;
    return CVode(mem_, tout, y_, &t, CV_ONE_STEP);
  }
  int dense(double t, double* y) override {
    const int f = CVodeGetDky(mem_, t, 0, tmp());
    if (f == CV_SUCCESS) std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + s_.n, y);
    return f;
  }
  int root_info(int* found) override { return CVodeGetRootInfo(mem_, found); }
  int restart(double t, const double* y) override {
    if (s_.kind == PlantSolverKind::naive) {
      free();  // counts the steps, then rebuilds everything
      if (LS_) SUNLinSolFree(LS_);
      if (A_) SUNMatDestroy(A_);
      LS_ = nullptr;
      A_ = nullptr;
      return init(t, y);
    }
    accumulate();  // CVodeReInit resets the counters
    load(y);
    return CVodeReInit(mem_, t, y_);
  }
  long steps() const override {
    long ns = 0;
    if (mem_) CVodeGetNumSteps(mem_, &ns);
    return steps_ + ns;
  }
  std::string code_name(int code) const override { return cvode_name(code); }

 private:
  void accumulate() {
    long ns = 0;
    if (mem_ && cvode_ok(CVodeGetNumSteps(mem_, &ns))) steps_ += ns;
  }
  void free() {
    accumulate();
    if (mem_) CVodeFree(&mem_);
    mem_ = nullptr;
  }
  void* mem_ = nullptr;
  long steps_ = 0;
};

class Erk final : public Base {
 public:
  using Base::Base;
  ~Erk() override {
    if (mem_) ERKStepFree(&mem_);
  }
  int init(double t0, const double* y0) override {
    load(y0);
    mem_ = ERKStepCreate(sys_rhs, t0, y_, ctx_);
    if (!mem_) return ARK_MEM_FAIL;
    int f = ERKStepSetErrHandlerFn(mem_, store_sundials_message, &msg_);
    if (f == ARK_SUCCESS) f = ERKStepSetUserData(mem_, user_data());
    if (f == ARK_SUCCESS) f = ERKStepSStolerances(mem_, s_.rtol, s_.atol);
    if (f == ARK_SUCCESS) f = ERKStepSetMaxNumSteps(mem_, std::max(1L, s_.max_steps));
    if (f == ARK_SUCCESS) f = ERKStepSetTableNum(mem_, ARKODE_DORMAND_PRINCE_7_4_5);
    const int nr = static_cast<int>(s_.root_directions.size());
    if (f == ARK_SUCCESS && nr > 0) {
      f = ERKStepRootInit(mem_, nr, sys_root);
      std::vector<int> dir = s_.root_directions;
      if (f == ARK_SUCCESS) f = ERKStepSetRootDirection(mem_, dir.data());
      if (f == ARK_SUCCESS) f = ERKStepSetNoInactiveRootWarn(mem_);
    }
    return f;
  }
  int step(double tout, double& t) override {
    msg_.clear();
    if (over_budget()) return ARK_TOO_MUCH_WORK;
    return ERKStepEvolve(mem_, tout, y_, &t, ARK_ONE_STEP);
  }
  int dense(double t, double* y) override {
    const int f = ERKStepGetDky(mem_, t, 0, tmp());
    if (f == ARK_SUCCESS) std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + s_.n, y);
    return f;
  }
  int root_info(int* found) override { return ERKStepGetRootInfo(mem_, found); }
  int restart(double t, const double* y) override {
    // The last accepted step is the first one tried after the jump (the error test
    // shrinks it if the new right-hand side needs less); 0 = ARKODE's own estimate.
    double h = 0.0;
    int f = ERKStepGetLastStep(mem_, &h);
    if (f == ARK_SUCCESS) f = ERKStepSetInitStep(mem_, h > 0.0 ? h : 0.0);
    load(y);
    if (f == ARK_SUCCESS) f = ERKStepReset(mem_, t, y_);
    return f;
  }
  long steps() const override {
    long ns = 0;
    if (mem_) ERKStepGetNumSteps(mem_, &ns);  // not reset by ERKStepReset
    return ns;
  }
  std::string code_name(int code) const override { return arkode_name(code); }

 private:
  void* mem_ = nullptr;
};

/// Boost.Odeint's Dormand-Prince 5(4) on a fixed-size std::array (no N_Vector calls for
/// a 2-4 component system), its order-4 continuous extension as the interpolant, and the
/// root functions located on that interpolant by TOMS 748 (Boost.Math), as CVODE does it:
/// g is evaluated at every step end, a sign change in an allowed direction is bracketed
/// and narrowed to ttol = 100 eps (|t| + |h|), and the root returned is the bracket's
/// right end (where g has crossed). With switching functions (settings' `switches`), a
/// switch whose sign differs at the bracket's ends is located first, and the root is
/// before it, at it (g jumps across it: the event condition's thresholds switch there) or
/// after it. Codes are numbered as CVODE's (code_name() says so).
template <std::size_t N>
class Dopri5 final : public PlantSolver {
 public:
  using State = std::array<double, N>;
  static constexpr int kSuccess = CV_SUCCESS, kRoot = CV_ROOT_RETURN, kTooMuchWork = CV_TOO_MUCH_WORK,
                       kErrFailure = CV_ERR_FAILURE, kRootFail = CV_RTFUNC_FAIL, kIllInput = CV_ILL_INPUT;

  using G = std::array<double, 8>;  // root-function values, then the switching functions'

  Dopri5(const PlantSolverSettings& s, OdeSystem& sys)
      : s_(s), sys_(sys), nr_(s.root_directions.size()), nw_(s.switches) {
    if (nr_ + nw_ > 8)
      throw std::invalid_argument("dopri5 plant solver: " + std::to_string(nr_) + " root and " + std::to_string(nw_) +
                                  " switching functions (allowed: at most 8 in all)");
    seen_.reserve(64);
  }

  int init(double t0, const double* y0) override { return start(t0, y0, initial_step(t0, y0)); }
  int restart(double t, const double* y) override {
    const double h = st_.current_time_step();
    return start(t, y, std::isfinite(h) && h > 0.0 ? h : initial_step(t, y));
  }

  int step(double, double& t) override {
    msg_.clear();
    if (pending_) {  // a root was returned inside the last step and no restart followed
      pending_ = false;
      const int f = locate_checked(troot_, st_.current_time(), glo_root_);
      if (f != kSuccess) {
        t = troot_;
        return f;
      }
      t = st_.current_time();
      y_ = st_.current_state();
      return kSuccess;
    }
    if (steps_ >= s_.max_steps) {
      msg_ = step_budget_message(s_.max_steps);
      return kTooMuchWork;
    }
    std::pair<double, double> span;
    try {
      span = st_.do_step([this](const State& x, State& dx, double tt) { sys_.rhs(tt, x.data(), dx.data()); });
    } catch (const std::exception& e) {
      msg_ = std::string("odeint: ") + e.what();
      t = st_.current_time();
      return kErrFailure;
    }
    ++steps_;
    t = span.second;
    if (!(std::isfinite(t) && t > span.first)) {
      msg_ = "step size underflow at t = " + std::to_string(span.first);
      return kErrFailure;
    }
    y_ = st_.current_state();
    // Odeint accepts a step whose error estimate is NaN (NaN > 1 is false): catch it here.
    for (double v : y_)
      if (!std::isfinite(v)) {
        msg_ = "non-finite state after the step to t = " + std::to_string(t);
        return kErrFailure;
      }
    if (nr_ == 0) return kSuccess;
    const int f = locate_checked(span.first, span.second, glo_);
    if (f == kRoot) t = troot_;
    return f;
  }

  int dense(double t, double* y) override {
    if (!(t >= st_.previous_time() - 1e-15 * std::fabs(t) && t <= st_.current_time() + 1e-15 * std::fabs(t))) {
      msg_ = "dense output requested at t = " + std::to_string(t) + " outside the last step";
      return kIllInput;
    }
    State x{};
    st_.calc_state(t, x);
    std::copy(x.begin(), x.end(), y);
    return kSuccess;
  }
  int root_info(int* found) override {
    std::copy(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(nr_), found);
    return kSuccess;
  }
  double* y() override { return y_.data(); }
  long steps() const override { return steps_; }
  std::string code_name(int code) const override { return cvode_numbered_name("DOPRI5", code); }
  const std::string& message() const override { return msg_; }

 private:
  using Stepper = boost::numeric::odeint::runge_kutta_dopri5<State>;
  using Checker = boost::numeric::odeint::default_error_checker<double, typename Stepper::algebra_type,
                                                                typename Stepper::operations_type>;
  using Controlled = boost::numeric::odeint::controlled_runge_kutta<Stepper, Checker>;
  using Dense = boost::numeric::odeint::dense_output_runge_kutta<Controlled>;

  int start(double t, const double* y, double h) {
    pending_ = false;
    std::copy(y, y + N, y_.begin());
    // Local error test |err_i| <= atol + rtol |y_i| (max norm; a_dxdt = 0: no derivative term).
    st_ = Dense(Controlled(Checker(s_.atol, s_.rtol, 1.0, 0.0)));
    st_.initialize(y_, t, h);
    if (nr_ > 0 && !sys_.roots(t, y_.data(), glo_.data())) {
      msg_ = "root function failed at t = " + std::to_string(t);
      return kRootFail;
    }
    return kSuccess;
  }
  /// Hairer-Norsett-Wanner's starting step (Solving ODEs I, II.4) for order 5.
  double initial_step(double t, const double* y0) {
    State y{}, f0{}, y1{}, f1{};
    std::copy(y0, y0 + N, y.begin());
    sys_.rhs(t, y.data(), f0.data());
    double d0 = 0.0, d1 = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double sc = s_.atol + s_.rtol * std::fabs(y[i]);
      d0 = std::max(d0, std::fabs(y[i]) / sc);
      d1 = std::max(d1, std::fabs(f0[i]) / sc);
    }
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    for (std::size_t i = 0; i < N; ++i) y1[i] = y[i] + h0 * f0[i];
    sys_.rhs(t + h0, y1.data(), f1.data());
    double d2 = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double sc = s_.atol + s_.rtol * std::fabs(y[i]);
      d2 = std::max(d2, std::fabs(f1[i] - f0[i]) / sc / h0);
    }
    const double m = std::max(d1, d2);
    const double h1 = m <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, 0.2);
    return std::min(100.0 * h0, h1);
  }
  bool crosses(std::size_t i, double lo, double hi) const {
    const int dir = s_.root_directions[i];
    if (lo == 0.0) return false;  // a root exactly at the step's start was handled there
    const bool up = lo < 0.0 && hi >= 0.0, down = lo > 0.0 && hi <= 0.0;
    return dir > 0 ? up : (dir < 0 ? down : (up || down));
  }
  /// locate() with Boost.Math's exceptions (an evaluation error inside TOMS 748) as a code.
  int locate_checked(double a, double b, const G& ga) {
    try {
      return locate(a, b, ga);
    } catch (const std::exception& e) {
      msg_ = std::string("root location on [") + std::to_string(a) + ", " + std::to_string(b) + "]: " + e.what();
      return kRootFail;
    }
  }
  /// g (root and switching functions) at tt on the last step's interpolant, remembered for
  /// the current locate(): the ends of a TOMS 748 bracket are looked up, not re-evaluated.
  /// A failing system sets failed_.
  G at(double tt) {
    for (const auto& e : seen_)
      if (e.first == tt) return e.second;
    State xs{};
    st_.calc_state(tt, xs);
    G g{};
    if (!sys_.roots(tt, xs.data(), g.data())) failed_ = true;
    seen_.emplace_back(tt, g);
    return g;
  }
  /// TOMS 748 on component k of g over [l, r], gl and gr (g at the ends) of opposite signs
  /// in k, for at most max_evals evaluations: the final bracket (at most ttol wide unless
  /// the evaluations ran out).
  std::pair<double, double> narrow(std::size_t k, double l, double r, const G& gl, const G& gr, double ttol,
                                   std::uintmax_t max_evals = 200) {
    return boost::math::tools::toms748_solve(
        [&](double tt) { return at(tt)[k]; }, l, r, gl[k], gr[k],
        [ttol](double x, double y) { return std::fabs(y - x) <= ttol; }, max_evals);
  }
  /// Evaluations TOMS 748 gets before a jump is suspected: a smooth crossing takes 5 to 9
  /// (the events of the paper's examples), one at a jump 30 to 85, bisecting it.
  static constexpr std::uintmax_t kSmoothEvals = 12;
  /// The root of root function i on (a, b], where it crosses between ga and gb: the right end
  /// of the final bracket. TOMS 748 first; if it has not converged after kSmoothEvals and a
  /// switching function changes sign on what is left of the bracket, g_i may jump there: the
  /// switch's zero is located (a smooth function), and the root is before it (i crosses on
  /// [l, switch)), at it (i jumps across), or after it (the search goes on from there).
  double root_of(std::size_t i, double a, double b, G ga, G gb, double ttol) {
    for (int pass = 0; pass < 64 && !failed_; ++pass) {
      const auto br = narrow(i, a, b, ga, gb, ttol, kSmoothEvals);
      if (failed_ || std::fabs(br.second - br.first) <= ttol) return br.second;
      a = br.first;
      b = br.second;
      ga = at(a);
      gb = at(b);
      std::pair<double, double> sw{HUGE_VAL, HUGE_VAL};
      for (std::size_t k = nr_; k < nr_ + nw_ && !failed_; ++k)
        if ((ga[k] < 0.0 && gb[k] > 0.0) || (ga[k] > 0.0 && gb[k] < 0.0)) {
          const auto bs = narrow(k, a, b, ga, gb, ttol);
          if (bs.first < sw.first) sw = bs;
        }
      if (failed_ || sw.first == HUGE_VAL) break;  // no switch: a steep but continuous g_i
      const G gl = at(sw.first), gr = at(sw.second);
      if (crosses(i, ga[i], gl[i])) {  // before the switch: g_i is continuous on [a, sw.first]
        b = sw.first;
        gb = gl;
      } else if (crosses(i, gl[i], gr[i])) {  // the jump across the switch
        return sw.second;
      } else {  // after it
        a = sw.second;
        ga = gr;
      }
    }
    return failed_ ? b : narrow(i, a, b, ga, gb, ttol).second;
  }
  /// Looks for the earliest root of g on (a, b] of the last step, g(a) = ga (one per component).
  /// kRoot: troot_, y_, found_ set and the rest of the step left pending; kSuccess: none.
  /// Either way glo_ becomes g at b, the start of the next step.
  int locate(double a, double b, const G ga) {
    State x{};
    if (b == st_.current_time()) x = st_.current_state();
    else st_.calc_state(b, x);
    if (!sys_.roots(b, x.data(), ghi_.data())) {
      msg_ = "root function failed at t = " + std::to_string(b);
      return kRootFail;
    }
    const double ttol = 100.0 * std::numeric_limits<double>::epsilon() * (std::fabs(b) + std::fabs(b - a));
    seen_.clear();
    seen_.emplace_back(a, ga);
    seen_.emplace_back(b, ghi_);
    failed_ = false;
    double tbest = HUGE_VAL;
    found_.fill(0);
    G troots;
    troots.fill(HUGE_VAL);
    for (std::size_t i = 0; i < nr_; ++i) {
      if (!crosses(i, ga[i], ghi_[i])) continue;
      troots[i] = root_of(i, a, b, ga, ghi_, ttol);
      if (failed_) {
        msg_ = "root function failed while locating a root";
        return kRootFail;
      }
      tbest = std::min(tbest, troots[i]);
    }
    glo_ = ghi_;
    if (tbest == HUGE_VAL) return kSuccess;
    for (std::size_t i = 0; i < nr_; ++i)
      if (troots[i] <= tbest + ttol) found_[i] = ghi_[i] >= 0.0 ? 1 : -1;  // +1: g increasing
    troot_ = tbest;
    st_.calc_state(tbest, y_);
    // The rest of the step (troot_, b] is searched again only if no restart follows.
    glo_root_ = at(tbest);
    if (failed_) {
      msg_ = "root function failed at t = " + std::to_string(tbest);
      return kRootFail;
    }
    for (std::size_t i = 0; i < nr_; ++i)
      if (found_[i]) glo_root_[i] = 0.0;  // the found root is not found again
    pending_ = true;
    return kRoot;
  }

  PlantSolverSettings s_;
  OdeSystem& sys_;
  std::size_t nr_, nw_;  // root and switching functions
  Dense st_;
  State y_{};
  long steps_ = 0;
  bool pending_ = false;
  double troot_ = 0.0;
  G glo_{}, ghi_{}, glo_root_{};
  std::array<int, 8> found_{};
  std::vector<std::pair<double, G>> seen_;  // g at the instants evaluated by the current locate()
  bool failed_ = false;
  std::string msg_;
};

}  // namespace

std::unique_ptr<PlantSolver> make_plant_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  if (s.kind == PlantSolverKind::erk) return std::make_unique<Erk>(s, sys, ctx);
  if (s.kind == PlantSolverKind::dopri5) {
    switch (s.n) {
      case 2: return std::make_unique<Dopri5<2>>(s, sys);
      case 3: return std::make_unique<Dopri5<3>>(s, sys);
      case 4: return std::make_unique<Dopri5<4>>(s, sys);
      default: throw std::invalid_argument("dopri5 plant solver: n = " + std::to_string(s.n) + " (allowed: 2, 3, 4)");
    }
  }
  return std::make_unique<Cvode>(s, sys, ctx);
}

}  // namespace ftaudit::sim
