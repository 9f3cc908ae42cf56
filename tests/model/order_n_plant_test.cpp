#include "src/model/order_n_plant.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "src/core/jet.hpp"
#include "src/model/plant.hpp"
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

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(OrderNPlant, AtOrderTwoItIsThePlantOfTheTwoExamplesToTheBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const Example ex : {Example::numerical, Example::robot_arm})
    for (const bool truth : {false, true}) {
      Scenario s = default_scenario(ex);
      s.plant.f1_scale = 1.1;
      s.plant.g1_scale = 0.9;
      s.plant.f2_scale = 1.2;
      s.plant.g2_scale = 0.8;
      const OrderNPlant P =
          truth ? OrderNPlant::truth(ex, s.plant, s.disturbance) : OrderNPlant::model(ex, s.plant, s.disturbance);
      const Plant Q = truth ? Plant::truth(ex, s.plant, s.disturbance) : Plant::model(ex, s.plant, s.disturbance);
      for (int rep = 0; rep < 200; ++rep) {
        const std::array<double, 2> x{u(rng), u(rng)};
        const auto [f1, g1] = P.fg(1, x.data());
        const auto [f2, g2] = P.fg(2, x.data());
        EXPECT_TRUE(same_bits(f1, Q.f1(x[0]))) << to_string(ex) << " f1";
        EXPECT_TRUE(same_bits(g1, Q.g1(x[0]))) << to_string(ex) << " g1";
        EXPECT_TRUE(same_bits(f2, Q.f2(x[0], x[1]))) << to_string(ex) << " f2";
        EXPECT_TRUE(same_bits(g2, Q.g2(x[0], x[1]))) << to_string(ex) << " g2";
      }
    }
}

TEST(OrderNPlant, JetsCarryTheDoublesValuesAndFAndGAreFgsHalves) {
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
        EXPECT_TRUE(same_bits(f, P.f(i, x.data()))) << to_string(P.example) << " f_" << i;
        EXPECT_TRUE(same_bits(g, P.g(i, x.data()))) << to_string(P.example) << " g_" << i;
        const auto [F, G] = P.fg(i, X.data());
        EXPECT_TRUE(same_bits(F.value(), f)) << to_string(P.example) << " f_" << i;
        EXPECT_TRUE(same_bits(G.value(), g)) << to_string(P.example) << " g_" << i;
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
