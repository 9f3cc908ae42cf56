#include "src/model/order_n_plant.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "src/core/jet.hpp"
#include "src/scenario/components.hpp"

namespace ftaudit::sim {
namespace {

std::vector<OrderNPlant> plants() {
  std::vector<OrderNPlant> out;
  for (const Example ex : {Example::numerical, Example::robot_arm, Example::motor_arm, Example::chain}) {
    Scenario s = default_scenario(ex);
    if (ex == Example::chain) s.plant.n = 5;
    s.plant.f1_scale = 1.1;
    s.plant.g1_scale = 0.9;
    s.plant.f2_scale = 1.2;
    s.plant.g2_scale = 0.8;
    out.push_back(OrderNPlant::model(ex, s.plant, s.disturbance));
    out.push_back(OrderNPlant::truth(ex, s.plant, s.disturbance));
  }
  return out;
}

bool same_bits(const Jet& a, const Jet& b) {
  if (a.order() != b.order()) return false;
  for (int k = 0; k <= a.order(); ++k) {
    const double x = a[k], y = b[k];
    if (std::memcmp(&x, &y, sizeof x) != 0) return false;
  }
  return true;
}

TEST(OrderNPlant, FgGivesTheBitsOfFAndGForDoublesAndJets) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const OrderNPlant& P : plants())
    for (int rep = 0; rep < 50; ++rep) {
      std::array<double, 6> x{};
      std::array<Jet, 6> X;
      for (int j = 0; j < P.n; ++j) {
        x[static_cast<std::size_t>(j)] = u(rng);
        X[static_cast<std::size_t>(j)] = Jet::variable(3, x[static_cast<std::size_t>(j)]);
      }
      for (int i = 1; i <= P.n; ++i) {
        const auto [f, g] = P.fg(i, x.data());
        const double f0 = P.f(i, x.data()), g0 = P.g(i, x.data());
        EXPECT_EQ(std::memcmp(&f, &f0, sizeof f), 0) << to_string(P.example) << " f_" << i;
        EXPECT_EQ(std::memcmp(&g, &g0, sizeof g), 0) << to_string(P.example) << " g_" << i;
        const auto [F, G] = P.fg(i, X.data());
        EXPECT_TRUE(same_bits(F, P.f(i, X.data()))) << to_string(P.example) << " f_" << i;
        EXPECT_TRUE(same_bits(G, P.g(i, X.data()))) << to_string(P.example) << " g_" << i;
        EXPECT_EQ(F.value(), f0);
        EXPECT_EQ(G.value(), g0);
      }
    }
}

TEST(OrderNPlant, TheArmsInputGainIsOneOverTheInertiaTimesTheScale) {
  Scenario s = default_scenario(Example::robot_arm);
  s.plant.g2_scale = 0.8;
  const OrderNPlant P = OrderNPlant::truth(Example::robot_arm, s.plant, s.disturbance);
  const std::array<double, 2> x{0.3, -0.2};
  EXPECT_EQ(P.g(2, x.data()), 0.8 / s.plant.J);
}

}  // namespace
}  // namespace ftaudit::sim
