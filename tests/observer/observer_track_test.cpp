// ObserverTrack (src/observer/observer_track.hpp): the literal FTDO integrated on its own.
// One contract suite, run over both integrators (sim.observer_solver = cvode | radau5).
#include "src/observer/observer_track.hpp"
#include "src/observer/reference_cache.hpp"
#include "src/scenario/components.hpp"
#include "tests/observer/track_gap.hpp"

#include <gtest/gtest.h>

#include "src/solvers/sundials_context.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "src/scenario/scenario.hpp"

namespace {
using namespace ftaudit::sim;

using Ctx = SundialsContext;

// An independent solution of d_hat' = kd phi2(d - d_hat) in the paper's variable d_hat,
// by CVODE BDF at a much tighter tolerance (1e-12 / 1e-14).
double reference_dhat(const Scenario& s, double dhat0, double t_out) {
  struct U {
    Plant P;
    Observer O;
  } u{true_plant(s), Observer{s.observer}};
  Ctx c;
  N_Vector y = N_VNew_Serial(1, c.get());
  NV_Ith_S(y, 0) = dhat0;
  void* mem = CVodeCreate(CV_BDF, c.get());
  auto f = [](sunrealtype t, N_Vector yy, N_Vector yd, void* ud) {
    auto* q = static_cast<U*>(ud);
    NV_Ith_S(yd, 0) = q->O.dhat_dot_literal(q->P.d(t) - NV_Ith_S(yy, 0));
    return 0;
  };
  CVodeInit(mem, f, 0.0, y);
  CVodeSetUserData(mem, &u);
  CVodeSStolerances(mem, 1e-12, 1e-14);
  CVodeSetMaxNumSteps(mem, 10000000);
  SUNMatrix A = SUNDenseMatrix(1, 1, c.get());
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, c.get());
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

class ObserverTrackContract : public ::testing::TestWithParam<ObserverSolver> {
 protected:
  ObserverTrack::Tuning tuning() const {
    ObserverTrack::Tuning t;
    t.solver = GetParam();
    return t;
  }
};

TEST_P(ObserverTrackContract, DenseOutputAgreesWithAnIndependentTightSolutionOfTheDhatEquation) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 5.0, .max_steps = 1000000, .tuning = tuning()});
  ASSERT_TRUE(T.ensure(5.0)) << T.message();
  EXPECT_EQ(T.reached(), 5.0);
  for (double t : {0.0, 0.013, 0.1, 0.77, 2.5, 4.999, 5.0}) {
    const double ref = reference_dhat(s, 0.0, t);
    EXPECT_NEAR(T.dhat(t), ref, 2e-7) << "t = " << t;  // a few hundred local tolerances
  }
  EXPECT_GT(T.steps(), 10);
  EXPECT_GT(T.rhs_evals(), T.steps());
}

TEST_P(ObserverTrackContract, AWrongInitialValueIsDetectedByTheSameComparison) {
  // mutated twin of the test above: the track starts from d_hat(0) = 0.5, the reference from 0.
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.5, .rtol = 1e-8, .atol = 1e-10, .t_end = 1.0, .max_steps = 1000000, .tuning = tuning()});
  ASSERT_TRUE(T.ensure(0.01));
  EXPECT_GT(std::fabs(T.dhat(0.005) - reference_dhat(s, 0.0, 0.005)), 1e-3);
}

TEST_P(ObserverTrackContract, IntegratesOnDemandAndAnswersEarlierTimesFromTheStoredSteps) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(
      c.get(), Observer{s.observer}, true_plant(s),
      {.dhat0 = -0.3, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000, .tuning = tuning()});
  ASSERT_TRUE(T.ensure(1.0));
  EXPECT_GE(T.reached(), 1.0);
  EXPECT_LT(T.reached(), 20.0);
  const double a = T.dhat(0.5);
  ASSERT_TRUE(T.ensure(20.0));
  EXPECT_EQ(T.dhat(0.5), a);  // the same stored polynomial, whatever the cursor
  EXPECT_DOUBLE_EQ(T.dhat(0.0), -0.3);
}

// A track that steps an identically constructed one and hands over each step
// (ObserverTrack::Feed, as the two-thread closed loop does through its ring).
struct StepFeed final : ObserverTrack::Feed {
  ObserverTrack& src;
  long skip_at = -1;  // twin: drops the record of this step
  long n = 0;
  explicit StepFeed(ObserverTrack& s) : src(s) {}
  ObserverTrack::StepRecord next() override {
    for (;;) {
      if (!src.ensure(std::nextafter(src.reached(), HUGE_VAL))) {
        ObserverTrack::StepRecord r;
        r.code = src.code();
        return r;
      }
      if (n++ != skip_at) return src.last_step();
    }
  }
  std::string failure_message() override { return src.message(); }
};

TEST_P(ObserverTrackContract, AFedTrackHasTheIntegratingTracksStepsCountsAndBits) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  auto make = [&] {
    return std::make_unique<ObserverTrack>(
        c.get(), Observer{s.observer}, true_plant(s),
        ObserverTrack::Settings{
            .dhat0 = 0.1, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000, .tuning = tuning()});
  };
  auto alone = make(), src = make(), fed = make(), src2 = make(), fed2 = make();
  StepFeed feed(*src), twin(*src2);
  twin.skip_at = 60;
  fed->feed_from(&feed);
  fed2->feed_from(&twin);
  bool twin_differs = false, steps_differ = false;
  for (double t : {0.0, 0.004, 0.3, 1.0, 1.0, 7.25, 19.9, 20.0}) {
    ASSERT_TRUE(alone->ensure(t));
    ASSERT_TRUE(fed->ensure(t)) << fed->message();
    ASSERT_TRUE(fed2->ensure(t));
    EXPECT_EQ(fed->steps(), alone->steps()) << "t = " << t;
    EXPECT_EQ(fed->rhs_evals(), alone->rhs_evals()) << "t = " << t;
    EXPECT_EQ(fed->reached(), alone->reached()) << "t = " << t;
    std::vector<double> qs;
    for (double q = 0.0; q <= alone->reached(); q += alone->reached() / 97.0 + 1e-3) qs.push_back(q);
    for (int k = 0; k < 400; ++k) qs.push_back(std::min(alone->reached(), 2.5e-5 * k));  // the first steps
    for (double q : qs) {
      EXPECT_EQ(fed->dtilde(q), alone->dtilde(q)) << "q = " << q;
      twin_differs |= fed2->dtilde(q) != alone->dtilde(q);
    }
    steps_differ |= fed2->steps() != alone->steps();
  }
  EXPECT_TRUE(steps_differ);  // the comparisons see the missing step, in the count
  EXPECT_TRUE(twin_differs);  // and in the values
}

TEST_P(ObserverTrackContract, AFedTrackReportsTheFeedsFailureAndRefusesAReference) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  struct Failing final : ObserverTrack::Feed {
    ObserverTrack::StepRecord next() override {
      ObserverTrack::StepRecord r;
      r.code = -4;
      return r;
    }
    std::string failure_message() override { return "observer integration failed at t = 0.25"; }
  } failing;
  ObserverTrack T(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 1.0, .max_steps = 1000, .tuning = tuning()});
  T.feed_from(&failing);
  EXPECT_FALSE(T.ensure(0.5));
  EXPECT_EQ(T.code(), -4);
  EXPECT_EQ(T.message(), "observer integration failed at t = 0.25");
  ObserverTrack R(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 1.0, .max_steps = 1000, .tuning = tuning()});
  R.set_reference(
      ObserverReferenceCache::build(Observer{s.observer}, true_plant(s), 1e-8, 1e-10, 1.0, 1000, GetParam()));
  EXPECT_THROW(R.feed_from(&failing), std::logic_error);
}

TEST_P(ObserverTrackContract, ReportsTooMuchWorkWithItsName) {
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack T(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 5, .tuning = tuning()});
  EXPECT_FALSE(T.ensure(20.0));
  const std::string name = GetParam() == ObserverSolver::cvode ? "CV_TOO_MUCH_WORK" : "RADAU5_TOO_MUCH_WORK";
  EXPECT_NE(T.message().find(name), std::string::npos) << T.message();
  EXPECT_NE(T.code_name().find(name), std::string::npos) << T.code_name();
  EXPECT_LT(T.code(), 0);
}

TEST_P(ObserverTrackContract, ADisturbanceWithoutAnyZeroOfItsDerivativeIsFollowedToo) {
  // the robot arm's d/J, a larger gain and a far-off start: both integrators against the
  // independent tight solution
  Scenario s = default_scenario(Example::robot_arm);
  s.observer.kd = 40.0;
  Ctx c;
  ObserverTrack T(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 3.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 3.0, .max_steps = 1000000, .tuning = tuning()});
  ASSERT_TRUE(T.ensure(3.0)) << T.message();
  for (double t : {0.001, 0.05, 0.3, 1.7, 3.0}) EXPECT_NEAR(T.dhat(t), reference_dhat(s, 3.0, t), 2e-7) << "t = " << t;
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, ObserverTrackContract,
                         ::testing::Values(ObserverSolver::cvode, ObserverSolver::radau5),
                         [](const ::testing::TestParamInfo<ObserverSolver>& i) {
                           return std::string(i.param == ObserverSolver::cvode ? "cvode" : "radau5");
                         });

TEST(ObserverTrack, Radau5IsMoreAccurateThanCvodeAtTheSameToleranceWithFewerSteps) {
  // the measured reason it exists (docs/performance.md): worst |d_hat - reference| over 400
  // points of [0, 5] and the step counts, at rtol 1e-8
  const Scenario s = default_scenario(Example::numerical);
  Ctx c;
  ObserverTrack::Tuning tr;
  tr.solver = ObserverSolver::radau5;
  ObserverTrack C(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 5.0, .max_steps = 1000000});
  ObserverTrack R(c.get(), Observer{s.observer}, true_plant(s),
                  {.dhat0 = 0.0, .rtol = 1e-8, .atol = 1e-10, .t_end = 5.0, .max_steps = 1000000, .tuning = tr});
  ObserverTrack ref(c.get(), Observer{s.observer}, true_plant(s),
                    {.dhat0 = 0.0, .rtol = 1e-12, .atol = 1e-14, .t_end = 5.0, .max_steps = 100000000});
  ASSERT_TRUE(C.ensure(5.0) && R.ensure(5.0) && ref.ensure(5.0));
  double ec = 0.0, er = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = 5.0 * k / 400.0;
    ec = std::max(ec, std::fabs(C.dhat(t) - ref.dhat(t)));
    er = std::max(er, std::fabs(R.dhat(t) - ref.dhat(t)));
  }
  EXPECT_LT(er, ec);
  EXPECT_LT(R.steps() * 3, C.steps());
}

}  // namespace

namespace {
using namespace ftaudit::sim;

// The splice: a track handed over to the shared reference agrees with the same track
// integrated alone, and a reference for another disturbance is never used.
using ftaudit::sim::testing::worst_gap;

class ObserverSpliceContract : public ::testing::TestWithParam<ObserverSolver> {};

TEST_P(ObserverSpliceContract, AHandedOverTrackAgreesWithTheTrackIntegratedAloneForEveryInitialValue) {
  ObserverTrack::Tuning tuning;
  tuning.solver = GetParam();
  const Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  const Plant P = true_plant(s);
  auto ref = ObserverReferenceCache::build(O, P, 1e-8, 1e-10, 20.0, 1000000, GetParam());
  ASSERT_TRUE(ref);
  for (double dhat0 : {-1.0, -0.2, 0.0, 0.35, 1.0, 50.0}) {
    Ctx c;
    ObserverTrack alone(
        c.get(), O, P,
        {.dhat0 = dhat0, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000, .tuning = tuning});
    ObserverTrack spliced(
        c.get(), O, P,
        {.dhat0 = dhat0, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000, .tuning = tuning});
    spliced.set_reference(ref);
    ASSERT_TRUE(alone.ensure(20.0));
    ASSERT_TRUE(spliced.ensure(20.0));
    ASSERT_TRUE(spliced.spliced()) << "d_hat(0) = " << dhat0;
    EXPECT_LT(spliced.splice_time(), 1.0) << "d_hat(0) = " << dhat0;
    // radau5 takes few steps after the transient, so the splice saves less there
    EXPECT_LT(spliced.steps(), GetParam() == ObserverSolver::cvode ? alone.steps() / 2 : alone.steps())
        << "d_hat(0) = " << dhat0;
    // Both are within their own global error of the exact solution (about 1e-7 here, see
    // the dense-output test): the hand-over adds one local tolerance, never more.
    EXPECT_LT(worst_gap(alone, spliced, 20.0), 2e-7) << "d_hat(0) = " << dhat0;
  }
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, ObserverSpliceContract,
                         ::testing::Values(ObserverSolver::cvode, ObserverSolver::radau5),
                         [](const ::testing::TestParamInfo<ObserverSolver>& i) {
                           return std::string(i.param == ObserverSolver::cvode ? "cvode" : "radau5");
                         });

TEST(ObserverSplice, AReferenceForAnotherDisturbanceIsNeverUsed) {
  // mutated twin: the reference is the solution for a1 = 0.2 instead of 0.1.
  Scenario s = default_scenario(Example::numerical);
  const Observer O{s.observer};
  const Plant P = true_plant(s);
  Scenario wrong = s;
  wrong.disturbance.a1 = 0.2;
  auto ref = ObserverReferenceCache::build(O, true_plant(wrong), 1e-8, 1e-10, 20.0, 1000000);
  ASSERT_TRUE(ref);
  Ctx c;
  ObserverTrack alone(c.get(), O, P, {.dhat0 = 0.3, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000});
  ObserverTrack guarded(c.get(), O, P,
                        {.dhat0 = 0.3, .rtol = 1e-8, .atol = 1e-10, .t_end = 20.0, .max_steps = 1000000});
  guarded.set_reference(ref);
  ASSERT_TRUE(alone.ensure(20.0));
  ASSERT_TRUE(guarded.ensure(20.0));
  EXPECT_FALSE(guarded.spliced());
  EXPECT_EQ(worst_gap(alone, guarded, 20.0), 0.0);  // the same bits: the reference was not used
}

}  // namespace
