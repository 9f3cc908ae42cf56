// Root functions checked inside each step (src/solvers/interior_checks.hpp): a root function
// that crosses and crosses back within one step is found by the samples, located to the
// solver's tolerance and returned as a root; the bare solver steps over it.
#include "src/solvers/interior_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <cvode/cvode.h>

#include "src/solvers/sundials_context.hpp"

namespace {
using namespace ftaudit::sim;

// y0' = 1, y1' = 0. g0 = 2 exp(-((t - c) / w)^2) - 1 (up at c - w sqrt(ln 2), down again at
// c + w sqrt(ln 2)); g1 = y0 - 10 (a barrier-like margin never reached).
struct Bump final : OdeSystem {
  double c = 0.5, w = 0.05;
  void rhs(double, const double*, double* yd) override {
    yd[0] = 1.0;
    yd[1] = 0.0;
  }
  bool roots(double t, const double* y, double* g) override {
    g[0] = 2.0 * std::exp(-((t - c) / w) * ((t - c) / w)) - 1.0;
    g[1] = 10.0 - y[0];
    return true;
  }
  void jacobian(double, const double*, double*) override {}
  double up() const { return c - w * std::sqrt(std::log(2.0)); }
};

// A solver of fixed steps of 1 (exact for y0' = 1): the step-end test of every solver, with
// steps long enough to step over the bump for sure.
class UnitSteps final : public PlantSolver {
 public:
  explicit UnitSteps(OdeSystem& sys) : sys_(sys) {}
  int init(double t0, const double* y0) override {
    t_ = t0;
    y_[0] = y0[0], y_[1] = y0[1];
    return sys_.roots(t_, y_, g_) ? CV_SUCCESS : CV_RTFUNC_FAIL;
  }
  int step(double, double& t) override {
    const double g0 = g_[0];
    t_ += 1.0;
    y_[0] += 1.0;
    sys_.roots(t_, y_, g_);
    t = t_;
    ++steps_;
    return (g0 < 0.0 && g_[0] >= 0.0) ? CV_ROOT_RETURN : CV_SUCCESS;
  }
  int dense(double t, double* y) override {
    if (t < t_ - 1.0 || t > t_) return CV_BAD_T;
    y[0] = y_[0] - (t_ - t);
    y[1] = y_[1];
    return CV_SUCCESS;
  }
  int root_info(int* found) override {
    found[0] = 1, found[1] = 0;
    return CV_SUCCESS;
  }
  int restart(double t, const double* y) override { return init(t, y); }
  double* y() override { return y_; }
  long steps() const override { return steps_; }
  std::string code_name(int) const override { return "UNIT"; }
  const std::string& message() const override { return msg_; }

 private:
  OdeSystem& sys_;
  double t_ = 0.0, y_[2] = {0.0, 0.0}, g_[2] = {0.0, 0.0};
  long steps_ = 0;
  std::string msg_;
};

PlantSolverSettings settings(int K) {
  PlantSolverSettings s;
  s.n = 2;
  s.root_directions = {+1, -1};
  s.interior_checks = K;
  return s;
}

// Steps to t_end; the first root's time (HUGE_VAL: none) and its root_info.
double first_root(PlantSolver& S, double t_end, int* found) {
  const double y0[2] = {0.0, 0.0};
  EXPECT_GE(S.init(0.0, y0), 0);
  double t = 0.0;
  while (t < t_end) {
    const int f = S.step(t_end, t);
    EXPECT_GE(f, 0) << S.message();
    if (f < 0) return -1.0;
    if (f == CV_ROOT_RETURN) {
      EXPECT_GE(S.root_info(found), 0);
      return t;
    }
  }
  return HUGE_VAL;
}

TEST(InteriorChecks, TheStepEndTestStepsOverACrossingAndBackWithinOneStep) {
  Bump sys;
  UnitSteps bare(sys);
  int found[2] = {0, 0};
  EXPECT_EQ(first_root(bare, 3.0, found), HUGE_VAL);
}

TEST(InteriorChecks, SamplesInsideTheStepFindTheCrossingAndLocateItToTheSolversTolerance) {
  Bump sys;
  InteriorChecks S(settings(16), sys, std::make_unique<UnitSteps>(sys));
  int found[2] = {0, 0};
  const double t = first_root(S, 3.0, found);
  EXPECT_NEAR(t, sys.up(), 1e-13);
  EXPECT_EQ(found[0], 1);
  EXPECT_EQ(found[1], 0);
  EXPECT_DOUBLE_EQ(S.y()[0], t);  // the state at the root, from the interpolant
  EXPECT_EQ(S.interior_roots(), 1);
  // A restart at the root starts a new step there: the way down is not an up-crossing.
  EXPECT_GE(S.restart(t, S.y()), 0);
  double tt = t;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(S.step(5.0, tt), CV_SUCCESS);
  EXPECT_EQ(S.interior_roots(), 1);
}

TEST(InteriorChecks, ACrossingNarrowerThanTheSampleSpacingCanStillBeMissed) {
  // Not a proof: the bump's positive part (2 w sqrt(ln 2) = 0.017) fits between two of the 4
  // samples of a unit step (at 0.25, 0.5 and 0.75).
  Bump sys;
  sys.c = 0.625;
  sys.w = 0.01;
  InteriorChecks S(settings(4), sys, std::make_unique<UnitSteps>(sys));
  int found[2] = {0, 0};
  EXPECT_EQ(first_root(S, 3.0, found), HUGE_VAL);
}

TEST(InteriorChecks, EveryPlantSolverWithChecksLocatesTheBumpsUpCrossing) {
  // The real solvers on the bump with w = 0.02 and a loose tolerance (long steps on this
  // trivial system): with 32 samples a step, each returns the up-crossing to 100 eps.
  const SundialsContext ctx;
  for (const PlantSolverKind k :
       {PlantSolverKind::cvode_adams, PlantSolverKind::cvode_bdf, PlantSolverKind::erk, PlantSolverKind::dopri5}) {
    SCOPED_TRACE(to_string(k));
    Bump sys;
    sys.w = 0.02;
    PlantSolverSettings s = settings(32);
    s.kind = k;
    s.rtol = 1e-4;
    s.atol = 1e-6;
    auto S = make_plant_solver(s, sys, ctx.get());
    int found[2] = {0, 0};
    EXPECT_NEAR(first_root(*S, 3.0, found), sys.up(), 1e-12);
    EXPECT_EQ(found[0], 1);
  }
}

TEST(InteriorChecks, RefusesFewerThanTwoSamples) {
  Bump sys;
  EXPECT_THROW(InteriorChecks(settings(1), sys, std::make_unique<UnitSteps>(sys)), std::invalid_argument);
}

}  // namespace
