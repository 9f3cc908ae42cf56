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

/// sin of xs and cos of xc, lane by lane (libm: one sincos where xs[i] == xc[i]).
Trig4 sin_cos4(const std::array<double, 4>& xs, const std::array<double, 4>& xc, TrigMath m);
/// true when TrigMath::libmvec really uses libmvec (x86-64 with AVX2 and FMA).
bool libmvec_available();

}  // namespace ftaudit
