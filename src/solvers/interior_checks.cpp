// Root functions checked inside each step (interior_checks.hpp).
#include "src/solvers/interior_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <cvode/cvode.h>

namespace ftaudit::sim {

InteriorChecks::InteriorChecks(const PlantSolverSettings& s, OdeSystem& sys, std::unique_ptr<PlantSolver> inner)
    : s_(s),
      sys_(sys),
      inner_(std::move(inner)),
      nr_(s.root_directions.size()),
      roots_(s.root_directions, s.switches),
      y_(static_cast<std::size_t>(s.n)),
      yq_(static_cast<std::size_t>(s.n)) {
  if (s.interior_checks < 2) throw std::invalid_argument("interior checks: K >= 2 samples per step");
  if (nr_ + s.switches > SwitchAwareRootLocator::kMaxFunctions)
    throw std::invalid_argument("interior checks: more than 12 root and switching functions");
}

bool InteriorChecks::g_at(double t, G& g) {
  if (inner_->dense(t, yq_.data()) < 0) {
    msg_ = "interior checks: no interpolant at t = " + std::to_string(t);
    return false;
  }
  if (!sys_.roots(t, yq_.data(), g.data())) {
    msg_ = "interior checks: root function failed at t = " + std::to_string(t);
    return false;
  }
  return true;
}

int InteriorChecks::mark(double t, const double* y) {
  t_ = t;
  checked_ = true;
  own_ = false;
  if (!sys_.roots(t, y, g_.data())) {
    msg_ = "interior checks: root function failed at t = " + std::to_string(t);
    return CV_RTFUNC_FAIL;
  }
  return CV_SUCCESS;
}

int InteriorChecks::init(double t0, const double* y0) {
  const int f = inner_->init(t0, y0);
  return f < 0 ? f : mark(t0, y0);
}

int InteriorChecks::restart(double t, const double* y) {
  const int f = inner_->restart(t, y);
  return f < 0 ? f : mark(t, y);
}

int InteriorChecks::step(double tout, double& t) {
  msg_.clear();
  own_ = false;
  const int f = inner_->step(tout, t);
  if (f < 0) return f;
  if (!checked_) return f;  // after a root without a restart: not checked (see the header)
  const int K = s_.interior_checks;
  const double a = t_, b = t;
  G lo = g_, hi{};
  double l = a;
  auto eval = [this](double tt, G& g) { return g_at(tt, g); };
  for (int k = 1; k < K && b > a; ++k) {
    const double tk = a + (b - a) * k / K;
    if (!(tk > l && tk < b)) continue;
    if (!g_at(tk, hi)) return CV_RTFUNC_FAIL;
    // The earliest root on (l, tk] of a function that crossed between the two samples, if any.
    const double ttol = 100.0 * std::numeric_limits<double>::epsilon() * (std::fabs(tk) + std::fabs(b - a));
    roots_.begin(l, lo, tk, hi);
    const double tr = roots_.earliest(l, tk, lo, hi, ttol, eval, found_);
    if (roots_.failed()) return CV_RTFUNC_FAIL;
    if (tr != HUGE_VAL) {
      if (inner_->dense(tr, y_.data()) < 0) return CV_RTFUNC_FAIL;
      t = tr;
      own_ = true;
      checked_ = false;
      ++found_inside_;
      return CV_ROOT_RETURN;
    }
    lo = hi;
    l = tk;
  }
  if (f == CV_ROOT_RETURN) {
    checked_ = false;
    return f;
  }
  const int m = mark(t, inner_->y());
  return m < 0 ? m : f;
}

int InteriorChecks::root_info(int* found) {
  if (!own_) return inner_->root_info(found);
  for (std::size_t i = 0; i < nr_; ++i) found[i] = found_[i];
  return CV_SUCCESS;
}

}  // namespace ftaudit::sim
