#pragma once
// The backstepping design of Section 3.3 for a strict-feedback plant of order n (eqs. 26-55),
// with the signs and sig-powers reconstructed as for n = 2 (docs/reconstruction.md):
//   e_1 = x_1 - x_d,  e_i = x_i - alpha_{i-1}                                      (eq. 26)
//   alpha_1 = g_1^{-1} ( -P_1 - (2r-1)/(2r) g_1 e_1 - f_1 + x_d' )                  (eq. 32)
//   alpha_i = g_i^{-1} ( -P_i - (2r-1)/(2r) g_i e_i - f_i + alpha_{i-1}'
//                        - 1/(2r) Omega_i^{-1} Omega_{i-1} g_{i-1} e_i ),  2 <= i <= n-1   (eqs. 35-43)
//   u_bar   = g_n^{-1} ( -P_n - f_n + alpha_{n-1}' - 1/(2r) Omega_n^{-1} Omega_{n-1} g_{n-1} e_n - d_hat )  (eq. 55)
// with P_i = k_i1 Omega_i^{(v-1)/2} sig^{r(v-1)+1}(e_i) + k_i2 Omega_i^{(w-1)/2} sig^{r(w-1)+1}(e_i) and
// Omega_i of the barrier of step i (eq. 31).
// Opt-in departure (control.sig_eps = eps > 0, not the paper's design): each power term's
// sig^{r(p-1)+1}(e) = e |e|^{r(p-1)}, p = v, w, becomes e (e^2 + eps^2)^{r(p-1)/2}, smooth at
// e = 0, so that alpha_1' and the laws above it stay bounded and continuous where e_1 crosses
// zero. Both terms, because neither is smooth there in the paper's form: the v-term's slope is
// unbounded (r(v-1) < 0), and the w-term's sig^2(e) = e |e| (r = 1, w = 2) is C^1 only: were it
// left as it is, u of order 3 and alpha_3 (with it e_4) of order >= 4 would jump where e_1
// changes sign. The decay terms in the inequalities below are then
// k_j1 Omega_j^{(v+1)/2} e_j^{2r} (e_j^2 + eps^2)^{r(v-1)/2} (below |e_j|^{r(v+1)} near 0: the
// fixed-time decay becomes exponential inside |e_j| < eps) and
// k_j2 Omega_j^{(w+1)/2} e_j^{2r} (e_j^2 + eps^2)^{r(w-1)/2} (above |e_j|^{r(w+1)}).
// Then, at every state (Young's inequality on the cross terms Omega_j g_j e_j^{2r-1} e_{j+1}),
// for 1 <= i <= n-1:
//   V_i' <= 1/(2r) Omega_i g_i e_{i+1}^{2r} - sum_{j<=i} (k_j1 Omega_j^{(v+1)/2} |e_j|^{r(v+1)}
//                                                       + k_j2 Omega_j^{(w+1)/2} |e_j|^{r(w+1)})
// and at step n, where the trigger holds (eq. 50), eq. 57 with the sum over j <= n.
// alpha_i depends on x_1..x_i and t. Its derivative along the flow is exact: the Taylor series
// of x_1..x_{n-1} along x_j' = f_j + g_j x_{j+1} are computed order by order from the state
// (the series of x_j to order n - j needs x_{j+1} to order n - j - 1, and x_n to order 0 only:
// no u), and every alpha_i is evaluated on them (src/core/jet.hpp): alpha_i' = coefficient 1 of
// alpha_i's series, which holds alpha_{i-1}' to order n - i. Every series is a FixedJet of the
// order K = n - 1 that step 1 needs (eval_order<K>, one instance per n): step i's coefficients
// above n - i are computed and not used, since coefficient k depends on the coefficients 0..k
// alone, and the x_j series are completed in place, coefficient m + 1 in pass m. For the same
// reason errors() (e_1..e_n alone) carries the order max(1, n - 2) that alpha_{n-1}'s value needs,
// and computes alpha_{n-1} on values (a FixedJet of order 0: the same operations as coefficient
// 0 of a series), since its derivative is not asked for.
#include <array>
#include <vector>

#include "src/control/barrier.hpp"
#include "src/core/jet.hpp"
#include "src/model/order_n_plant.hpp"
#include "src/model/params.hpp"
#include "src/model/plant.hpp"

namespace ftaudit::sim {

class BacksteppingN {
 public:
  static constexpr int kMaxN = 6;
  using Values = std::array<double, kMaxN>;  // index i - 1 for step i

  struct Step {
    double k1, k2;  // k_i1, k_i2
    Barrier b;      // -ka_i < e_i < kb_i
  };
  /// Everything the controller computes at (t, x, d_hat).
  struct Eval {
    int n = 0;
    Values x{}, e{}, Omega{}, f{}, g{};
    Values alpha{}, alpha_dot{};  // alpha_i, alpha_i' for i = 1..n-1
    double xd = 0.0, xd_dot = 0.0, ubar = 0.0;
  };

  static BacksteppingN from(const OrderNPlant& model, const ReferenceParams& ref, const BarrierParams& b,
                            const ControlParams& c);

  int n() const { return model_.n; }
  const OrderNPlant& model() const { return model_; }
  const Step& step(int i) const { return steps_[static_cast<std::size_t>(i - 1)]; }
  /// The sign of the 1/(2r) Omega_i^{-1} Omega_{i-1} g_{i-1} e_i term of step i >= 2 (-1: the
  /// design; a mutated twin sets +1).
  void set_cross_sign(int i, double s) { cross_sign_[static_cast<std::size_t>(i - 1)] = s; }

  Eval eval(double t, const double* x, double dhat) const;
  /// e_1..e_n alone (index i - 1), bit for bit the e of eval(): from series of order max(1, n - 2)
  /// instead of n - 1, since e_n = x_n - alpha_{n-1} needs alpha_{n-2}' and no higher derivative
  /// (what the barrier margins need: the root functions of sampled monitoring).
  Values errors(double t, const double* x) const;
  /// alpha_i(x_1..x_i, t) alone, i = 1..n-1 (from the same series; for difference checks).
  /// x must hold n values (x_{i+1}..x_n are read, and do not change the result).
  double alpha(int i, double t, const double* x) const;

  /// The barrier Lyapunov function V_n = sum_i V(e_i) (eqs. 28, 34).
  double V(const Eval& E) const;
  /// (V_i' - bound_i) / max(1, |V_i'|, |bound_i|) for i = 1..n-1 along the model's flow
  /// (<= 0: the step-i inequality holds).
  Values step_residuals(const Eval& E) const;
  /// The same for step n (eq. 57) under u with the true d: valid where eq. 50 holds.
  double last_step_residual(const Eval& E, double u, double d, double dhat, double kappa, double h) const;

 private:
  template <class T>
  T power_terms(const T& Om, const T& e, double k1, double k2) const;
  double decay(const Eval& E, int i) const;
  /// alpha_i of step i (eqs. 32, 35-43) from e_i, Omega_i, f_i, g_i, the derivative of what x_i
  /// tracks (x_d' or alpha_{i-1}') and, for i >= 2, Omega_{i-1}, g_{i-1}: on series or on values.
  template <class T>
  T virtual_law(int i, const T& e, const T& Om, const T& fi, const T& gi, const T& target_dot, const T& Om_prev,
                const T& g_prev) const;
  /// Steps 1..upto; last_on_values: the last law asked for (min(n - 1, upto)) on values alone,
  /// its alpha_dot NaN (errors()).
  Eval eval_impl(double t, const double* x, double dhat, int upto, int order, bool last_on_values = false) const;
  template <int K>  // the series order: n - 1 (eval), max(1, n - 2) (errors)
  Eval eval_order(double t, const double* x, double dhat, int upto, bool last_on_values) const;

  OrderNPlant model_;
  Reference ref_;
  std::vector<Step> steps_;
  Values cross_sign_{};
  double v_ = 0.7, w_ = 2.0;
  int r_ = 1;
  double sig_eps_ = 0.0;
};

}  // namespace ftaudit::sim
