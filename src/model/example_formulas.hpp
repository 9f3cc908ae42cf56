#pragma once
// The f_i, g_i of the built-in examples, written once and shared by the plant of order 2
// (src/model/plant.hpp: its closed-form fast paths take the sines and cosines of one sincos)
// and the plant of order n (src/model/order_n_plant.hpp: its Taylor series). Each formula
// takes sin and cos of its argument (s, c), so that every caller gets the same numbers, bit for
// bit, whatever computed them. T: double, Dual, Jet, ...
//  - numerical example (Sec. 4.1) and the chain of order n:
//      f_1 = sin x1 + 0.1 cos x1,         g_1 = 1 + 0.3 sin x1 + 0.5 cos x1
//      f_i = 0.3 sin x_i + 0.2 cos x_i,   g_i = 1 + 0.2 sin x_i + 0.4 cos x_i   (i >= 2)
//  - single-link arm (Sec. 4.2): J q'' + B q' + mgl sin q = u + d:
//      f_1 = 0, g_1 = 1, f_2 = -(mgl sin x1 + B x2) / J, g_2 = 1 / J
//  - arm driven by a DC motor (motor-arm): M q'' + B q' + N sin q = I, L I' + R I + K_B q' = V:
//      f_2 = -(N sin x1 + B x2) / M, g_2 = 1 / M, f_3 = -(R x3 + K_B x2) / L, g_3 = 1 / L
// A plant's mismatch scale s multiplies each formula (s f, s g); the arm's divide after it.
// Decimal constants go through FTAUDIT_DECIMAL (src/core/literal.hpp): for double, Dual and Jet
// it is T(0.1), the same bits; the interval types of lemmas/reach enclose the decimal instead.
#include "src/core/literal.hpp"

namespace ftaudit::sim::formulas {

template <class T>
T f1_numerical(const T& s, const T& c) {
  return s + FTAUDIT_DECIMAL(T, 0.1) * c;
}
template <class T>
T g1_numerical(const T& s, const T& c) {
  return T(1.0) + FTAUDIT_DECIMAL(T, 0.3) * s + FTAUDIT_DECIMAL(T, 0.5) * c;
}
template <class T>
T fi_numerical(const T& s, const T& c) {
  return FTAUDIT_DECIMAL(T, 0.3) * s + FTAUDIT_DECIMAL(T, 0.2) * c;
}
template <class T>
T gi_numerical(const T& s, const T& c) {
  return T(1.0) + FTAUDIT_DECIMAL(T, 0.2) * s + FTAUDIT_DECIMAL(T, 0.4) * c;
}
/// -scale (a sin x1 + b x2) / m: the arm's f_2 (a = mgl, b = B, m = J) and the motor-arm's
/// (a = N, b = B, m = M). P: the parameters' type (double for the simulator; an enclosure of
/// them for lemmas/reach), each converted to T as it enters.
template <class T, class P = double>
T f2_arm(const P& scale, const P& a, const P& b, const P& m, const T& sin_x1, const T& x2) {
  return T(-scale) * (T(a) * sin_x1 + T(b) * x2) / T(m);
}
/// scale / m: the arm's g_2 (m = J).
template <class T, class P = double>
T g2_arm(const P& scale, const P& m) {
  return T(scale) / T(m);
}

}  // namespace ftaudit::sim::formulas
