#include "src/core/vector_trig.hpp"

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FTAUDIT_LIBMVEC 1
extern "C" {
// glibc's libmvec, AVX2 variants (the x86_64 vector function ABI names).
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_sin(__m256d);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_cos(__m256d);
}
#endif

namespace ftaudit {

std::string to_string(TrigMath m) {
  return m == TrigMath::libm ? "libm" : "libmvec";
}

bool libmvec_available() {
#ifdef FTAUDIT_LIBMVEC
  static const bool ok = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return ok;
#else
  return false;
#endif
}

namespace {
Trig4 scalar(const std::array<double, 4>& xs, const std::array<double, 4>& xc) {
  Trig4 r{};
  for (std::size_t i = 0; i < 4; ++i) {
    if (xs[i] == xc[i]) {
      ::sincos(xs[i], &r.s[i], &r.c[i]);
    } else {
      r.s[i] = std::sin(xs[i]);
      r.c[i] = std::cos(xc[i]);
    }
  }
  return r;
}
#ifdef FTAUDIT_LIBMVEC
__attribute__((target("avx2,fma"))) Trig4 vector(double s0, double s1, double s2, double s3, double c0, double c1,
                                                 double c2, double c3) {
  Trig4 r{};
  _mm256_storeu_pd(r.s.data(), _ZGVdN4v_sin(_mm256_set_pd(s3, s2, s1, s0)));
  _mm256_storeu_pd(r.c.data(), _ZGVdN4v_cos(_mm256_set_pd(c3, c2, c1, c0)));
  return r;
}
#endif
}  // namespace

namespace detail {
Trig4 sin_cos4(double s0, double s1, double s2, double s3, double c0, double c1, double c2, double c3, TrigMath m) {
#ifdef FTAUDIT_LIBMVEC
  if (m == TrigMath::libmvec && libmvec_available()) return vector(s0, s1, s2, s3, c0, c1, c2, c3);
#endif
  (void)m;
  return scalar({s0, s1, s2, s3}, {c0, c1, c2, c3});
}
}  // namespace detail

}  // namespace ftaudit
