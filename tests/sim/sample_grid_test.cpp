// src/sim/sample_grid.hpp: the sampling grid's last index and the sampled loop's skeleton.
#include "src/sim/sample_grid.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace ftaudit::sim {
namespace {

TEST(SampleGrid, TheLastIndexCountsTheEndInstantDespiteRounding) {
  EXPECT_LT(0.3 / 0.1, 3.0);  // the rounding the slack is there for
  EXPECT_EQ(last_grid_index(0.1, 0.3), 3);
  EXPECT_EQ(last_grid_index(0.01, 20.0), 2000);
  EXPECT_EQ(last_grid_index(0.01, 1.0), 100);
  EXPECT_EQ(last_grid_index(0.01, 0.0), 0);
  EXPECT_EQ(last_grid_index(0.01, 0.0199), 1);
  EXPECT_EQ(last_grid_index(0.3, 1.0), 3);
}

TEST(SampleGrid, ForEachSampleVisitsEveryInstantAndAdvancesBetweenThem) {
  std::vector<std::pair<double, bool>> samples;
  std::vector<std::pair<double, double>> steps;
  for_each_sample(
      0.25, 1.0,
      [&](double t, bool last) {
        samples.emplace_back(t, last);
        return true;
      },
      [&](double t0, double t1) {
        steps.emplace_back(t0, t1);
        return true;
      });
  ASSERT_EQ(samples.size(), 5u);
  ASSERT_EQ(steps.size(), 4u);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_EQ(samples[k].first, 0.25 * static_cast<double>(k));  // indexed, not accumulated
    EXPECT_EQ(samples[k].second, k == 4);
  }
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(steps[k].first, samples[k].first);
    EXPECT_EQ(steps[k].second, samples[k + 1].first);
  }
}

TEST(SampleGrid, ForEachSampleStopsAtTheFirstFalseOfEitherCallback) {
  int n_samples = 0, n_steps = 0;
  for_each_sample(
      0.1, 1.0, [&](double, bool) { return ++n_samples < 3; }, [&](double, double) { return ++n_steps, true; });
  EXPECT_EQ(n_samples, 3);
  EXPECT_EQ(n_steps, 2);
  n_samples = n_steps = 0;
  for_each_sample(
      0.1, 1.0, [&](double, bool) { return ++n_samples, true; }, [&](double, double) { return ++n_steps < 4; });
  EXPECT_EQ(n_samples, 4);
  EXPECT_EQ(n_steps, 4);
}

}  // namespace
}  // namespace ftaudit::sim
