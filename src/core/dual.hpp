#pragma once
// Forward-mode automatic differentiation with one tangent: a + b*eps, eps^2 = 0.
// Used to compute alpha_1' = d/dt alpha_1(x1(t), t) exactly (eq. 55 needs it):
// seed x1 with tangent x1' and t with tangent 1, then the tangent of alpha_1 is
// the total derivative along the flow (chain rule), with no finite differences.
#include <cmath>

namespace ftaudit::sim {

struct Dual {
  double v = 0.0;  // value
  double d = 0.0;  // tangent
  constexpr Dual() = default;
  constexpr Dual(double value, double tangent = 0.0) : v(value), d(tangent) {}  // NOLINT
};

inline Dual operator+(Dual a, Dual b) {
  return {a.v + b.v, a.d + b.d};
}
inline Dual operator-(Dual a, Dual b) {
  return {a.v - b.v, a.d - b.d};
}
inline Dual operator-(Dual a) {
  return {-a.v, -a.d};
}
inline Dual operator*(Dual a, Dual b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
inline Dual operator/(Dual a, Dual b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
inline Dual sin(Dual a) {
  return {std::sin(a.v), std::cos(a.v) * a.d};
}
inline Dual cos(Dual a) {
  return {std::cos(a.v), -std::sin(a.v) * a.d};
}
inline Dual log(Dual a) {
  return {std::log(a.v), a.d / a.v};
}

inline double value(double x) {
  return x;
}
inline double value(Dual x) {
  return x.v;
}

}  // namespace ftaudit::sim
