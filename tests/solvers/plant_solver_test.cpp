// Contract of PlantSolver (src/solvers/plant_solver.hpp), run over every implementation:
// reaches tout to the requested accuracy, locates a root with its direction, restarts
// from a new state and right-hand side, keeps counting steps across restarts, and
// reports a failure as a named negative SUNDIALS code.
#include "src/solvers/plant_solver.hpp"

#include <gtest/gtest.h>

#include "src/solvers/sundials_context.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <sundials/sundials_context.h>

namespace {
using namespace ftaudit::sim;

// y0' = y1, y1' = -y0 + c (c held, changed at a restart), g = y0 - 0.5 (falling).
struct Oscillator final : OdeSystem {
  double c = 0.0;
  bool roots_fail = false;
  void rhs(double, const double* y, double* yd) override {
    yd[0] = y[1];
    yd[1] = -y[0] + c;
  }
  bool roots(double, const double* y, double* g) override {
    g[0] = y[0] - 0.5;
    return !roots_fail;
  }
  void jacobian(double, const double*, double* J) override {
    J[0 * 2 + 1] = -1.0;  // d f1 / d y0 (column 0, row 1)
    J[1 * 2 + 0] = 1.0;   // d f0 / d y1
  }
};

using Ctx = SundialsContext;

// What the closed loop does: steps until tout lies in the last step (or a root comes
// first), then reads the state at tout from the interpolant. Returns the last step's code;
// t is tout, or the root's time, and y the state there.
int advance(PlantSolver& S, double tout, double& t, double* y) {
  int f = 0;
  double tr = t;
  do {
    f = S.step(tout, tr);
    if (f < 0) return f;
    if (f == 2 && tr <= tout) {
      t = tr;
      std::copy(S.y(), S.y() + 2, y);
      return f;
    }
  } while (tr < tout);
  t = tout;
  const int d = S.dense(tout, y);
  return d < 0 ? d : 0;
}

class PlantSolverContract : public ::testing::TestWithParam<PlantSolverKind> {
 protected:
  std::unique_ptr<PlantSolver> make(OdeSystem& sys, std::vector<int> dirs, long max_steps = 100000, double rtol = 1e-10,
                                    double atol = 1e-12) {
    PlantSolverSettings s;
    s.kind = GetParam();
    s.n = 2;
    s.root_directions = std::move(dirs);
    s.rtol = rtol;
    s.atol = atol;
    s.max_steps = max_steps;
    return make_plant_solver(s, sys, c.get());
  }
  Ctx c;
};

TEST_P(PlantSolverContract, ReachesToutWithTheRequestedAccuracy) {
  Oscillator sys;
  auto S = make(sys, {});
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0) << S->message();
  double t = 0.0, y[2];
  const int f = advance(*S, 2.0, t, y);
  ASSERT_GE(f, 0) << S->code_name(f);
  EXPECT_EQ(t, 2.0);
  EXPECT_NEAR(y[0], std::cos(2.0), 1e-7);
  EXPECT_NEAR(y[1], -std::sin(2.0), 1e-7);
  EXPECT_GT(S->steps(), 0);
}

TEST_P(PlantSolverContract, LocatesAFallingRootAndIgnoresTheRisingOne) {
  Oscillator sys;
  auto S = make(sys, {-1});
  const double y0[2] = {1.0, 0.0};  // y0 = cos t: falls through 0.5 at pi/3, rises at 5pi/3
  ASSERT_EQ(S->init(0.0, y0), 0);
  double t = 0.0, y[2];
  ASSERT_EQ(advance(*S, 7.0, t, y), 2) << "expected a root return";
  EXPECT_NEAR(t, std::numbers::pi / 3.0, 1e-8);
  int found[1] = {0};
  ASSERT_EQ(S->root_info(found), 0);
  EXPECT_EQ(found[0], -1);
  // next falling crossing: 7 pi / 3 (> 7), so tout is reached
  ASSERT_EQ(advance(*S, 7.0, t, y), 0);
  EXPECT_EQ(t, 7.0);
}

TEST_P(PlantSolverContract, RestartsFromANewStateAndRightHandSideAndKeepsCountingSteps) {
  Oscillator sys;
  auto S = make(sys, {});
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0);
  double t = 0.0, y[2];
  ASSERT_GE(advance(*S, 1.0, t, y), 0);
  const long before = S->steps();
  sys.c = 1.0;  // the held input jumps
  const double y1[2] = {0.25, -0.5};
  ASSERT_EQ(S->restart(1.0, y1), 0) << S->message();
  t = 1.0;
  ASSERT_GE(advance(*S, 2.5, t, y), 0);
  // y0 = 1 + (0.25 - 1) cos(s) - 0.5 sin(s), s = t - 1
  const double s = 1.5;
  EXPECT_NEAR(y[0], 1.0 - 0.75 * std::cos(s) - 0.5 * std::sin(s), 1e-7);
  EXPECT_NEAR(y[1], 0.75 * std::sin(s) - 0.5 * std::cos(s), 1e-7);
  EXPECT_GT(S->steps(), before);
}

TEST_P(PlantSolverContract, StepsOneAtATimeAndInterpolatesInsideTheLastStep) {
  Oscillator sys;
  auto S = make(sys, {-1});
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0);
  double t = 0.0, prev = 0.0;
  bool root_seen = false;
  for (int k = 0; k < 100000 && t < 2.0; ++k) {
    const int f = S->step(10.0, t);
    ASSERT_GE(f, 0) << S->code_name(f);
    ASSERT_GE(t, prev);
    const double mid = 0.5 * (prev + t);
    double y[2];
    ASSERT_EQ(S->dense(mid, y), 0);
    EXPECT_NEAR(y[0], std::cos(mid), 1e-7) << "t = " << mid;
    if (f == 2) {
      EXPECT_NEAR(t, std::numbers::pi / 3.0, 1e-8);
      root_seen = true;
    }
    prev = t;
  }
  EXPECT_TRUE(root_seen);
}

// Two falling roots close together (y0 = cos t through 0.5 at pi/3 and through 0.45 at
// acos(0.45)): both are reported, in time order, each with its own component flagged, and
// stepping on without a restart finds the second one (the rest of the step is searched).
struct TwoThresholds final : OdeSystem {
  void rhs(double, const double* y, double* yd) override {
    yd[0] = y[1];
    yd[1] = -y[0];
  }
  bool roots(double, const double* y, double* g) override {
    g[0] = y[0] - 0.45;
    g[1] = y[0] - 0.5;
    return true;
  }
  void jacobian(double, const double*, double* J) override {
    J[0 * 2 + 1] = -1.0;
    J[1 * 2 + 0] = 1.0;
  }
};

TEST_P(PlantSolverContract, ReportsTwoRootsInTimeOrderWithoutARestart) {
  TwoThresholds sys;
  auto S = make(sys, {-1, -1}, 100000, 1e-6, 1e-8);  // long steps, so that both roots may fall in one
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0);
  std::vector<std::pair<double, int>> roots;  // (t, component)
  double t = 0.0;
  for (int k = 0; k < 100000 && t < 1.5; ++k) {
    const int f = S->step(1.5, t);
    ASSERT_GE(f, 0) << S->code_name(f);
    if (f == 2) {
      int found[2] = {0, 0};
      ASSERT_EQ(S->root_info(found), 0);
      for (int i = 0; i < 2; ++i)
        if (found[i]) {
          EXPECT_EQ(found[i], -1);
          roots.emplace_back(t, i);
        }
    }
  }
  ASSERT_EQ(roots.size(), 2U);
  EXPECT_EQ(roots[0].second, 1);  // 0.5 is crossed first
  EXPECT_NEAR(roots[0].first, std::acos(0.5), 1e-5);
  EXPECT_EQ(roots[1].second, 0);
  EXPECT_NEAR(roots[1].first, std::acos(0.45), 1e-5);
}

TEST_P(PlantSolverContract, ReportsTooMuchWorkAsANamedNegativeCode) {
  Oscillator sys;
  auto S = make(sys, {}, 3);
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0);
  double t = 0.0, y[2];
  const int f = advance(*S, 100.0, t, y);
  ASSERT_LT(f, 0);
  EXPECT_NE(S->code_name(f).find("TOO_MUCH_WORK"), std::string::npos) << S->code_name(f);
  EXPECT_FALSE(S->message().empty());
}

TEST_P(PlantSolverContract, ReportsAFailingRootFunctionAsANamedNegativeCode) {
  Oscillator sys;
  sys.roots_fail = true;
  auto S = make(sys, {-1});
  const double y0[2] = {1.0, 0.0};
  int f = S->init(0.0, y0);
  double t = 0.0, y[2];
  if (f >= 0) f = advance(*S, 1.0, t, y);
  ASSERT_LT(f, 0);
  EXPECT_NE(S->code_name(f).find("RTFUNC_FAIL"), std::string::npos) << S->code_name(f);
}

// A right-hand side that turns NaN at t > 0.5 never yields a silent NaN state: the solver
// either fails at once (ERK, dopri5) or creeps towards t = 0.5 with shrinking steps until the
// run's step budget stops it (CVODE), both as a named negative code.
struct NanAfterHalf final : OdeSystem {
  void rhs(double t, const double* y, double* yd) override {
    yd[0] = t > 0.5 ? std::nan("") : y[1];
    yd[1] = -y[0];
  }
  bool roots(double, const double*, double*) override { return true; }
  void jacobian(double, const double*, double* J) override {
    J[0 * 2 + 1] = -1.0;
    J[1 * 2 + 0] = 1.0;
  }
};

TEST_P(PlantSolverContract, ReportsANonFiniteRightHandSideAsANamedNegativeCodeNeverAsANaNState) {
  NanAfterHalf sys;
  auto S = make(sys, {}, 20000, 1e-8, 1e-10);
  const double y0[2] = {1.0, 0.0};
  ASSERT_EQ(S->init(0.0, y0), 0);
  double t = 0.0;
  int f = 0;
  for (int k = 0; k < 40000 && t < 2.0; ++k) {
    f = S->step(2.0, t);
    if (f < 0) break;
    ASSERT_TRUE(std::isfinite(S->y()[0]) && std::isfinite(S->y()[1])) << "NaN state returned at t = " << t;
  }
  ASSERT_LT(f, 0) << "a NaN right-hand side was integrated to t = " << t;
  EXPECT_EQ(S->code_name(f).find("UNKNOWN"), std::string::npos) << S->code_name(f);
}

// y0 = t; a root function that jumps where the switching function w = y0 - 0.3 changes
// sign (the event condition at a threshold switch): at the jump itself, continuously before
// the switch, or continuously after it. roots() writes w after g when told to (settings'
// `switches` = 1) and counts its calls.
struct JumpAtASwitch final : OdeSystem {
  enum class Case { jump, before, after } c = Case::jump;
  bool with_switch = true;
  long calls = 0;
  static constexpr double ts = 0.3;
  void rhs(double, const double*, double* yd) override {
    yd[0] = 1.0;
    yd[1] = 0.0;
  }
  bool roots(double, const double* y, double* g) override {
    ++calls;
    const double w = y[0] - ts;
    const bool on = w > 0.0;
    if (c == Case::jump) g[0] = on ? 0.5 : -0.5;                  // root at 0.3 (the jump)
    if (c == Case::before) g[0] = y[0] - 0.2 + (on ? 1.0 : 0.0);  // root at 0.2
    if (c == Case::after) g[0] = y[0] - 0.5 - (on ? 0.0 : 0.1);   // root at 0.5
    if (with_switch) g[1] = w;
    return true;
  }
  void jacobian(double, const double*, double*) override {}
};

// The first root on (0, 1] from y = 0 (advance() above), NaN if there is none.
double first_root(PlantSolver& S, double& t) {
  const double y0[2] = {0.0, 0.0};
  if (S.init(0.0, y0) != 0) return std::nan("");
  t = 0.0;
  double y[2];
  return advance(S, 1.0, t, y) == 2 ? t : std::nan("");
}

TEST_P(PlantSolverContract, LocatesARootAtBeforeAndAfterTheJumpOfASwitchingFunction) {
  for (auto kase : {JumpAtASwitch::Case::jump, JumpAtASwitch::Case::before, JumpAtASwitch::Case::after}) {
    JumpAtASwitch sys;
    sys.c = kase;
    PlantSolverSettings st;
    st.kind = GetParam();
    st.root_directions = {+1};
    st.switches = 1;
    st.rtol = 1e-10;
    st.atol = 1e-12;
    auto S = make_plant_solver(st, sys, c.get());
    double t = 0.0;
    const double want = kase == JumpAtASwitch::Case::jump ? 0.3 : (kase == JumpAtASwitch::Case::before ? 0.2 : 0.5);
    EXPECT_NEAR(first_root(*S, t), want, 1e-12) << "case " << static_cast<int>(kase);
    int found[1] = {0};
    ASSERT_EQ(S->root_info(found), 0);
    EXPECT_EQ(found[0], 1);
  }
}

// dopri5 locates a jump as the switch's zero: a few evaluations. The twin without the
// switching function bisects the jump (TOMS 748 on a step function) and needs many more.
TEST(Dopri5Switches, AJumpAtASwitchIsLocatedInAFewEvaluationsAndBisectedWithoutTheSwitch) {
  Ctx c;
  long calls[2] = {0, 0};
  double troot[2] = {0.0, 0.0};
  for (int with = 0; with < 2; ++with) {
    JumpAtASwitch sys;
    sys.with_switch = with == 1;
    PlantSolverSettings st;
    st.kind = PlantSolverKind::dopri5;
    st.root_directions = {+1};
    st.switches = with == 1 ? 1 : 0;
    st.rtol = 1e-10;
    st.atol = 1e-12;
    auto S = make_plant_solver(st, sys, c.get());
    double t = 0.0;
    troot[with] = first_root(*S, t);
    // calls while locating: those of the step that holds the root, past the step ends
    calls[with] = sys.calls - S->steps() - 1;
  }
  EXPECT_NEAR(troot[0], 0.3, 1e-12);
  EXPECT_NEAR(troot[1], 0.3, 1e-12);
  EXPECT_LE(calls[1], 20) << "with the switch";
  EXPECT_GE(calls[0], 30) << "without the switch";
}

INSTANTIATE_TEST_SUITE_P(EveryImplementation, PlantSolverContract,
                         ::testing::Values(PlantSolverKind::cvode_adams, PlantSolverKind::cvode_bdf,
                                           PlantSolverKind::erk, PlantSolverKind::naive, PlantSolverKind::dopri5),
                         [](const ::testing::TestParamInfo<PlantSolverKind>& i) {
                           std::string n = to_string(i.param);
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
