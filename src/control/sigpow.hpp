#pragma once
// Powers of signed errors.
//   sig^p(x) = sign(x) |x|^p  (the paper's "sign^p", eq. 18 and the exponents
//   r(v-1)+1, r(w-1)+1 of eqs. 32, 55), abspow(x, p) = |x|^p, ipow(x, n) = x^n.
// Why sig-powers: in eq. 33 the term Omega e^{2r-1} * e^{r(v-1)+1} must equal
// Omega |e|^{r(v+1)} >= 0 for every sign of e; with e^{2r-1} odd this holds only
// if e^{r(v-1)+1} is read as sig^{r(v-1)+1}(e). Same for w and for eq. 18, where
// d~ * sig^iota(d~) = |d~|^{1+iota} is what eq. 23 uses.
// Dual overloads propagate d/dx sig^p(x) = p |x|^{p-1} x' (x' = 0 gives 0).
#include <cmath>

#include "src/core/dual.hpp"
#include "src/core/ipow.hpp"
#include "src/core/upow.hpp"

namespace ftaudit::sim {

using ftaudit::ipow;
using ftaudit::upow;

inline double sigpow(double x, double p) {
  if (x == 0.0) return 0.0;
  const double m = upow(std::fabs(x), p);
  return x > 0.0 ? m : -m;
}
inline double abspow(double x, double p) {
  return upow(std::fabs(x), p);
}
inline Dual sigpow(Dual x, double p) {
  if (x.v == 0.0) {
    // p >= 1: derivative p|0|^{p-1} x' (0 for p > 1, x' for p = 1);
    // p < 1: the power is not differentiable at 0 (reported as inf unless x' = 0).
    if (x.d == 0.0) return {0.0, 0.0};
    if (p > 1.0) return {0.0, 0.0};
    if (p == 1.0) return {0.0, x.d};
    return {0.0, x.d > 0 ? HUGE_VAL : -HUGE_VAL};
  }
  const double a = std::fabs(x.v);
  const double m = upow(a, p);
  return {x.v > 0.0 ? m : -m, p * (m / a) * x.d};
}
/// x^p for x > 0 (Omega^{(v-1)/2} and the like).
[[gnu::always_inline]] inline double ppow(double x, double p) {
  return upow(x, p);
}
[[gnu::always_inline]] inline Dual ppow(Dual x, double p) {
  if (p == 1.0) return x;  // the same numbers (m = x.v, m / x.v = 1) without a division
  const double m = upow(x.v, p);
  return {m, p * (m / x.v) * x.d};
}

}  // namespace ftaudit::sim
