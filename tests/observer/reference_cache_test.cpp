// ObserverReferenceCache (src/observer/reference_cache.hpp): one reference per key, the
// bits of a fresh build, and a key whose every field tells two references apart.
#include "src/observer/reference_cache.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "src/scenario/components.hpp"
#include "src/scenario/scenario.hpp"
#include "tests/observer/track_gap.hpp"

namespace {
using namespace ftaudit::sim;

using ftaudit::sim::testing::worst_gap;

TEST(ObserverReferenceCache, TheCacheGivesTheBitsAFreshBuildGives) {
  const Scenario s = default_scenario(Example::robot_arm);
  const Observer O{s.observer};
  const Plant P = true_plant(s);
  ObserverReferenceCache cache;
  auto a = cache.get(O, P, 1e-8, 1e-10, 5.0, 1000000);
  auto b = cache.get(O, P, 1e-8, 1e-10, 5.0, 1000000);
  auto fresh = ObserverReferenceCache::build(O, P, 1e-8, 1e-10, 5.0, 1000000);
  ASSERT_TRUE(a && fresh);
  EXPECT_EQ(a.get(), b.get());  // built once
  EXPECT_EQ(worst_gap(*a, *fresh, 5.0), 0.0);
  auto other = cache.get(O, P, 1e-6, 1e-8, 5.0, 1000000);  // another tolerance: another reference
  EXPECT_NE(other.get(), a.get());
  auto radau = cache.get(O, P, 1e-8, 1e-10, 5.0, 1000000, ObserverSolver::radau5);  // another integrator
  ASSERT_TRUE(radau);
  EXPECT_NE(radau.get(), a.get());
  EXPECT_EQ(radau->solver(), ObserverSolver::radau5);
}

TEST(ObserverReferenceCache, TheKeyHoldsEveryInputOfTheReference) {
  const Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  const Plant P = true_plant(s);
  const auto base = ObserverReferenceKey::of(O, P, 1e-8, 1e-10, 5.0, 1000, ObserverSolver::cvode);
  EXPECT_EQ(base, ObserverReferenceKey::of(O, P, 1e-8, 1e-10, 5.0, 1000, ObserverSolver::cvode));
  EXPECT_EQ(base.example, Example::numerical);
  EXPECT_EQ(base.a1, s.disturbance.a1);
  EXPECT_EQ(base.kd, s.observer.kd);
  EXPECT_EQ(base.max_steps, 1000);
  // each field changed alone gives another key
  const std::vector<std::function<void(ObserverReferenceKey&)>> changes{
      [](auto& k) { k.example = Example::robot_arm; },
      [](auto& k) { k.J *= 2.0; },
      [](auto& k) { k.a1 *= 2.0; },
      [](auto& k) { k.w1 *= 2.0; },
      [](auto& k) { k.a2 *= 2.0; },
      [](auto& k) { k.w2 *= 2.0; },
      [](auto& k) { k.kd *= 2.0; },
      [](auto& k) { k.c1 *= 2.0; },
      [](auto& k) { k.c2 *= 2.0; },
      [](auto& k) { k.iota *= 0.5; },
      [](auto& k) { k.varsigma *= 2.0; },
      [](auto& k) { k.rtol *= 2.0; },
      [](auto& k) { k.atol *= 2.0; },
      [](auto& k) { k.t_end *= 2.0; },
      [](auto& k) { k.max_steps *= 2; },
      [](auto& k) { k.solver = ObserverSolver::radau5; }};
  for (std::size_t i = 0; i < changes.size(); ++i) {
    ObserverReferenceKey k = base;
    changes[i](k);
    EXPECT_NE(k, base) << "field " << i;
    EXPECT_TRUE(k < base || base < k) << "field " << i;
  }
}

TEST(ObserverReferenceCache, AnotherDisturbanceIsAnotherReference) {
  Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  ObserverReferenceCache cache;
  auto a = cache.get(O, true_plant(s), 1e-8, 1e-10, 1.0, 100000);
  s.disturbance.w2 *= 1.5;
  auto b = cache.get(O, true_plant(s), 1e-8, 1e-10, 1.0, 100000);
  ASSERT_TRUE(a && b);
  EXPECT_NE(a.get(), b.get());
  EXPECT_EQ(cache.size(), 2U);
}

}  // namespace
