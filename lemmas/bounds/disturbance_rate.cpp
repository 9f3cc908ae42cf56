// D1 = sup |d'(t)| enclosure; mathematics in disturbance_rate.hpp.
#include "lemmas/bounds/disturbance_rate.hpp"

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "src/core/error.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

constexpr mpfr_prec_t kPrec = 128;

// Closed interval [lo, hi] of MPFR numbers; every operation rounds lo down and hi up.
class MI {
 public:
  MI() {
    mpfr_init2(lo_, kPrec);
    mpfr_init2(hi_, kPrec);
    mpfr_set_zero(lo_, 1);
    mpfr_set_zero(hi_, 1);
  }
  MI(const MI& o) : MI() {
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
  }
  MI& operator=(const MI& o) {
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
    return *this;
  }
  ~MI() {
    mpfr_clear(lo_);
    mpfr_clear(hi_);
  }
  mpfr_ptr lo() { return lo_; }
  mpfr_ptr hi() { return hi_; }
  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }

 private:
  mpfr_t lo_, hi_;
};

MI add(const MI& a, const MI& b) {
  MI r;
  mpfr_add(r.lo(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_add(r.hi(), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}

MI neg(const MI& a) {
  MI r;
  mpfr_neg(r.lo(), a.hi(), MPFR_RNDD);
  mpfr_neg(r.hi(), a.lo(), MPFR_RNDU);
  return r;
}

MI mul(const MI& a, const MI& b) {
  MI r;
  mpfr_t t;
  mpfr_init2(t, kPrec);
  mpfr_srcptr as[2] = {a.lo(), a.hi()};
  mpfr_srcptr bs[2] = {b.lo(), b.hi()};
  bool first = true;
  for (auto* x : as) {
    for (auto* y : bs) {
      mpfr_mul(t, x, y, MPFR_RNDD);
      if (first || mpfr_less_p(t, r.lo())) mpfr_set(r.lo(), t, MPFR_RNDD);
      mpfr_mul(t, x, y, MPFR_RNDU);
      if (first || mpfr_greater_p(t, r.hi())) mpfr_set(r.hi(), t, MPFR_RNDU);
      first = false;
    }
  }
  mpfr_clear(t);
  return r;
}

MI abs_hull(const MI& a) {  // |a| for every point of a
  MI r;
  if (mpfr_sgn(a.lo()) >= 0) {
    mpfr_set(r.lo(), a.lo(), MPFR_RNDD);
    mpfr_set(r.hi(), a.hi(), MPFR_RNDU);
  } else if (mpfr_sgn(a.hi()) <= 0) {
    mpfr_neg(r.lo(), a.hi(), MPFR_RNDD);
    mpfr_neg(r.hi(), a.lo(), MPFR_RNDU);
  } else {
    mpfr_set_zero(r.lo(), 1);
    mpfr_neg(r.hi(), a.lo(), MPFR_RNDU);
    if (mpfr_greater_p(a.hi(), r.hi())) mpfr_set(r.hi(), a.hi(), MPFR_RNDU);
  }
  return r;
}

// sin or cos over a narrow interval x: value at x.lo, widened by width(x) (Lipschitz 1).
MI trig(const MI& x, bool is_sin) {
  MI r;
  mpfr_t w;
  mpfr_init2(w, kPrec);
  mpfr_sub(w, x.hi(), x.lo(), MPFR_RNDU);
  if (is_sin) {
    mpfr_sin(r.lo(), x.lo(), MPFR_RNDD);
    mpfr_sin(r.hi(), x.lo(), MPFR_RNDU);
  } else {
    mpfr_cos(r.lo(), x.lo(), MPFR_RNDD);
    mpfr_cos(r.hi(), x.lo(), MPFR_RNDU);
  }
  mpfr_sub(r.lo(), r.lo(), w, MPFR_RNDD);
  mpfr_add(r.hi(), r.hi(), w, MPFR_RNDU);
  if (mpfr_cmp_si(r.lo(), -1) < 0) mpfr_set_si(r.lo(), -1, MPFR_RNDD);
  if (mpfr_cmp_si(r.hi(), 1) > 0) mpfr_set_si(r.hi(), 1, MPFR_RNDU);
  mpfr_clear(w);
  return r;
}

MI from_box(const std::string& field, const std::array<double, 2>& box) {
  FTAUDIT_THROW_UNLESS(std::isfinite(box[0]) && std::isfinite(box[1]) && box[0] <= box[1], field,
                       "[" + detail::to_repr(box[0]) + ", " + detail::to_repr(box[1]) + "]",
                       "finite [lo, hi] with lo <= hi");
  MI r;
  mpfr_set_d(r.lo(), box[0], MPFR_RNDD);  // exact: 128 bits hold any double
  mpfr_set_d(r.hi(), box[1], MPFR_RNDU);
  return r;
}

}  // namespace

RateEnclosure enclose_disturbance_rate(const DisturbanceSpec& spec, long max_evaluations) {
  FTAUDIT_THROW_UNLESS(std::isfinite(spec.horizon) && spec.horizon > 0.0 && spec.horizon <= 1e6, "disturbance.horizon",
                       spec.horizon, "(0, 1e6] s");
  FTAUDIT_THROW_UNLESS(max_evaluations >= 1 && max_evaluations <= (1L << 24), "max_evaluations", max_evaluations,
                       "[1, 2^24]");
  const MI a1 = from_box("disturbance.a1", spec.a1);
  const MI a2 = from_box("disturbance.a2", spec.a2);
  const MI w1 = from_box("disturbance.w1", spec.w1);
  const MI w2 = from_box("disturbance.w2", spec.w2);
  const MI c1 = mul(a1, w1);  // f = c1 cos(w1 t) + c2 sin(w2 t)
  const MI c2 = neg(mul(a2, w2));
  // M = |a1| |w1|^3 + |a2| |w2|^3 (upper bound of |f''|).
  auto cube = [](const MI& x) {
    const MI ax = abs_hull(x);
    return mul(mul(ax, ax), ax);
  };
  const MI M = add(mul(abs_hull(a1), cube(w1)), mul(abs_hull(a2), cube(w2)));

  RateEnclosure out;
  out.curvature_bound = mpfr_get_d(M.hi(), MPFR_RNDU);
  struct Node {
    double t, lo, hi;  // |f(t)| in [lo, hi]
  };
  double best_lo = 0.0;
  auto eval = [&](double t) {  // t is a dyadic double: exact in MPFR
    MI tt;
    mpfr_set_d(tt.lo(), t, MPFR_RNDD);
    mpfr_set_d(tt.hi(), t, MPFR_RNDU);
    const MI f = add(mul(c1, trig(mul(w1, tt), false)), mul(c2, trig(mul(w2, tt), true)));
    const MI af = abs_hull(f);
    Node n{t, mpfr_get_d(af.lo(), MPFR_RNDD), mpfr_get_d(af.hi(), MPFR_RNDU)};
    ++out.nodes;
    if (n.lo > best_lo) {
      best_lo = n.lo;
      out.t_argmax = t;
    }
    return n;
  };
  // Upper bound of |f| on a cell: max endpoint bound + M w^2 / 8, rounded up.
  mpfr_t s;
  mpfr_init2(s, kPrec);
  auto cell_bound = [&](const Node& l, const Node& r) {
    mpfr_set_d(s, r.t - l.t, MPFR_RNDU);  // exact: dyadic cells
    mpfr_mul(s, s, s, MPFR_RNDU);
    mpfr_mul(s, s, M.hi(), MPFR_RNDU);
    mpfr_div_ui(s, s, 8, MPFR_RNDU);
    mpfr_add_d(s, s, std::max(l.hi, r.hi), MPFR_RNDU);
    return mpfr_get_d(s, MPFR_RNDU);
  };

  // Coarse grid of dyadic step h0 (at most 1024 cells), then bisection of every
  // cell whose bound could still exceed the best attained value by more than tol.
  double h = std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(spec.horizon))));
  while (spec.horizon / (h / 2.0) <= 1024.0) h /= 2.0;
  const long steps = static_cast<long>(std::ceil(spec.horizon / h));
  std::vector<std::pair<Node, Node>> work;
  Node prev = eval(0.0);
  for (long k = 1; k <= steps; ++k) {
    const Node cur = eval(k == steps ? spec.horizon : static_cast<double>(k) * h);
    work.emplace_back(prev, cur);
    prev = cur;
  }
  constexpr double kTol = 1e-13;
  constexpr double kMinWidth = 0x1p-40;
  double hi = 0.0;
  out.step = h;
  while (!work.empty()) {
    const auto [l, r] = work.back();
    work.pop_back();
    const double bound = cell_bound(l, r);
    const double w = r.t - l.t;
    if (bound <= best_lo + kTol || w <= kMinWidth || out.nodes >= max_evaluations) {
      hi = std::max(hi, bound);
      out.step = std::min(out.step, w);
      continue;
    }
    const Node m = eval(l.t + 0.5 * w);  // exact midpoint of a dyadic cell
    work.emplace_back(l, m);
    work.emplace_back(m, r);
  }
  mpfr_clear(s);
  out.lo = best_lo;
  out.hi = hi;
  return out;
}

}  // namespace ftaudit::lemmas::bounds
