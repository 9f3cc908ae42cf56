#include "src/sim/closed_loop_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ftaudit::sim {

ClosedLoopSystem::ClosedLoopSystem(const LoopModel& m, int full_n, bool split, RunFailure& failure)
    : m_(m),
      n_(full_n),
      split_(split),
      ny_(split ? 2 : full_n),
      failure_(failure),
      ev_(m.law, m.trig, m.truth, m.trigm) {}

void ClosedLoopSystem::rhs(double t, const double* y, double* yd) {
  ++rhs_evals_;
  const Plant& truth = m_.truth;
  const double x1 = y[0], x2 = y[1];
  // sin and cos of x1, x2 and sin(w1 t), cos(w2 t) in one call (src/core/vector_trig.hpp)
  const Trig4 r = sin_cos4({x1, x2, truth.dist.w1 * t, 0.0}, {x1, x2, truth.dist.w2 * t, 0.0}, m_.trigm);
  const double d = truth.d_of(r.s[2], r.c[2]);
  const Plant::AtX1 P1 = truth.at_x1(SinCos{r.s[0], r.c[0]});
  const Plant::AtX2 P2 = truth.at_x2(x2, SinCos{r.s[0], r.c[0]}, SinCos{r.s[1], r.c[1]});
  yd[0] = P1.f1 + P1.g1 * x2;
  yd[1] = P2.f2 + P2.g2 * u_ + d;
  if (split_) return;  // y = (x1, x2): the FTDO is the ObserverTrack's
  const double dhat = y[2];
  if (n_ == 3) {
    yd[2] = m_.obs.dhat_dot_literal(d - dhat);
  } else {
    const Plant& model = m_.law.model;
    const double model_f2_g2u = model.f2(x1, x2) + model.g2(x1, x2) * u_;
    m_.obs.implementable(x2 - y[3], model_f2_g2u, dhat, yd[3], yd[2]);
  }
}

// Analytic Jacobian of rhs (accessor J(i, j) = d rhs_i / d y_j).
template <class Set>
void ClosedLoopSystem::jac(double t, const double* y, Set J) const {
  const Plant& truth = m_.truth;
  const double x1 = y[0], x2 = y[1];
  J(0, 0, truth.df1(x1) + truth.dg1(x1) * x2);
  J(0, 1, truth.g1(x1));
  J(1, 0, truth.df2_dx1(x1, x2));
  J(1, 1, truth.df2_dx2(x1, x2) + truth.dg2_dx2(x1, x2) * u_);
  if (split_) return;
  const double dhat = y[2];
  const Observer& obs = m_.obs;
  if (n_ == 3) {
    J(2, 2, -obs.p.kd * obs.dphi2(truth.d(t) - dhat));
  } else {
    const Plant& model = m_.law.model;
    const double sg = x2 - y[3];
    const double a = model.df2_dx1(x1, x2);
    const double b = model.df2_dx2(x1, x2) + model.dg2_dx2(x1, x2) * u_;
    const double l1 = obs.p.l * obs.dphi1(sg), k2 = obs.p.kd * obs.dphi2(sg);
    J(2, 1, k2);
    J(2, 3, -k2);
    J(3, 0, a);
    J(3, 1, b + l1);
    J(3, 2, 1.0);
    J(3, 3, -l1);
  }
}

void ClosedLoopSystem::jacobian(double t, const double* y, double* J) {
  jac(t, y, [J, n = ny_](int i, int j, double v) { J[j * n + i] = v; });
}

std::array<double, 4> ClosedLoopSystem::full(double t, const double* y) const {
  std::array<double, 4> f{};
  std::copy(y, y + ny_, f.begin());
  if (split_) f[2] = d_at(t, y[0], y[1]) - track_->dtilde(t);  // = track_->dhat(t)
  return f;
}

std::array<double, 4> ClosedLoopSystem::failure_state(double t, const double* y) const {
  std::array<double, 4> f{};
  std::copy(y, y + ny_, f.begin());
  if (split_) f[2] = track_ && t <= track_->reached() ? track_->dhat(t) : std::numeric_limits<double>::quiet_NaN();
  return f;
}

bool ClosedLoopSystem::ensure_observer(double t, const double* y) {
  if (!split_ || track_->ensure(t)) return true;
  failure_.fail(RunStatus::solver_failure, track_->message(), t, failure_state(t, y).data(), n_, track_->code(),
                track_->code_name());
  return false;
}

bool ClosedLoopSystem::roots(double t, const double* yi, double* g) {
  ++root_evals_;
  const VirtualLaw& law = m_.law;
  if (nroots_ == 3 && !ensure_observer(t, yi)) return false;
  const std::array<double, 4> yf = full(t, yi);
  const double* y = yf.data();
  if (nroots_ == 2) {  // barrier margins only: alpha_1 in plain doubles, no u_bar / varpi
    const double e1 = y[0] - law.ref.xd(t);
    const double e2 = y[1] - law.alpha1(y[0], t);
    g[0] = law.b1.margin(e1);
    g[1] = law.b2.margin(e2);
    if (!std::isfinite(g[0])) g[0] = -1.0;
    if (!std::isfinite(g[1])) g[1] = -1.0;
    return true;
  }
  const Point& p = point(t, y);
  for (std::size_t k = 0; k < Point::kN; ++k) g[k] = law.barrier(k).margin(p.e[k]);
  if (nroots_ == 3) g[2] = p.cond;
  if (!std::isfinite(g[0])) g[0] = -1.0;
  if (!std::isfinite(g[1])) g[1] = -1.0;
  if (nroots_ == 3 && std::isnan(g[2])) g[2] = 1.0;
  if (switches_) {  // where the thresholds, hence g[2], may jump (PlantSolverSettings::switches)
    const auto w = m_.trig.switches(p.e[Point::kN - 1], p.en_dot);
    std::copy(w.begin(), w.end(), g + 3);
  }
  return true;
}

}  // namespace ftaudit::sim
