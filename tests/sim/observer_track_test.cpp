// ObserverTrack (src/sim/observer_track.hpp): the literal FTDO integrated on its own.
#include "src/sim/observer_track.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "src/sim/scenario.hpp"

namespace {
using namespace ftaudit::sim;

struct Ctx {
  SUNContext ctx = nullptr;
  Ctx() { SUNContext_Create(nullptr, &ctx); }
  ~Ctx() { SUNContext_Free(&ctx); }
};

// An independent solution of d_hat' = kd phi2(d - d_hat) in the paper's variable d_hat,
// by CVODE BDF at a much tighter tolerance (1e-12 / 1e-14).
double reference_dhat(const Scenario& s, double dhat0, double t_out) {
  struct U {
    Plant P;
    Observer O;
  } u{Plant::truth(s), Observer{s.observer}};
  Ctx c;
  N_Vector y = N_VNew_Serial(1, c.ctx);
  NV_Ith_S(y, 0) = dhat0;
  void* mem = CVodeCreate(CV_BDF, c.ctx);
  auto f = [](sunrealtype t, N_Vector yy, N_Vector yd, void* ud) {
    auto* q = static_cast<U*>(ud);
    NV_Ith_S(yd, 0) = q->O.dhat_dot_literal(q->P.d(t) - NV_Ith_S(yy, 0));
    return 0;
  };
  CVodeInit(mem, f, 0.0, y);
  CVodeSetUserData(mem, &u);
  CVodeSStolerances(mem, 1e-12, 1e-14);
  CVodeSetMaxNumSteps(mem, 10000000);
  SUNMatrix A = SUNDenseMatrix(1, 1, c.ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, c.ctx);
  CVodeSetLinearSolver(mem, LS, A);
  double t = 0.0;
  CVode(mem, t_out, y, &t, CV_NORMAL);
  const double v = NV_Ith_S(y, 0);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  N_VDestroy(y);
  return v;
}

TEST(ObserverTrack, DenseOutputAgreesWithAnIndependentTightSolutionOfTheDhatEquation) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.ctx, Observer{s.observer}, Plant::truth(s), 0.0, 1e-8, 1e-10, 5.0, 1000000, {});
  ASSERT_TRUE(T.ensure(5.0)) << T.message();
  EXPECT_EQ(T.reached(), 5.0);
  for (double t : {0.0, 0.013, 0.1, 0.77, 2.5, 4.999, 5.0}) {
    const double ref = reference_dhat(s, 0.0, t);
    EXPECT_NEAR(T.dhat(t), ref, 2e-7) << "t = " << t;  // a few hundred local tolerances
  }
  EXPECT_GT(T.steps(), 10);
  EXPECT_GT(T.rhs_evals(), T.steps());
}

TEST(ObserverTrack, AWrongInitialValueIsDetectedByTheSameComparison) {
  // mutated twin of the test above: the track starts from d_hat(0) = 0.5, the reference from 0.
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.ctx, Observer{s.observer}, Plant::truth(s), 0.5, 1e-8, 1e-10, 1.0, 1000000, {});
  ASSERT_TRUE(T.ensure(0.01));
  EXPECT_GT(std::fabs(T.dhat(0.005) - reference_dhat(s, 0.0, 0.005)), 1e-3);
}

TEST(ObserverTrack, IntegratesOnDemandAndAnswersEarlierTimesFromTheStoredSteps) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.ctx, Observer{s.observer}, Plant::truth(s), -0.3, 1e-8, 1e-10, 20.0, 1000000, {});
  ASSERT_TRUE(T.ensure(1.0));
  EXPECT_GE(T.reached(), 1.0);
  EXPECT_LT(T.reached(), 20.0);
  const double a = T.dhat(0.5);
  ASSERT_TRUE(T.ensure(20.0));
  EXPECT_EQ(T.dhat(0.5), a);  // the same stored polynomial, whatever the cursor
  EXPECT_DOUBLE_EQ(T.dhat(0.0), -0.3);
}

TEST(ObserverTrack, ReportsTooMuchWorkWithItsName) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.ctx, Observer{s.observer}, Plant::truth(s), 0.0, 1e-8, 1e-10, 20.0, 5, {});
  EXPECT_FALSE(T.ensure(20.0));
  EXPECT_NE(T.message().find("CV_TOO_MUCH_WORK"), std::string::npos) << T.message();
  EXPECT_LT(T.code(), 0);
}

}  // namespace

namespace {
using namespace ftaudit::sim;

// The splice: a track handed over to the shared reference agrees with the same track
// integrated alone, and a reference for another disturbance is never used.
double worst_gap(const ObserverTrack& a, const ObserverTrack& b, double t_end) {
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = t_end * k / 2000.0;
    worst = std::max(worst, std::fabs(a.dhat(t) - b.dhat(t)));
  }
  return worst;
}

TEST(ObserverSplice, AHandedOverTrackAgreesWithTheTrackIntegratedAloneForEveryInitialValue) {
  const Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  const Plant P = Plant::truth(s);
  auto ref = ObserverReferenceCache::build(O, P, 1e-8, 1e-10, 20.0, 1000000);
  ASSERT_TRUE(ref);
  for (double dhat0 : {-1.0, -0.2, 0.0, 0.35, 1.0, 50.0}) {
    Ctx c;
    ObserverTrack alone(c.ctx, O, P, dhat0, 1e-8, 1e-10, 20.0, 1000000, {});
    ObserverTrack spliced(c.ctx, O, P, dhat0, 1e-8, 1e-10, 20.0, 1000000, {});
    spliced.set_reference(ref);
    ASSERT_TRUE(alone.ensure(20.0));
    ASSERT_TRUE(spliced.ensure(20.0));
    ASSERT_TRUE(spliced.spliced()) << "d_hat(0) = " << dhat0;
    EXPECT_LT(spliced.splice_time(), 1.0) << "d_hat(0) = " << dhat0;
    EXPECT_LT(spliced.steps(), alone.steps() / 2) << "d_hat(0) = " << dhat0;
    // Both are within their own global error of the exact solution (about 1e-7 here, see
    // the dense-output test): the hand-over adds one local tolerance, never more.
    EXPECT_LT(worst_gap(alone, spliced, 20.0), 2e-7) << "d_hat(0) = " << dhat0;
  }
}

TEST(ObserverSplice, AReferenceForAnotherDisturbanceIsNeverUsed) {
  // mutated twin: the reference is the solution for a1 = 0.2 instead of 0.1.
  Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  const Plant P = Plant::truth(s);
  Scenario wrong = s;
  wrong.disturbance.a1 = 0.2;
  auto ref = ObserverReferenceCache::build(O, Plant::truth(wrong), 1e-8, 1e-10, 20.0, 1000000);
  ASSERT_TRUE(ref);
  Ctx c;
  ObserverTrack alone(c.ctx, O, P, 0.3, 1e-8, 1e-10, 20.0, 1000000, {});
  ObserverTrack guarded(c.ctx, O, P, 0.3, 1e-8, 1e-10, 20.0, 1000000, {});
  guarded.set_reference(ref);
  ASSERT_TRUE(alone.ensure(20.0));
  ASSERT_TRUE(guarded.ensure(20.0));
  EXPECT_FALSE(guarded.spliced());
  EXPECT_EQ(worst_gap(alone, guarded, 20.0), 0.0);  // the same bits: the reference was not used
}

TEST(ObserverSplice, TheCacheGivesTheBitsAFreshBuildGives) {
  const Scenario s = default_scenario(Example::robot_arm);
  const Observer O{s.observer};
  const Plant P = Plant::truth(s);
  ObserverReferenceCache cache;
  auto a = cache.get(O, P, 1e-8, 1e-10, 5.0, 1000000);
  auto b = cache.get(O, P, 1e-8, 1e-10, 5.0, 1000000);
  auto fresh = ObserverReferenceCache::build(O, P, 1e-8, 1e-10, 5.0, 1000000);
  ASSERT_TRUE(a && fresh);
  EXPECT_EQ(a.get(), b.get());  // built once
  EXPECT_EQ(worst_gap(*a, *fresh, 5.0), 0.0);
  auto other = cache.get(O, P, 1e-6, 1e-8, 5.0, 1000000);  // another tolerance: another reference
  EXPECT_NE(other.get(), a.get());
}

}  // namespace
