// PiecewisePoly (src/observer/piecewise_poly.hpp): one polynomial per step in powers of
// t - t_n, evaluated at the step holding t whatever the cursor.
#include "src/observer/piecewise_poly.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>

namespace {
using ftaudit::sim::PiecewisePoly;

// p = -1 at t = 0; on [0, 1]: 2 + 3 (t - 1); on [1, 3]: 2 + 0.5 (t - 3) + 0.25 (t - 3)^2
// (continuous: at a step end either neighbour may answer)
PiecewisePoly three_steps() {
  PiecewisePoly p;
  p.start(0.0, -1.0);
  const std::array<double, 2> a{2.0, 3.0};
  p.append(1.0, a.begin(), a.end());
  p.begin_step();
  p.push_coefficient(2.0);
  p.push_coefficient(0.5);
  p.push_coefficient(0.25);
  p.end_step(3.0);
  return p;
}

double exact(double t) {
  if (t <= 1.0) return 2.0 + 3.0 * (t - 1.0);
  return 2.0 + 0.5 * (t - 3.0) + 0.25 * (t - 3.0) * (t - 3.0);
}

TEST(PiecewisePoly, EvaluatesTheStepHoldingTWhateverTheCursor) {
  const PiecewisePoly p = three_steps();
  EXPECT_EQ(p.steps(), 2);
  EXPECT_EQ(p.back(), 3.0);
  for (std::size_t start : {0U, 1U, 2U, 7U}) {
    for (double t : {0.0, 0.25, 1.0, 1.5, 2.999, 3.0}) {
      std::size_t cursor = start;
      EXPECT_DOUBLE_EQ(p.eval(t, cursor), exact(t)) << "t = " << t << ", cursor " << start;
      if (t != 0.0 && t != 1.0 && t != 3.0) {
        EXPECT_EQ(cursor, t < 1.0 ? 1U : 2U) << "t = " << t;
      }
    }
  }
}

TEST(PiecewisePoly, AForwardSweepAndRandomAccessGiveTheSameBits) {
  const PiecewisePoly p = three_steps();
  std::size_t forward = 0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 3.0 * k / 300.0;
    std::size_t fresh = 0;
    EXPECT_EQ(p.eval(t, forward), p.eval(t, fresh)) << "t = " << t;
  }
}

TEST(PiecewisePoly, StepZeroIsTheConstantAtTheStart) {
  PiecewisePoly p;
  p.start(0.0, 1.0);
  std::size_t cursor = 0;
  EXPECT_EQ(p.steps(), 0);
  EXPECT_EQ(p.eval(0.0, cursor), 1.0);
  ASSERT_EQ(p.last_coefficients().size(), 1U);
  const PiecewisePoly q = three_steps();
  ASSERT_EQ(q.last_coefficients().size(), 3U);
  EXPECT_EQ(q.last_coefficients()[2], 0.25);
}

}  // namespace
