#include "src/sim/run_failure.hpp"

#include <gtest/gtest.h>

namespace ftaudit::sim {
namespace {

TEST(RunFailure, TheFirstFailureWinsWithItsTimeStateAndNamedCode) {
  RunFailure f;
  const double y[3] = {0.1, 0.2, 0.3}, z[3] = {9, 9, 9};
  f.fail(RunStatus::solver_failure, "step returned CV_TOO_MUCH_WORK", 1.5, y, 3, -1);
  f.fail(RunStatus::zeno_guard, "later", 2.0, z, 3);
  Summary S;
  f.write_to(S);
  EXPECT_EQ(S.status, RunStatus::solver_failure);
  EXPECT_EQ(S.message, "step returned CV_TOO_MUCH_WORK");
  EXPECT_EQ(S.fail_t, 1.5);
  EXPECT_EQ(S.fail_state, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(S.cvode_code, -1);
  EXPECT_EQ(S.cvode_code_name, "CV_TOO_MUCH_WORK");
}

TEST(RunFailure, ABarrierHitMakesConstraintsFailAndNoFailureLeavesTheSummaryOk) {
  Summary S;
  RunFailure none;
  none.write_to(S);
  EXPECT_EQ(S.status, RunStatus::ok);
  EXPECT_TRUE(S.constraints_ok);
  RunFailure hit;
  hit.barrier_hit();
  hit.write_to(S);
  EXPECT_FALSE(S.constraints_ok);
}

}  // namespace
}  // namespace ftaudit::sim
