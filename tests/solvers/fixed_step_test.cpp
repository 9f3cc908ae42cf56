#include "src/solvers/fixed_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ftaudit::sim {
namespace {

// y' = y: one step of h from y0 = 1 is the method's truncated exponential series,
// Euler 1 + h, RK4 1 + h + h^2/2 + h^3/6 + h^4/24.
TEST(FixedStepper, OneStepOnYPrimeEqualsYIsTheTruncatedExponentialSeries) {
  auto f = [](double, const double* y, double* dy) { dy[0] = y[0]; };
  for (const double h : {0.1, 0.01}) {
    double y = 1.0;
    EXPECT_EQ(FixedStepper(FixedStepMethod::euler, 1).step(f, 0.0, h, &y), 1);
    EXPECT_DOUBLE_EQ(y, 1.0 + h);
    y = 1.0;
    EXPECT_EQ(FixedStepper(FixedStepMethod::rk4, 1).step(f, 0.0, h, &y), 4);
    EXPECT_NEAR(y, 1.0 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24, 4e-16);
  }
}

// A non-autonomous, coupled, nonlinear system with a known solution: x = sin t, v = cos t from
// y' = (v, -x) + (x^2 + v^2 - 1) (t, 1) (the second term vanishes on the solution). Halving h
// divides the global error at t = 1 by 2^p: p = 1 for Euler, 4 for RK4.
TEST(FixedStepper, GlobalErrorsShrinkAtTheMethodsOrders) {
  auto f = [](double t, const double* y, double* dy) {
    const double q = y[0] * y[0] + y[1] * y[1] - 1.0;
    dy[0] = y[1] + q * t;
    dy[1] = -y[0] + q;
  };
  auto error = [&](FixedStepMethod m, int steps) {
    FixedStepper st(m, 2);
    std::vector<double> y = {0.0, 1.0};
    const double h = 1.0 / steps;
    for (int k = 0; k < steps; ++k) st.step(f, k * h, h, y.data());
    return std::hypot(y[0] - std::sin(1.0), y[1] - std::cos(1.0));
  };
  const double euler = std::log2(error(FixedStepMethod::euler, 200) / error(FixedStepMethod::euler, 400));
  const double rk4 = std::log2(error(FixedStepMethod::rk4, 20) / error(FixedStepMethod::rk4, 40));
  EXPECT_NEAR(euler, 1.0, 0.05);
  EXPECT_NEAR(rk4, 4.0, 0.1);
}

}  // namespace
}  // namespace ftaudit::sim
