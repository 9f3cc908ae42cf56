#pragma once
// Boost.Odeint's Dormand-Prince 5(4) as a plant solver (PlantSolverKind::dopri5), on a
// fixed-size std::array (no N_Vector calls for a 2-4 component system), its order-4
// continuous extension as the interpolant, and the root functions located on that
// interpolant as CVODE does it (root_locator.hpp: TOMS 748, Boost.Math): g is evaluated at
// every step end, a sign change in an allowed direction is bracketed and narrowed to
// ttol = 100 eps (|t| + |h|), and the root returned is the bracket's right end (where g has
// crossed). With switching functions (settings' `switches`), a switch whose sign differs at
// the bracket's ends is located first, and the root is before it, at it (g jumps across it:
// the event condition's thresholds switch there) or after it. Local error test
// |err_i| <= atol + rtol |y_i| (max norm); starting step of Hairer-Norsett-Wanner; restart =
// the step size proposed last. Codes are numbered as CVODE's (code_name() says so).
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <cvode/cvode.h>

#include "src/solvers/plant_solver.hpp"
#include "src/solvers/root_locator.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

template <std::size_t N>
class Dopri5 final : public PlantSolver {
 public:
  using State = std::array<double, N>;
  static constexpr int kSuccess = CV_SUCCESS, kRoot = CV_ROOT_RETURN, kTooMuchWork = CV_TOO_MUCH_WORK,
                       kErrFailure = CV_ERR_FAILURE, kRootFail = CV_RTFUNC_FAIL, kIllInput = CV_ILL_INPUT;

  using G = SwitchAwareRootLocator::G;  // root-function values, then the switching functions'

  Dopri5(const PlantSolverSettings& s, OdeSystem& sys)
      : s_(s), sys_(sys), nr_(s.root_directions.size()), nw_(s.switches), roots_(s.root_directions, s.switches) {
    if (nr_ + nw_ > SwitchAwareRootLocator::kMaxFunctions)
      throw std::invalid_argument("dopri5 plant solver: " + std::to_string(nr_) + " root and " + std::to_string(nw_) +
                                  " switching functions (allowed: at most 8 in all)");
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
  /// locate() with Boost.Math's exceptions (an evaluation error inside TOMS 748) as a code.
  int locate_checked(double a, double b, const G& ga) {
    try {
      return locate(a, b, ga);
    } catch (const std::exception& e) {
      msg_ = std::string("root location on [") + std::to_string(a) + ", " + std::to_string(b) + "]: " + e.what();
      return kRootFail;
    }
  }
  /// g (root and switching functions) at tt on the last step's interpolant; false if the
  /// system failed.
  bool g_at(double tt, G& g) {
    State xs{};
    st_.calc_state(tt, xs);
    return sys_.roots(tt, xs.data(), g.data());
  }
  /// Looks for the earliest root of g on (a, b] of the last step, g(a) = ga (one per component).
  /// kRoot: troot_, y_, found_ set and the rest of the step left pending; kSuccess: none.
  /// Either way glo_ becomes g at b, the start of the next step.
  int locate(double a, double b, const G ga) {
    State x{};
    if (b == st_.current_time())
      x = st_.current_state();
    else
      st_.calc_state(b, x);
    if (!sys_.roots(b, x.data(), ghi_.data())) {
      msg_ = "root function failed at t = " + std::to_string(b);
      return kRootFail;
    }
    const double ttol = 100.0 * std::numeric_limits<double>::epsilon() * (std::fabs(b) + std::fabs(b - a));
    auto eval = [this](double tt, G& g) { return g_at(tt, g); };
    roots_.begin(a, ga, b, ghi_);
    const double tbest = roots_.earliest(a, b, ga, ghi_, ttol, eval, found_);
    if (roots_.failed()) {
      msg_ = "root function failed while locating a root";
      return kRootFail;
    }
    glo_ = ghi_;
    if (tbest == HUGE_VAL) return kSuccess;
    troot_ = tbest;
    st_.calc_state(tbest, y_);
    // The rest of the step (troot_, b] is searched again only if no restart follows.
    glo_root_ = roots_.at(tbest, eval);
    if (roots_.failed()) {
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
  SwitchAwareRootLocator roots_;
  Dense st_;
  State y_{};
  long steps_ = 0;
  bool pending_ = false;
  double troot_ = 0.0;
  G glo_{}, ghi_{}, glo_root_{};
  std::array<int, SwitchAwareRootLocator::kMaxFunctions> found_{};
  std::string msg_;
};

}  // namespace ftaudit::sim
