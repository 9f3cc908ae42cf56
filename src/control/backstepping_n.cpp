#include "src/control/backstepping_n.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "src/core/ipow.hpp"

namespace ftaudit::sim {

BacksteppingN BacksteppingN::from(const OrderNPlant& model, const ReferenceParams& ref, const BarrierParams& b,
                                  const ControlParams& c) {
  BacksteppingN L;
  L.model_ = model;
  L.ref_ = Reference{ref.amplitude, ref.omega};
  L.v_ = c.v;
  L.w_ = c.w;
  L.r_ = c.r;
  L.sig_eps_ = c.sig_eps;
  const bool ft = c.design == Design::finite_time;
  for (int i = 1; i <= model.n; ++i) {
    Step s{};
    if (i == 1)
      s = {c.k11, c.k12, Barrier{b.ka1, b.kb1, c.r}};
    else if (i == 2)
      s = {c.k21, c.k22, Barrier{b.ka2, b.kb2, c.r}};
    else {
      const auto k = static_cast<std::size_t>(i - 3);
      s = {c.k1_hi[k], c.k2_hi[k], Barrier{b.ka_hi[k], b.kb_hi[k], c.r}};
    }
    if (ft) s.k2 = 0.0;
    L.steps_.push_back(s);
  }
  L.cross_sign_.fill(-1.0);
  return L;
}

template <class T>
T BacksteppingN::power_terms(const T& Om, const T& e, double k1, double k2) const {
  const double rd = static_cast<double>(r_);
  // k Omega^{(p-1)/2} sig^{r(p-1)+1}(e) for p = v, w, or regularised k Omega^{(p-1)/2} e (e^2 + eps^2)^{r(p-1)/2}.
  const T a = T(k1) * ppow(Om, (v_ - 1.0) / 2.0), b = T(k2) * ppow(Om, (w_ - 1.0) / 2.0);
  if (sig_eps_ > 0.0) {
    const T s = e * e + T(sig_eps_ * sig_eps_);
    return a * e * ppow(s, rd * (v_ - 1.0) / 2.0) + b * e * ppow(s, rd * (w_ - 1.0) / 2.0);
  }
  return a * sigpow(e, rd * (v_ - 1.0) + 1.0) + b * sigpow(e, rd * (w_ - 1.0) + 1.0);
}

template <class T>
T BacksteppingN::virtual_law(int i, const T& e, const T& Om, const T& fi, const T& gi, const T& target_dot,
                             const T& Om_prev, const T& g_prev) const {
  const Step& S = step(i);
  const double young_c = (2.0 * r_ - 1.0) / (2.0 * r_), inv_2r = 1.0 / (2.0 * r_);
  T N = -power_terms(Om, e, S.k1, S.k2) - T(young_c) * gi * e - fi + target_dot;
  if (i >= 2) N = N + T(cross_sign_[static_cast<std::size_t>(i - 1)] * inv_2r) * Om_prev * g_prev * e / Om;
  return N / gi;
}

template <int K>
BacksteppingN::Eval BacksteppingN::eval_order(double t, const double* x, double dhat, int upto,
                                              bool last_on_values) const {
  using J = FixedJet<K>;
  const int n = model_.n;
  Eval E;
  E.n = n;
  std::copy(x, x + n, E.x.begin());
  // The series of x_1..x_n along the flow: pass m completes coefficient m + 1 of x_j from
  // coefficient m of f_j + g_j x_{j+1} (which reads the coefficients 0..m, final by then). x_j is
  // needed to order n - j only (by step j and above), so pass m stops at j = n - 1 - m.
  std::array<J, kMaxN> X;
  for (int j = 0; j < n; ++j) X[static_cast<std::size_t>(j)] = J(x[j]);
  // With the last law on values (errors()), x_j is needed to order n - 1 - j only.
  const int top = last_on_values ? n - 2 : n - 1;
  for (int m = 0; m < K; ++m) {
    for (int j = 1; j <= top - m; ++j) {
      const auto [fj, gj] = model_.fg(j, X.data());
      const J F = fj + gj * X[static_cast<std::size_t>(j)];
      X[static_cast<std::size_t>(j - 1)][m + 1] = F[m] / (m + 1);
    }
  }
  const J tj = J::variable(K, t);
  const J wt = J(ref_.omega) * tj;
  const auto [sw, cw] = sin_cos(wt);
  const J xd = J(ref_.A) * sw, xd_dot = J(ref_.A * ref_.omega) * cw;
  E.xd = xd.value();
  E.xd_dot = xd_dot.value();
  const double inv_2r = 1.0 / (2.0 * r_);
  J alpha_prev, alpha_prev_dot, Om_prev, g_prev;
  const int last = std::min(n - 1, upto);  // the last virtual law asked for
  for (int i = 1; i <= (last_on_values ? last - 1 : last); ++i) {
    const J& xi = X[static_cast<std::size_t>(i - 1)];
    const J e = i == 1 ? xi - xd : xi - alpha_prev;
    const J Om = step(i).b.Omega(e);
    const auto [fi, gi] = model_.fg(i, X.data());
    const J a = virtual_law(i, e, Om, fi, gi, i == 1 ? xd_dot : alpha_prev_dot, Om_prev, g_prev);
    const auto k = static_cast<std::size_t>(i - 1);
    E.e[k] = e.value();
    E.Omega[k] = Om.value();
    E.f[k] = fi.value();
    E.g[k] = gi.value();
    E.alpha[k] = a.value();
    E.alpha_dot[k] = a[1];
    alpha_prev = a;
    alpha_prev_dot = a.derivative_series();
    Om_prev = Om;
    g_prev = gi;
  }
  if (last_on_values && last >= 1) {  // the last law's value alone (its derivative is not asked for)
    const int i = last;
    const auto k = static_cast<std::size_t>(i - 1);
    const double e = x[i - 1] - (i == 1 ? E.xd : E.alpha[k - 1]);
    const double Om = step(i).b.Omega(e);
    const auto [fi, gi] = model_.fg(i, x);
    using V = FixedJet<0>;
    const V a = virtual_law(i, V(e), V(Om), V(fi), V(gi), V(i == 1 ? E.xd_dot : E.alpha_dot[k - 1]),
                            V(i == 1 ? 0.0 : E.Omega[k - 1]), V(i == 1 ? 0.0 : E.g[k - 1]));
    E.e[k] = e;
    E.Omega[k] = Om;
    E.f[k] = fi;
    E.g[k] = gi;
    E.alpha[k] = a.value();
    E.alpha_dot[k] = std::nan("");  // not computed
  }
  if (upto < n) return E;
  // Step n: values only.
  const auto k = static_cast<std::size_t>(n - 1);
  const Step& S = step(n);
  const double en = x[n - 1] - E.alpha[k - 1];
  const double Omn = S.b.Omega(en);
  const auto [fn, gn] = model_.fg(n, x);
  E.e[k] = en;
  E.Omega[k] = Omn;
  E.f[k] = fn;
  E.g[k] = gn;
  const Jet P = power_terms(Jet(Omn), Jet(en), S.k1, S.k2);
  const double N =
      -P.value() - fn + E.alpha_dot[k - 1] + cross_sign_[k] * inv_2r * E.Omega[k - 1] * E.g[k - 1] * en / Omn - dhat;
  E.ubar = N / gn;
  return E;
}

BacksteppingN::Eval BacksteppingN::eval_impl(double t, const double* x, double dhat, int upto, int order,
                                             bool last_on_values) const {
  switch (order) {  // 1..n - 1, n = 2..kMaxN (plant.n is validated)
    case 1:
      return eval_order<1>(t, x, dhat, upto, last_on_values);
    case 2:
      return eval_order<2>(t, x, dhat, upto, last_on_values);
    case 3:
      return eval_order<3>(t, x, dhat, upto, last_on_values);
    case 4:
      return eval_order<4>(t, x, dhat, upto, last_on_values);
    case 5:
      return eval_order<5>(t, x, dhat, upto, last_on_values);
    default:
      throw std::logic_error("BacksteppingN: series of order " + std::to_string(order) +
                             " for n = " + std::to_string(model_.n) + " (n outside 2..6)");
  }
}

BacksteppingN::Eval BacksteppingN::eval(double t, const double* x, double dhat) const {
  return eval_impl(t, x, dhat, model_.n, model_.n - 1);
}

BacksteppingN::Values BacksteppingN::errors(double t, const double* x) const {
  const int n = model_.n;
  Eval E = eval_impl(t, x, 0.0, n - 1, std::max(1, n - 2), true);
  const auto k = static_cast<std::size_t>(n - 1);
  E.e[k] = x[n - 1] - E.alpha[k - 1];  // as in eval_order's step n
  return E.e;
}

double BacksteppingN::alpha(int i, double t, const double* x) const {
  return eval_impl(t, x, 0.0, i, model_.n - 1).alpha[static_cast<std::size_t>(i - 1)];
}

double BacksteppingN::V(const Eval& E) const {
  double s = 0.0;
  for (int i = 1; i <= E.n; ++i) s += step(i).b.V(E.e[static_cast<std::size_t>(i - 1)]);
  return s;
}

double BacksteppingN::decay(const Eval& E, int i) const {
  const auto k = static_cast<std::size_t>(i - 1);
  const double rd = static_cast<double>(r_);
  const Step& S = step(i);
  const double Om = E.Omega[k], e = E.e[k];
  // The decay of the power term of p = v, w: k Omega^{(p+1)/2} |e|^{r(p+1)}, or regularised
  // k Omega^{(p+1)/2} e^{2r} (e^2 + eps^2)^{r(p-1)/2}.
  auto term = [&](double gain, double p) {
    const double c = gain * std::pow(Om, (p + 1.0) / 2.0);
    return sig_eps_ > 0.0 ? c * ipow(e, 2 * r_) * std::pow(e * e + sig_eps_ * sig_eps_, rd * (p - 1.0) / 2.0)
                          : c * std::pow(std::fabs(e), rd * (p + 1.0));
  };
  return term(S.k1, v_) + term(S.k2, w_);
}

BacksteppingN::Values BacksteppingN::step_residuals(const Eval& E) const {
  Values res{};
  double Vdot = 0.0, decays = 0.0;
  for (int i = 1; i <= E.n - 1; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    // x_i' along the model's flow and e_i' = x_i' - (x_d' or alpha_{i-1}').
    const double xdot = E.f[k] + E.g[k] * E.x[k + 1];
    const double edot = xdot - (i == 1 ? E.xd_dot : E.alpha_dot[k - 1]);
    Vdot += E.Omega[k] * ipow(E.e[k], 2 * r_ - 1) * edot;
    decays += decay(E, i);
    const double bound = 1.0 / (2.0 * r_) * E.Omega[k] * E.g[k] * ipow(E.e[k + 1], 2 * r_) - decays;
    res[k] = (Vdot - bound) / std::max({1.0, std::fabs(Vdot), std::fabs(bound)});
  }
  return res;
}

double BacksteppingN::last_step_residual(const Eval& E, double u, double d, double dhat, double kappa, double h) const {
  constexpr double kLemma5 = 0.2785;  // Lemma 5: 0 <= |x| - x tanh(x/k) <= 0.2785 k
  double Vdot = 0.0, decays = 0.0;
  for (int i = 1; i <= E.n; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    const double xdot = i < E.n ? E.f[k] + E.g[k] * E.x[k + 1] : E.f[k] + E.g[k] * u + d;
    const double edot = xdot - (i == 1 ? E.xd_dot : E.alpha_dot[k - 1]);
    Vdot += E.Omega[k] * ipow(E.e[k], 2 * r_ - 1) * edot;
    decays += decay(E, i);
  }
  const auto k = static_cast<std::size_t>(E.n - 1);
  const double z = E.Omega[k] * ipow(E.e[k], 2 * r_ - 1);
  const double bound = -decays + z * (d - dhat) + E.Omega[k] * E.g[k] * (kLemma5 * kappa + 0.5 * h * h);
  return (Vdot - bound) / std::max({1.0, std::fabs(Vdot), std::fabs(bound)});
}

}  // namespace ftaudit::sim
