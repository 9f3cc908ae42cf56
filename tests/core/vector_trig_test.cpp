// sin_cos4 (src/core/vector_trig.hpp): libm is the scalar functions bit for bit; libmvec is
// within glibc's documented 4 ulp of them (measured over a wide range of arguments); the ulp
// check itself rejects a wrong lane (mutated twin).
#include "src/core/vector_trig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace {
using namespace ftaudit;

/// Distance in units in the last place between two finite doubles of the same sign region.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  auto key = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;  // monotone in x
  };
  return std::fabs(static_cast<double>(key(a) - key(b)));
}

std::vector<std::array<double, 4>> arguments() {
  std::vector<std::array<double, 4>> v;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> small(-4.0, 4.0), wide(-2000.0, 2000.0), tiny(-1e-6, 1e-6);
  for (int i = 0; i < 20000; ++i) v.push_back({small(rng), wide(rng), tiny(rng), small(rng) * 30.0});
  v.push_back({0.0, -0.0, 1e-300, -1e-300});
  v.push_back({M_PI, M_PI / 2, -M_PI, 1e6 + 0.5});
  return v;
}

TEST(VectorTrig, LibmIsTheScalarFunctionsBitForBit) {
  for (const auto& x : arguments()) {
    std::array<double, 4> xc = x;
    xc[3] = 0.7 * x[3];  // one lane with different arguments for sin and cos
    const Trig4 r = sin_cos4(x, xc, TrigMath::libm);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(r.s[i], std::sin(x[i])) << "x = " << x[i];
      EXPECT_EQ(r.c[i], std::cos(xc[i])) << "x = " << xc[i];
    }
  }
}

TEST(VectorTrig, LibmvecIsWithinFourUlpOfLibm) {
  if (!libmvec_available()) GTEST_SKIP() << "no AVX2 and FMA: TrigMath::libmvec is libm here";
  double worst = 0.0;
  for (const auto& x : arguments()) {
    std::array<double, 4> xc = x;
    xc[3] = 0.7 * x[3];
    const Trig4 v = sin_cos4(x, xc, TrigMath::libmvec);
    for (std::size_t i = 0; i < 4; ++i) {
      const double es = ulps(v.s[i], std::sin(x[i])), ec = ulps(v.c[i], std::cos(xc[i]));
      worst = std::max({worst, es, ec});
      ASSERT_LE(es, 4.0) << "sin(" << x[i] << ")";
      ASSERT_LE(ec, 4.0) << "cos(" << xc[i] << ")";
    }
  }
  RecordProperty("worst_ulp", std::to_string(worst));
}

TEST(VectorTrig, TheUlpCheckRejectsAWrongLane) {
  // twin: lanes 0 and 1 swapped, and one result off by 8 ulp, must fail the 4-ulp check
  const std::array<double, 4> x{0.3, 1.1, -2.0, 0.5};
  const Trig4 r = sin_cos4(x, x, TrigMath::libm);
  EXPECT_GT(ulps(r.s[1], std::sin(x[0])), 4.0);
  double off = r.s[2];
  for (int k = 0; k < 8; ++k) off = std::nextafter(off, 1.0);
  EXPECT_GT(ulps(off, std::sin(x[2])), 4.0);
  EXPECT_EQ(ulps(off, std::sin(x[2])), 8.0);
}

}  // namespace
