// The rbfnn laws (src/control/rbfnn.hpp): the basis, the sigma-modification law and its twin.
#include "src/control/rbfnn.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/scenario/components.hpp"

using namespace ftaudit::sim;

namespace {
RbfnnLaw law() {
  const Scenario s = default_scenario(Example::numerical);
  return RbfnnLaw::from(model_plant(s), s.reference, s.barrier, s.control, s.baseline);
}
}  // namespace

TEST(Rbfnn, GaussianNodesOnTheGrid) {
  const RbfnnLaw L = law();
  ASSERT_EQ(L.net1.size(), 7U);
  ASSERT_EQ(L.net2.size(), 49U);
  std::vector<double> S(L.net2.size());
  const double c0 = L.net2.centre(0, 2), c1 = L.net2.centre(1, 4);
  L.net2.basis(c0, c1, S.data());
  EXPECT_DOUBLE_EQ(S[2 * 7 + 4], 1.0);
  EXPECT_NEAR(S[3 * 7 + 4], std::exp(-1.0), 1e-15);  // one spacing = one width away
  EXPECT_NEAR(S[2 * 7 + 5], std::exp(-1.0), 1e-15);
  EXPECT_DOUBLE_EQ(L.net1.centre(0, 0), -2.0);
  EXPECT_DOUBLE_EQ(L.net1.centre(0, 6), 2.0);
}

TEST(Rbfnn, WeightLawIsGammaTimesBasisTimesBarrierGradientMinusSigmaW) {
  RbfnnLaw L = law();
  std::vector<double> xi(L.states()), dxi(L.states());
  L.init(0.6, 0.0, xi.data());
  for (std::size_t j = 1; j < xi.size(); ++j) xi[j] = 0.01 * static_cast<double>(j % 5);
  const RbfnnLaw::Eval E = L.eval(0.3, 0.6, 0.1, xi.data(), dxi.data());
  std::vector<double> S(L.net1.size()), S2(L.net2.size());
  L.net1.basis(0.6, 0.1, S.data());
  L.net2.basis(0.6, 0.1, S2.data());
  const double G = L.p.nn_gamma, sg = L.p.nn_sigma;
  for (std::size_t j = 0; j < S.size(); ++j) EXPECT_DOUBLE_EQ(dxi[1 + j], G * (S[j] * E.s1 - sg * xi[1 + j]));
  const std::size_t n1 = S.size();
  for (std::size_t j = 0; j < S2.size(); ++j)
    EXPECT_DOUBLE_EQ(dxi[1 + n1 + j], G * (S2[j] * E.s2 - sg * xi[1 + n1 + j]));
  EXPECT_DOUBLE_EQ(E.s1, L.b1.Omega(E.e1) * E.e1);  // r = 1: s1 = Omega1 e1
  EXPECT_DOUBLE_EQ(dxi[0], (E.alpha1 - xi[0]) / L.p.nn_tau);
  // The twin flips the learning term only.
  L.adapt_sign = -1.0;
  std::vector<double> dtw(L.states());
  L.eval(0.3, 0.6, 0.1, xi.data(), dtw.data());
  EXPECT_DOUBLE_EQ(dtw[1], G * (-S[0] * E.s1 - sg * xi[1]));
}

TEST(Rbfnn, FilterStartsAtAlpha1AndZeroWeightsGiveTheLinearLaw) {
  const RbfnnLaw L = law();
  std::vector<double> xi(L.states());
  L.init(0.6, 0.0, xi.data());
  const RbfnnLaw::Eval E = L.eval(0.0, 0.6, 0.0, xi.data(), nullptr);
  EXPECT_DOUBLE_EQ(xi[0], E.alpha1);
  EXPECT_DOUBLE_EQ(E.abar1_dot, 0.0);
  const double g1 = L.model.g1(0.6), e1 = 0.6;
  EXPECT_NEAR(E.alpha1, (-L.p.nn_c1 * e1 - 0.5 * g1 * e1 + 1.0) / g1, 1e-15);
}
