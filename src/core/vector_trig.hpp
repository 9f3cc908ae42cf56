#pragma once
// sin of four arguments and cos of four arguments in one call. The closed loop needs, at
// every evaluation of the control law, sin and cos of omega t (x_d), x1 (f1, g1), x2 (f2, g2),
// sin(w1 t) and cos(w2 t) (d); at every right-hand side those of x1, x2, w1 t, w2 t. Done as
// separate scalar calls they were a third of a run.
//   TrigMath::libm     glibc's scalar sin, cos, sincos: correctly rounded, so the same bits
//                      on every machine (the default).
//   TrigMath::libmvec  glibc's vector math library libmvec (AVX2: _ZGVdN4v_sin, _ZGVdN4v_cos):
//                      at most 4 ulp from the true value (glibc manual, "Known Maximum Errors
//                      in Math Functions"); tests/core/vector_trig_test.cpp measures it against
//                      libm. Where the CPU lacks AVX2 and FMA it falls back to libm.
#include <array>
#include <string>

namespace ftaudit {

enum class TrigMath { libm, libmvec };
std::string to_string(TrigMath);

struct Trig4 {
  std::array<double, 4> s, c;  // s[i] = sin xs[i], c[i] = cos xc[i]
};

namespace detail {
// The eight arguments travel in registers: a vector loaded from memory just written by
// scalar stores stalls on store forwarding (measured: 30 ns a call instead of 11).
Trig4 sin_cos4(double s0, double s1, double s2, double s3, double c0, double c1, double c2, double c3, TrigMath m);
}  // namespace detail

/// sin of xs and cos of xc, lane by lane (libm: one sincos where xs[i] == xc[i]).
inline Trig4 sin_cos4(const std::array<double, 4>& xs, const std::array<double, 4>& xc, TrigMath m) {
  return detail::sin_cos4(xs[0], xs[1], xs[2], xs[3], xc[0], xc[1], xc[2], xc[3], m);
}
/// true when TrigMath::libmvec really uses libmvec (x86-64 with AVX2 and FMA).
bool libmvec_available();

}  // namespace ftaudit
