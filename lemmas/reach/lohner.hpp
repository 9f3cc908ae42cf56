#pragma once
// Validated integration of x' = f(t, x), x in R^N: an interval Taylor method with Lohner's QR
// wrapping control.
//
// What is enclosed. Given a set X_j = {u + A r : r in [r]} of states at a time t_j in [t] and a
// step h in [h] (h > 0), step() returns
//   * the a-priori box B:       x(t_j + s) in B             for all s in [0, h], x(t_j) in X_j,
//   * the whole-step range W:   x(t_j + s) in W subset B    for all s in [0, h],
//   * the new set X_{j+1} = {u' + Q r' : r' in [r']} with x(t_j + h) in X_{j+1},
// and fails (ok = false, nothing claimed) when the a-priori box cannot be verified.
//
// Theorems it rests on.
//  1. A-priori enclosure (Picard-Lindelof with first-order inflation; Eijgenraam 1981, Lohner
//     1987, Nedialkov, Jackson & Corliss 1999, Thm 3.1): if
//        hull(X_j) + [0, h] f([t_j, t_j + h], B~) subset B~
//     then every solution from X_j exists on [t_j, t_j + h] and stays in the left-hand side B
//     (the Picard operator maps the continuous functions into B~ to themselves; f is C^1).
//  2. Taylor's theorem with the Lagrange remainder, componentwise: for each solution,
//        x(t_j + h) = sum_{k<p} x_k(x(t_j), t_j) h^k + x_p(x(xi), xi) h^p,  xi in [t_j, t_j + h],
//     where x_k(y, tau) is the k-th Taylor coefficient of the solution through (tau, y)
//     (lemmas/reach/series.hpp) and x(xi) in B by 1.
//  3. Mean value theorem (Lohner's method): for x in X_j the polynomial part is
//        T(x) = T(u) + J (x - u),  J in [J] = sum_{k<p} D_x x_k(hull(X_j), t_j) h^k
//     (row-wise intermediate points in the convex hull(X_j); D_x x_k from Grad<N>, i.e. the
//     Taylor coefficients of the variational equation). Hence with z = T(u) + R and
//     [R] = x_p(B, [t_j, t_j + h]) h^p:  x(t_j + h) in z + ([J] A) [r].
//  4. Lohner's QR wrapping control (Lohner 1987; Nedialkov, Jackson & Corliss 1999, sec. 4.2):
//     u' = mid(z), Q from the QR factorisation of mid([J] A) with its columns sorted by length
//     times the width of the matching [r] component, and
//        [r'] = ([Q^-1] ([J] A)) [r] + [Q^-1] (z - u').
//     [Q^-1] encloses the exact inverse of the double matrix Q: with C = Q^T and E = I - C Q
//     (in interval arithmetic), eps = ||E||_inf < 1 gives Q^-1 = C + E (I - E)^-1 C, so every
//     entry of Q^-1 lies within theta = eps ||C||_inf / (1 - eps) of C's.
//  CAPD (Kapela, Mrozek, Wilczak, Zgliczynski, CNSNS 2021) uses the same C^0 Lohner set
//  (C0Rect2Set: u + A r, QR-based) and a high-order a-priori enclosure; first order suffices here
//  because the closed loop's steps are short (a sampling period of 0.01 s, split further).
//
// Soundness twins (for the tests; a policy parameter, resolved at compile time):
//   DropRemainder: [R] = 0;  NoInflation: B = hull(X_j) + [0,h] f(hull(X_j)), not verified;
//   NearestCentre: T(u) summed in round-to-nearest double arithmetic from the midpoints of the
//   centre's coefficients, its rounding error dropped.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <type_traits>

#include "lemmas/reach/series.hpp"

namespace ftaudit::lemmas::reach {

struct Sound {
  static constexpr bool kRemainder = true, kInflate = true, kOutwardCentre = true;
};
struct DropRemainder : Sound {
  static constexpr bool kRemainder = false;
};
struct NoInflation : Sound {
  static constexpr bool kInflate = false;
};
struct NearestCentre : Sound {
  static constexpr bool kOutwardCentre = false;
};

struct LohnerOptions {
  int order = 12;          // p: Taylor polynomial of degree p - 1, remainder of order p
  double inflation = 0.1;  // relative inflation of the Picard candidate
  double absolute_inflation = 1e-14;
  int picard_iterations = 10;
};

template <int N>
struct LohnerSet {
  using Mat = Eigen::Matrix<double, N, N>;
  std::array<double, N> u{};
  Mat A = Mat::Identity();
  IVec<N> r{};

  static LohnerSet box(const IVec<N>& x) {
    LohnerSet s;
    for (int i = 0; i < N; ++i) {
      s.u[i] = ia::median(x[i]);
      s.r[i] = x[i] - Interval(s.u[i]);
    }
    return s;
  }
  /// u + A [r], in interval arithmetic.
  IVec<N> hull() const {
    IVec<N> x;
    for (int i = 0; i < N; ++i) {
      Interval s(u[i]);
      for (int j = 0; j < N; ++j) s += Interval(A(i, j)) * r[j];
      x[i] = s;
    }
    return x;
  }
};

template <int N>
struct LohnerStep {
  bool ok = false;
  IVec<N> apriori{}, whole{}, end{};
};

template <int N, class Policy = Sound>
class Lohner {
 public:
  using Set = LohnerSet<N>;
  using Mat = typename Set::Mat;
  using IMat = std::array<std::array<Interval, N>, N>;

  explicit Lohner(LohnerOptions o = {}) : o_(o) {}
  const LohnerOptions& options() const { return o_; }

  /// One step of length h (an enclosure of the true step, h > 0) from time t (an enclosure).
  /// On success s becomes the set at t + h.
  template <class F>
  LohnerStep<N> step(const F& f, Set& s, const Interval& t, const Interval& h) const {
    LohnerStep<N> out;
    const IVec<N> X = s.hull();
    const Interval s_range(0.0, h.upper());
    const Interval T = t + s_range;
    if (!apriori(f, X, T, s_range, out.apriori)) return out;
    const int p = o_.order;
    // remainder coefficient over the a-priori box and the whole step
    IVec<N> rem_coef;
    {
      std::array<Interval, N> b = out.apriori;
      const auto c = solution_coefficients<Interval, N>(f, T, b, p);
      for (int i = 0; i < N; ++i) rem_coef[i] = c[static_cast<std::size_t>(p)][i];
    }
    // centre: T(u)
    IVec<N> uc;
    for (int i = 0; i < N; ++i) uc[i] = Interval(s.u[i]);
    const auto zc = solution_coefficients<Interval, N>(f, t, uc, p - 1);
    IVec<N> z = horner(zc, h);
    if constexpr (!Policy::kOutwardCentre) {
      for (int i = 0; i < N; ++i) {
        double acc = ia::median(zc[static_cast<std::size_t>(p - 1)][i]);
        for (int k = p - 2; k >= 0; --k) acc = acc * ia::median(h) + ia::median(zc[static_cast<std::size_t>(k)][i]);
        z[i] = Interval(acc);
      }
    }
    const Interval hp = ia::powi(h, p);
    if constexpr (Policy::kRemainder) {
      for (int i = 0; i < N; ++i) z[i] += rem_coef[i] * hp;
    }
    // the hull: coefficients with gradients (variational equation)
    std::array<Grad<N>, N> xg;
    for (int i = 0; i < N; ++i) xg[i] = Grad<N>::seed(X[i], i);
    const auto zg = solution_coefficients<Grad<N>, N>(f, Grad<N>(t), xg, p - 1);
    IMat J{};
    IVec<N> whole{};
    for (int i = 0; i < N; ++i) {
      Interval w = zg[static_cast<std::size_t>(p - 1)][i].v;
      std::array<Interval, N> g = zg[static_cast<std::size_t>(p - 1)][i].d;
      for (int k = p - 2; k >= 0; --k) {
        const auto& c = zg[static_cast<std::size_t>(k)][i];
        w = w * s_range + c.v;
        for (int j = 0; j < N; ++j) g[j] = g[j] * h + c.d[j];
      }
      if constexpr (Policy::kRemainder) w += rem_coef[i] * ia::powi(s_range, p);
      J[i] = g;
      whole[i] = w;
    }
    for (int i = 0; i < N; ++i) out.whole[i] = meet(whole[i], out.apriori[i]);
    // Lohner's QR step
    IMat JA{};
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        Interval acc(0.0);
        for (int k = 0; k < N; ++k) acc += J[i][k] * Interval(s.A(k, j));
        JA[i][j] = acc;
      }
    IVec<N> direct = z;  // z + (J A) r: an enclosure of its own
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) direct[i] += JA[i][j] * s.r[j];
    IVec<N> via_q;
    if (!rewrap(s, z, JA, via_q)) return out;
    for (int i = 0; i < N; ++i) out.end[i] = meet(direct[i], via_q[i]);
    out.ok = true;
    return out;
  }

  /// Lohner's QR re-wrapping of the set {z + M r : r in [r]} (z, M intervals; [r] = s.r): the new
  /// centre mid(z), the basis Q of mid(M) (columns sorted), [r'] = ([Q^-1] M) [r] + [Q^-1](z - mid z).
  /// The same for a step (M = [J] A) and for a reset map x -> g(x) (M = [Dg] A). hull: the
  /// new set's hull. False when Q^-1 cannot be enclosed (s unchanged).
  static bool rewrap(Set& s, const IVec<N>& z, const IMat& M, IVec<N>& hull) {
    for (int i = 0; i < N; ++i) {  // an unbounded centre or matrix has no mid point to wrap around
      if (!std::isfinite(z[i].lower()) || !std::isfinite(z[i].upper())) return false;
      for (int j = 0; j < N; ++j)
        if (!std::isfinite(M[i][j].lower()) || !std::isfinite(M[i][j].upper())) return false;
    }
    Set next;
    for (int i = 0; i < N; ++i) next.u[i] = ia::median(z[i]);
    next.A = orthonormal_basis(M, s.r);
    IMat Qi{};
    if (!inverse_enclosure(next.A, Qi)) return false;
    for (int i = 0; i < N; ++i) {
      Interval acc(0.0);
      for (int k = 0; k < N; ++k) acc += Qi[i][k] * (z[k] - Interval(next.u[k]));
      for (int j = 0; j < N; ++j) {
        Interval m(0.0);
        for (int k = 0; k < N; ++k) m += Qi[i][k] * M[k][j];
        acc += m * s.r[j];
      }
      next.r[i] = acc;
    }
    hull = next.hull();
    s = next;
    return true;
  }

 private:
  template <class F>
  bool apriori(const F& f, const IVec<N>& X, const Interval& T, const Interval& s_range, IVec<N>& B) const {
    const IVec<N> f0 = rhs_box<N>(f, T, X);
    IVec<N> cand;
    for (int i = 0; i < N; ++i) cand[i] = X[i] + s_range * f0[i];
    if constexpr (!Policy::kInflate) {
      B = cand;
      return true;
    }
    for (int it = 0; it < o_.picard_iterations; ++it) {
      for (int i = 0; i < N; ++i) {
        const double d =
            o_.inflation * ia::width(cand[i]) + o_.absolute_inflation * (1.0 + std::abs(ia::median(cand[i])));
        cand[i] = cand[i] + Interval(-d, d);
      }
      const IVec<N> fb = rhs_box<N>(f, T, cand);
      IVec<N> img;
      bool inside = true;
      for (int i = 0; i < N; ++i) {
        img[i] = X[i] + s_range * fb[i];
        inside = inside && ia::subset(img[i], cand[i]);
      }
      if (inside) {
        B = img;
        return true;
      }
      cand = img;  // the Picard iterate, inflated afresh (a hull would compound the inflation)
    }
    return false;
  }

  /// a ∩ b. Both contain the true value, so they overlap; where a twin breaks that, b.
  static Interval meet(const Interval& a, const Interval& b) {
    if (a.upper() < b.lower() || b.upper() < a.lower()) {
      if constexpr (std::is_same_v<Policy, Sound>) throw std::logic_error("Lohner: disjoint enclosures");
      return b;
    }
    return ia::intersect(a, b);
  }

  static IVec<N> horner(const std::vector<std::array<Interval, N>>& c, const Interval& h) {
    const int top = static_cast<int>(c.size()) - 1;
    IVec<N> y = c[static_cast<std::size_t>(top)];
    for (int k = top - 1; k >= 0; --k)
      for (int i = 0; i < N; ++i) y[i] = y[i] * h + c[static_cast<std::size_t>(k)][i];
    return y;
  }

  /// Q of the QR factorisation of mid(JA) with columns sorted by |column| * width(r_column).
  static Mat orthonormal_basis(const IMat& JA, const IVec<N>& r) {
    Mat M;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) M(i, j) = ia::median(JA[i][j]);
    std::array<int, N> order;
    std::iota(order.begin(), order.end(), 0);
    std::array<double, N> weight;
    for (int j = 0; j < N; ++j) weight[j] = M.col(j).norm() * ia::width(r[j]);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return weight[a] > weight[b]; });
    Mat P;
    for (int j = 0; j < N; ++j) P.col(j) = M.col(order[j]);
    Eigen::HouseholderQR<Mat> qr(P);
    Mat Q = qr.householderQ();
    if (!Q.allFinite()) Q = Mat::Identity();
    return Q;
  }

  /// Encloses Q^-1 entrywise (see the header: Q^T plus a Neumann-series bound).
  static bool inverse_enclosure(const Mat& Q, IMat& Qi) {
    double eps = 0.0, cnorm = 0.0;
    for (int i = 0; i < N; ++i) {
      Interval row(0.0), crow(0.0);
      for (int j = 0; j < N; ++j) {
        Interval e(i == j ? 1.0 : 0.0);
        for (int k = 0; k < N; ++k) e -= Interval(Q(k, i)) * Interval(Q(k, j));  // (Q^T Q)_ij
        row += ia::abs(e);
        crow += Interval(std::abs(Q(j, i)));
      }
      eps = std::max(eps, row.upper());
      cnorm = std::max(cnorm, crow.upper());
    }
    if (!(eps < 0.5)) return false;
    const Interval theta = Interval(eps) * Interval(cnorm) / (Interval(1.0) - Interval(eps));
    const Interval pad(-theta.upper(), theta.upper());
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) Qi[i][j] = Interval(Q(j, i)) + pad;
    return true;
  }

  LohnerOptions o_;
};

}  // namespace ftaudit::lemmas::reach
