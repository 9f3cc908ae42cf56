#include "src/control/virtual_law.hpp"
#include "src/scenario/components.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/control/sigpow.hpp"
#include "src/scenario/scenario.hpp"

using namespace ftaudit::sim;

TEST(SigPow, KeepsTheSignAndTheDualDerivativeIsExact) {
  EXPECT_DOUBLE_EQ(sigpow(-4.0, 0.5), -2.0);
  EXPECT_DOUBLE_EQ(sigpow(4.0, 0.5), 2.0);
  EXPECT_EQ(sigpow(0.0, 0.7), 0.0);
  const Dual d = sigpow(Dual(-0.3, 1.0), 0.7);
  EXPECT_NEAR(d.d, 0.7 * std::pow(0.3, -0.3), 1e-14);
  EXPECT_EQ(sigpow(Dual(0.0, 0.0), 0.7).d, 0.0);
  EXPECT_EQ(sigpow(Dual(0.0, 1.0), 2.0).d, 0.0);
}

// alpha_1' by forward AD equals a 6th-order central difference of alpha_1 along
// the flow s -> (x1 + s x1', t + s) at random states away from e1 = 0.
TEST(VirtualLaw, Alpha1DotMatchesHighOrderFiniteDifferenceAlongTheFlow) {
  for (Example ex : {Example::numerical, Example::robot_arm}) {
    for (int r : {1, 2}) {
      Scenario s = default_scenario(ex);
      s.control.r = r;
      s.barrier.ka1 = 0.8;
      s.barrier.kb1 = 1.1;  // asymmetric
      const VirtualLaw L = make_law(s);
      std::mt19937_64 rng(42 + static_cast<unsigned>(r));
      std::uniform_real_distribution<double> Ut(0.0, 20.0), Ue(-0.7, 1.0), Ux2(-3.0, 3.0);
      int checked = 0;
      while (checked < 100) {
        const double t = Ut(rng), e1 = Ue(rng), x2 = Ux2(rng);
        if (std::fabs(e1) < 0.05) continue;
        const double x1 = L.ref.xd(t) + e1;
        const auto E = L.eval(t, x1, x2, 0.0);
        const double x1dot = L.model.f1(x1) + L.model.g1(x1) * x2;
        auto phi = [&](double sft) { return L.alpha1(x1 + sft * x1dot, t + sft); };
        const double h = 2e-4;
        const double fd =
            (phi(3 * h) - 9 * phi(2 * h) + 45 * phi(h) - 45 * phi(-h) + 9 * phi(-2 * h) - phi(-3 * h)) / (60 * h);
        EXPECT_NEAR(E.alpha1_dot, fd, 1e-6 * (1 + std::fabs(fd))) << "t=" << t << " e1=" << e1 << " r=" << r;
        ++checked;
      }
    }
  }
}

TEST(VirtualLaw, Alpha1SatisfiesEq33WithEquality) {
  const Scenario s = default_scenario(Example::numerical);
  const VirtualLaw L = make_law(s);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> Ut(0.0, 20.0), Ue(-0.85, 0.85), Ux2(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const double t = Ut(rng), e1 = Ue(rng), x2 = Ux2(rng);
    const double x1 = L.ref.xd(t) + e1;
    const auto E = L.eval(t, x1, x2, 0.0);
    const double V1dot = E.Omega1 * e1 * (E.f1 + E.g1 * x2 - E.xd_dot);  // r = 1
    EXPECT_NEAR(V1dot, L.eq33(E), 1e-10 * (1 + std::fabs(V1dot)));
  }
}

// eq. 55 closes the e2 loop: with d = d_hat, e2' = f2 + g2 u_bar + d_hat - alpha_1' is exactly
// the stabilising terms and the cross term, written here from the paper (r = 1), not from the law.
TEST(VirtualLaw, UBarCancelsTheDisturbanceEstimateAndLeavesTheEq55ErrorDynamics) {
  const Scenario s = default_scenario(Example::numerical);
  const VirtualLaw L = make_law(s);
  ASSERT_EQ(L.r, 1);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> Ut(0.0, 20.0), Ue(-0.85, 0.85), Ux2(-3.0, 3.0), Ud(-20.0, 20.0);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = Ut(rng), x1 = L.ref.xd(t) + Ue(rng), x2 = Ux2(rng), dhat = Ud(rng);
    const auto E = L.eval(t, x1, x2, dhat);
    if (!(E.e2 > -L.b2.ka && E.e2 < L.b2.kb)) continue;  // outside the barrier the law is undefined
    const double e2dot = E.f2 + E.g2 * E.ubar + dhat - E.alpha1_dot;
    const double paper = -L.k21 * std::pow(E.Omega2, (L.v - 1) / 2) * sigpow(E.e2, L.v) -
                         L.k22 * std::pow(E.Omega2, (L.w - 1) / 2) * sigpow(E.e2, L.w) -
                         0.5 * E.Omega1 * E.g1 * E.e2 / E.Omega2;
    EXPECT_NEAR(e2dot, paper, 1e-9 * (1 + std::fabs(paper) + std::fabs(dhat))) << "t " << t << " dhat " << dhat;
    const auto E0 = L.eval(t, x1, x2, 0.0);
    EXPECT_NEAR(E.g2 * (E.ubar - E0.ubar), -dhat, 1e-9 * (1 + std::fabs(dhat)));
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(VirtualLaw, MutatedYoungSignBreaksEq33) {
  const Scenario s = default_scenario(Example::numerical);
  VirtualLaw L = make_law(s);
  L.young_sign = +1.0;
  const double t = 1.0, x1 = std::sin(1.0) + 0.3, x2 = 0.2;
  const auto E = L.eval(t, x1, x2, 0.0);
  const double V1dot = E.Omega1 * E.e1 * (E.f1 + E.g1 * x2 - E.xd_dot);
  EXPECT_GT(std::fabs(V1dot - L.eq33(E)), 1e-3);
}

TEST(VirtualLaw, FiniteTimeDesignDropsTheWTerms) {
  Scenario s = default_scenario(Example::numerical);
  s.control.design = Design::finite_time;
  const VirtualLaw L = make_law(s);
  EXPECT_EQ(L.k12, 0.0);
  EXPECT_EQ(L.k22, 0.0);
  EXPECT_EQ(L.k11, 5.0);
}

// eq. 57's decay terms, computed as k M^{p+1} with M = (Omega e^{2r})^{1/2}, are the paper's
// k Omega^{(p+1)/2} |e|^{r(p+1)} summed over both errors, for r = 1, 2, 3 and both signs.
TEST(VirtualLaw, DecayTermsAreThePapersOmegaAndErrorPowers) {
  for (int r : {1, 2, 3}) {
    Scenario s = default_scenario(Example::numerical);
    s.control.r = r;
    const VirtualLaw L = make_law(s);
    std::mt19937_64 rng(11 + r);
    std::uniform_real_distribution<double> U1(-0.89, 0.89), U2(-5.9, 5.9);
    for (int i = 0; i < 300; ++i) {
      VirtualLaw::Eval E{};
      E.e1 = U1(rng);
      E.e2 = U2(rng);
      E.Omega1 = L.b1.Omega(E.e1);
      E.Omega2 = L.b2.Omega(E.e2);
      auto paper = [&](double Om, double e, double ka, double kb) {
        return ka * std::pow(Om, (L.v + 1) / 2) * std::pow(std::fabs(e), r * (L.v + 1)) +
               kb * std::pow(Om, (L.w + 1) / 2) * std::pow(std::fabs(e), r * (L.w + 1));
      };
      const double want = -paper(E.Omega1, E.e1, L.k11, L.k12) - paper(E.Omega2, E.e2, L.k21, L.k22);
      EXPECT_NEAR(L.decay_terms(E), want, 1e-13 * std::fabs(want))
          << "r = " << r << ", e1 = " << E.e1 << ", e2 = " << E.e2;
    }
  }
}
