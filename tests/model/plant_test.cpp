#include "src/model/plant.hpp"
#include "src/scenario/components.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ftaudit::sim;

TEST(Plant, NumericalExampleHasTheSection41Functions) {
  const Plant p = model_plant(default_scenario(Example::numerical));
  const double x1 = 0.4, x2 = -0.7;
  EXPECT_DOUBLE_EQ(p.f1(x1), std::sin(x1) + 0.1 * std::cos(x1));
  EXPECT_DOUBLE_EQ(p.g1(x1), 1 + 0.3 * std::sin(x1) + 0.5 * std::cos(x1));
  EXPECT_DOUBLE_EQ(p.f2(x1, x2), 0.3 * std::sin(x2) + 0.2 * std::cos(x2));
  EXPECT_DOUBLE_EQ(p.g2(x1, x2), 1 + 0.2 * std::sin(x2) + 0.4 * std::cos(x2));
  EXPECT_DOUBLE_EQ(p.d(1.0), 0.1 * std::sin(0.4 * M_PI) + 0.1 * std::cos(0.7 * M_PI));
}

TEST(Plant, RobotArmIsJqddotPlusBqdotPlusMglSinqEqualsUPlusD) {
  Scenario s = default_scenario(Example::robot_arm);
  EXPECT_EQ(s.init.x1, 0.5);
  const Plant p = model_plant(s);
  const double x1 = 0.3, x2 = 0.2, u = 1.7, t = 2.0;
  const double qdd = p.f2(x1, x2) + p.g2(x1, x2) * u + p.d(t);
  const double draw = 0.1 * std::sin(0.4 * M_PI * t) + 0.1 * std::cos(0.7 * M_PI * t);
  EXPECT_NEAR(0.5 * qdd + 1.0 * x2 + 9.8 * std::sin(x1), u + draw, 1e-14);
  EXPECT_EQ(p.f1(x1), 0.0);
  EXPECT_EQ(p.g1(x1), 1.0);
}

TEST(Plant, DerivativesMatchFiniteDifferences) {
  for (Example ex : {Example::numerical, Example::robot_arm}) {
    const Plant p = true_plant(default_scenario(ex));
    const double h = 1e-6, x1 = 0.37, x2 = -0.41, t = 3.3;
    EXPECT_NEAR(p.df1(x1), (p.f1(x1 + h) - p.f1(x1 - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(p.dg1(x1), (p.g1(x1 + h) - p.g1(x1 - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(p.df2_dx1(x1, x2), (p.f2(x1 + h, x2) - p.f2(x1 - h, x2)) / (2 * h), 1e-7);
    EXPECT_NEAR(p.df2_dx2(x1, x2), (p.f2(x1, x2 + h) - p.f2(x1, x2 - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(p.dg2_dx2(x1, x2), (p.g2(x1, x2 + h) - p.g2(x1, x2 - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(p.ddot(t), (p.d(t + h) - p.d(t - h)) / (2 * h), 1e-7);
  }
}

TEST(Plant, TruthScalesTheModelMultiplicatively) {
  Scenario s = default_scenario(Example::numerical);
  s.plant.f1_scale = 1.5;
  s.plant.g2_scale = 0.5;
  const Plant m = model_plant(s), t = true_plant(s);
  EXPECT_DOUBLE_EQ(t.f1(0.2), 1.5 * m.f1(0.2));
  EXPECT_DOUBLE_EQ(t.g2(0.2, 0.1), 0.5 * m.g2(0.2, 0.1));
  EXPECT_DOUBLE_EQ(t.g1(0.2), m.g1(0.2));
}

// The hot path's one-sincos forms must be the formulas with separate sin and cos, bit for
// bit, for both plants, the model and a mismatched truth, over many states (f1, g1 and their
// derivatives against the Dual templates; x_d, x_d' of the reference jet against the Dual
// evaluations): an ulp of difference would move every event time.
TEST(Plant, OneSincosFormsGiveTheSeparateFunctionsBitForBit) {
  for (Example ex : {Example::numerical, Example::robot_arm}) {
    Scenario s = default_scenario(ex);
    s.plant.f1_scale = 1.3;
    s.plant.g1_scale = 0.9;
    s.plant.f2_scale = 0.7;
    s.plant.g2_scale = 1.1;
    for (const Plant& p : {model_plant(s), true_plant(s)})
      for (int i = -200; i <= 200; ++i) {
        const double x1 = 0.0173 * i, x2 = -0.031 * i + 0.2;
        const Plant::AtX1 a = p.at_x1(x1);
        EXPECT_EQ(a.f1, p.f1(x1));
        EXPECT_EQ(a.g1, p.g1(x1));
        EXPECT_EQ(a.df1, p.df1(x1));
        EXPECT_EQ(a.dg1, p.dg1(x1));
        const Dual f1u = p.f1(Dual(x1, 1.0)), g1u = p.g1(Dual(x1, 1.0));
        EXPECT_EQ(a.df1, f1u.d);
        EXPECT_EQ(a.dg1, g1u.d);
        // f2, g2 are defined through at_x2: it is held to the formulas with separate sin, cos
        const Plant::AtX2 b = p.at_x2(x1, x2);
        const bool arm = ex == Example::robot_arm;
        EXPECT_EQ(b.f2, arm ? -p.sf2 * (p.p.mgl * std::sin(x1) + p.p.B * x2) / p.p.J
                            : p.sf2 * (0.3 * std::sin(x2) + 0.2 * std::cos(x2)));
        EXPECT_EQ(b.g2, arm ? p.sg2 / p.p.J : p.sg2 * (1.0 + 0.2 * std::sin(x2) + 0.4 * std::cos(x2)));
        EXPECT_EQ(a.df1, arm ? 0.0 : p.sf1 * (std::cos(x1) - 0.1 * std::sin(x1)));
        EXPECT_EQ(a.dg1, arm ? 0.0 : p.sg1 * (0.3 * std::cos(x1) - 0.5 * std::sin(x1)));
      }
  }
  const Reference ref{0.8, 1.7};
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.05 * i;
    const Reference::Jet j = ref.jet(t);
    const Dual xd = ref.xd(Dual(t, 1.0)), xdd = ref.xd_dot(Dual(t, 1.0));
    EXPECT_EQ(j.xd.v, xd.v);
    EXPECT_EQ(j.xd.d, xd.d);
    EXPECT_EQ(j.xd_dot.v, xdd.v);
    EXPECT_EQ(j.xd_dot.d, xdd.d);
  }
}

// plant.sign_flips (the signs the extraction may have lost): bit k negates term k, for every one
// of the 256 patterns; the closed-form derivatives stay the Dual ones bit for bit, and
// Assumption 1 (g_i >= g_min > 0) holds for each pattern (min of 1 + a sin + b cos is
// 1 - sqrt(a^2 + b^2)).
TEST(Plant, SignFlipsNegateSingleTermsAndKeepDerivativesAndAssumption1) {
  Scenario s = default_scenario(Example::numerical);
  for (int flips = 0; flips < 256; ++flips) {
    s.plant.sign_flips = flips;
    const Plant p = model_plant(s);
    auto sg = [flips](int k) { return (flips >> k) & 1 ? -1.0 : 1.0; };
    for (int i = -20; i <= 20; ++i) {
      const double x1 = 0.157 * i, x2 = -0.29 * i + 0.1;
      EXPECT_DOUBLE_EQ(p.f1(x1), sg(0) * std::sin(x1) + sg(1) * 0.1 * std::cos(x1)) << flips;
      EXPECT_DOUBLE_EQ(p.g1(x1), 1 + sg(2) * 0.3 * std::sin(x1) + sg(3) * 0.5 * std::cos(x1)) << flips;
      EXPECT_DOUBLE_EQ(p.f2(x1, x2), sg(4) * 0.3 * std::sin(x2) + sg(5) * 0.2 * std::cos(x2)) << flips;
      EXPECT_DOUBLE_EQ(p.g2(x1, x2), 1 + sg(6) * 0.2 * std::sin(x2) + sg(7) * 0.4 * std::cos(x2)) << flips;
      EXPECT_GE(p.g1(x1), 1 - std::sqrt(0.3 * 0.3 + 0.5 * 0.5) - 1e-15);
      EXPECT_GE(p.g2(x1, x2), 1 - std::sqrt(0.2 * 0.2 + 0.4 * 0.4) - 1e-15);
      const Plant::AtX1 a = p.at_x1(x1);
      EXPECT_EQ(a.df1, p.f1(Dual(x1, 1.0)).d) << flips;
      EXPECT_EQ(a.dg1, p.g1(Dual(x1, 1.0)).d) << flips;
      const double h = 1e-6;
      EXPECT_NEAR(p.df2_dx2(x1, x2), (p.f2(x1, x2 + h) - p.f2(x1, x2 - h)) / (2 * h), 1e-7) << flips;
      EXPECT_NEAR(p.dg2_dx2(x1, x2), (p.g2(x1, x2 + h) - p.g2(x1, x2 - h)) / (2 * h), 1e-7) << flips;
    }
  }
}
