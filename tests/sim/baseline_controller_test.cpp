// The design-dispatching controller of the baselines (src/sim/baseline_controller.hpp).
#include "src/sim/baseline_controller.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "src/sim/simulate_baseline.hpp"

using namespace ftaudit::sim;

namespace {
BaselineController controller(Design d) {
  Scenario s = default_scenario(Example::numerical);
  s.control.design = d;
  return make_baseline_controller(s);
}
}  // namespace

TEST(BaselineController, StatesAndTriggeringPerDesign) {
  const BaselineController nn = controller(Design::rbfnn), fts = controller(Design::fts),
                           eso = controller(Design::fteso);
  EXPECT_EQ(nn.states(), 1U + 7U + 49U);  // surface filter, W1, W2 (rbfnn.nodes = 7)
  EXPECT_EQ(fts.states(), 0U);
  EXPECT_EQ(eso.states(), 3U);
  EXPECT_TRUE(nn.time_triggered());
  EXPECT_TRUE(fts.time_triggered());
  EXPECT_FALSE(eso.time_triggered());
}

TEST(BaselineController, DispatchesToEachDesignsLaws) {
  const double t = 0.4, x1 = 0.5, x2 = 0.2, u = 1.5;
  // fts: the finite-time VirtualLaw at d_hat = 0, no states.
  const BaselineController fts = controller(Design::fts);
  const BaselineController::Eval F = fts.eval(t, x1, x2, nullptr, u, nullptr);
  EXPECT_DOUBLE_EQ(F.ubar, fts.law.eval(t, x1, x2, 0.0).ubar);
  EXPECT_EQ(fts.law.k12, 0.0);
  EXPECT_EQ(F.dhat, 0.0);
  // fteso: the fixed-time VirtualLaw at d_hat = z2, and z' from the observer.
  const BaselineController eso = controller(Design::fteso);
  std::vector<double> z(3), dz(3), want(3);
  FixedTimeEso::init(0.1, 0.05, z.data());
  const BaselineController::Eval E = eso.eval(t, x1, x2, z.data(), u, dz.data());
  const VirtualLaw::Eval L = eso.law.eval(t, x1, x2, 0.05);
  EXPECT_DOUBLE_EQ(E.ubar, L.ubar);
  EXPECT_DOUBLE_EQ(E.dhat, 0.05);
  EXPECT_GT(eso.law.k12, 0.0);
  eso.eso.rhs(z.data(), x2, L.f2, L.g2, u, want.data());
  EXPECT_EQ(dz, want);
  // rbfnn: its own laws and state derivatives.
  const BaselineController nn = controller(Design::rbfnn);
  std::vector<double> xi(nn.states()), dxi(nn.states()), dwant(nn.states());
  nn.init(x1, x2, 0.0, xi.data());
  const BaselineController::Eval N = nn.eval(t, x1, x2, xi.data(), u, dxi.data());
  const RbfnnLaw::Eval R = nn.nn.eval(t, x1, x2, xi.data(), dwant.data());
  EXPECT_DOUBLE_EQ(N.ubar, R.ubar);
  EXPECT_DOUBLE_EQ(N.e2, R.e2);
  EXPECT_EQ(dxi, dwant);
}
