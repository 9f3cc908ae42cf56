#include "src/sim/closed_loop_n.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ftaudit::sim {

ClosedLoopN::ClosedLoopN(const LoopModelN& m, bool event, bool switches)
    : m_(m), n_(m.truth.n), event_(event), switches_(event && switches) {}

void ClosedLoopN::rhs(double t, const double* y, double* yd) {
  ++rhs_evals_;
  const OrderNPlant& P = m_.truth;
  for (int i = 1; i < n_; ++i) {
    const auto [fi, gi] = P.fg(i, y);
    yd[i - 1] = fi + gi * y[i];
  }
  const auto [fn, gn] = P.fg(n_, y);
  yd[n_ - 1] = fn + gn * u_ + P.d(t);
  if (!m_.implementable) return;
  const OrderNPlant& model = m_.law.model();
  const double dhat = y[n_], z = y[n_ + 1];
  const auto [fm, gm] = model.fg(n_, y);
  const double fn_gnu = fm + gm * u_;
  m_.obs.implementable(y[n_ - 1] - z, fn_gnu, dhat, yd[n_ + 1], yd[n_]);
}

bool ClosedLoopN::dhat(double t, const double* y, double& dhat) {
  if (m_.implementable) {
    dhat = y[n_];
    return true;
  }
  if (!track_->ensure(t)) {
    msg_ = "FTDO: " + track_->message();
    return false;
  }
  dhat = track_->dhat(t);
  return true;
}

ClosedLoopN::Key ClosedLoopN::key_of(double t, const double* y, double dhat) const {
  Key key{};
  key[0] = t;
  std::copy(y, y + n_, key.begin() + 1);
  key[static_cast<std::size_t>(n_) + 1] = dhat;
  return key;
}

ClosedLoopN::Seen ClosedLoopN::see(double t, const double* y, double dhat) const {
  Seen s;
  const Key key = key_of(t, y, dhat);
  if (memo_.valid && std::memcmp(key.data(), memo_.key.data(), sizeof key) == 0) {
    s.E = memo_.E;
  } else {
    s.E = m_.law.eval(t, y, dhat);
    ++law_evals_;
    memo_ = {true, key, s.E};
  }
  const auto kn = static_cast<std::size_t>(n_ - 1);
  s.en_dot = s.E.f[kn] + s.E.g[kn] * u_ + dhat - s.E.alpha_dot[kn - 1];
  s.D = m_.trig.decide(s.E.e[kn], s.en_dot, s.E.ubar, u_);
  return s;
}

const BacksteppingN::Values& ClosedLoopN::errors(double t, const double* y) const {
  const Key key = key_of(t, y, 0.0);
  const std::size_t tx = sizeof(double) * static_cast<std::size_t>(n_ + 1);                 // the bits of (t, x)
  if (memo_.valid && std::memcmp(key.data(), memo_.key.data(), tx) == 0) return memo_.E.e;  // any d_hat
  if (!errors_memo_.valid || std::memcmp(key.data(), errors_memo_.key.data(), sizeof key) != 0) {
    errors_memo_ = {true, key, m_.law.errors(t, y)};
    ++law_evals_;
  }
  return errors_memo_.e;
}

bool ClosedLoopN::roots(double t, const double* y, double* g) {
  ++root_evals_;
  auto margins = [&](const BacksteppingN::Values& e) {
    for (int i = 1; i <= n_; ++i) {
      const double m = m_.law.step(i).b.margin(e[static_cast<std::size_t>(i - 1)]);
      g[i - 1] = std::isfinite(m) ? m : -1.0;
    }
  };
  // The e_i do not depend on d_hat: the barrier margins alone need no observer and no u_bar.
  if (!event_) {
    margins(errors(t, y));
    return true;
  }
  double dh = 0.0;
  if (!dhat(t, y, dh)) return false;
  const Seen s = see(t, y, dh);
  margins(s.E.e);
  g[n_] = std::isnan(s.D.cond) ? 1.0 : s.D.cond;  // a non-finite condition fires (the n = 2 rule)
  if (switches_) {
    const auto w = m_.trig.switches(s.E.e[static_cast<std::size_t>(n_ - 1)], s.en_dot);
    std::copy(w.begin(), w.end(), g + n_ + 1);
  }
  return true;
}

void ClosedLoopN::jacobian(double t, const double* y, double* J) {
  const int ny_ = ny();
  Y yp{}, f0{}, f1{};
  std::copy(y, y + ny_, yp.begin());
  rhs(t, y, f0.data());
  for (int j = 0; j < ny_; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const double h = 1e-7 * std::max(1.0, std::fabs(y[j]));
    yp[uj] = y[j] + h;
    rhs(t, yp.data(), f1.data());
    yp[uj] = y[j];
    for (int i = 0; i < ny_; ++i)
      J[j * ny_ + i] = (f1[static_cast<std::size_t>(i)] - f0[static_cast<std::size_t>(i)]) / h;
  }
}

}  // namespace ftaudit::sim
