#include "src/core/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/jet.hpp"

namespace ftaudit {
namespace {

TEST(SincosOf, DoublesGiveStdSinAndCos) {
  for (const double x : {-3.0, -0.5, 0.0, 1e-300, 0.7, 2.5, 40.0}) {
    const auto [s, c] = sincos_of(x);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
}

TEST(SincosOf, JetsGiveTheSeriesOfSinAndCos) {
  const Jet a = Jet::variable(4, 0.7) * Jet::variable(4, -1.3);
  const auto [s, c] = sincos_of(a);
  const Jet s0 = sin(a), c0 = cos(a);
  ASSERT_EQ(s.order(), 4);
  for (int k = 0; k <= 4; ++k) {
    EXPECT_EQ(s[k], s0[k]);
    EXPECT_EQ(c[k], c0[k]);
  }
  EXPECT_NE(s[1], c[1]);  // not the same series twice
}

}  // namespace
}  // namespace ftaudit
