// The fts laws and their promise (src/control/fts_law.hpp).
#include "src/control/fts_law.hpp"

#include <gtest/gtest.h>

#include "src/scenario/components.hpp"

using namespace ftaudit::sim;

TEST(FtsLaw, IsTheFiniteTimeVirtualLaw) {
  const Scenario s = default_scenario(Example::numerical);
  const VirtualLaw L = make_fts_law(model_plant(s), s.reference, s.barrier, s.control);
  EXPECT_EQ(L.k12, 0.0);
  EXPECT_EQ(L.k22, 0.0);
  EXPECT_EQ(L.k11, s.control.k11);
  EXPECT_EQ(L.v, s.control.v);
}

TEST(FtsLaw, PromiseIsBhatBernsteinWithTheBarrierConstants) {
  ControlParams c;
  c.k11 = 5.0, c.k21 = 4.0, c.v = 0.7, c.r = 1;
  const FtsPromise P = FtsPromise::of(c);
  EXPECT_DOUBLE_EQ(P.a, 0.85);
  EXPECT_DOUBLE_EQ(P.c, 4.0 * std::pow(2.0, 0.85));
  EXPECT_DOUBLE_EQ(P.bound(0.5, 0.0), std::pow(0.5, 0.15));
  EXPECT_NEAR(P.bound(0.5, P.settling_bound(0.5)), 0.0, 1e-15);
}
