// The event loop of every continuously monitored run (src/sim/event_driver.hpp) against a
// scripted solver: y(t) = (t), steps of length h, roots at given instants; and a loop that
// logs what it is handed and restarts or stops where it is told to.
#include "src/sim/event_driver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <cvode/cvode.h>

namespace ftaudit::sim {
namespace {

class ScriptedSolver final : public PlantSolver {
 public:
  ScriptedSolver(double h, std::vector<double> roots) : h_(h), roots_(std::move(roots)) {}
  int init(double t0, const double* y0) override {
    t_ = t_prev_ = t0;
    y_ = y0[0];
    return CV_SUCCESS;
  }
  int step(double, double& t) override {
    if (fail_step_at_ >= 0.0 && t_ >= fail_step_at_) return CV_ERR_FAILURE;
    t_prev_ = t_;
    double next = t_ + h_;
    int flag = CV_SUCCESS;
    for (const double r : roots_)
      if (r > t_ && r <= next && !returned_.count(r)) {
        next = r;
        flag = CV_ROOT_RETURN;
      }
    if (flag == CV_ROOT_RETURN) returned_.insert(next);
    t = t_ = next;
    y_ = t_;
    return flag;
  }
  int dense(double t, double* y) override {
    if (t < t_prev_ || t > t_ || t == fail_dense_at_) return CV_BAD_T;
    y[0] = t;
    return CV_SUCCESS;
  }
  int root_info(int* found) override {
    found[0] = 1;
    return CV_SUCCESS;
  }
  int restart(double t, const double* y) override {
    restarts.push_back({t, y[0]});
    t_ = t_prev_ = t;
    y_ = y[0];
    return CV_SUCCESS;
  }
  double* y() override { return &y_; }
  long steps() const override { return 0; }
  std::string code_name(int code) const override { return std::to_string(code); }
  const std::string& message() const override { return msg_; }

  struct Restart {
    double t, y;
  };
  std::vector<Restart> restarts;
  double fail_step_at_ = -1.0, fail_dense_at_ = -1.0;

 private:
  double h_, t_ = 0.0, t_prev_ = 0.0, y_ = 0.0;
  std::vector<double> roots_;
  std::set<double> returned_;
  std::string msg_;
};

/// Logs "q T" for a query (with "o", "s", "l" for output, sample, last) and "r T" for a root.
class LoggingLoop final : public DrivenLoop {
 public:
  bool step_ok(double, const double*) override { return true; }
  Next at_query(const Query& q, const double* y) override {
    EXPECT_EQ(y[0], q.t);  // the interpolant at the instant
    log.push_back("q " + fmt(q.t) + (q.output ? " o" : "") + (q.sample ? " s" : "") + (q.last ? " l" : ""));
    return answer(q.t);
  }
  Next at_root(double tr, const double* y, const int* found) override {
    EXPECT_EQ(y[0], tr);
    EXPECT_EQ(found[0], 1);
    log.push_back("r " + fmt(tr));
    return answer(tr);
  }
  void solver_failed(int flag, const char* what, double t, const double*) override {
    failures.push_back(std::string(what) + " " + std::to_string(flag) + " at " + fmt(t));
  }

  std::vector<double> restart_at, stop_at;
  std::vector<std::string> log, failures;

 private:
  Next answer(double t) const {
    if (std::find(stop_at.begin(), stop_at.end(), t) != stop_at.end()) return Next::stop;
    if (std::find(restart_at.begin(), restart_at.end(), t) != restart_at.end()) return Next::restart;
    return Next::go;
  }
  static std::string fmt(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", t);
    return buf;
  }
};

struct Outcome {
  bool ok;
  long restarts;
};
Outcome run(ScriptedSolver& S, LoggingLoop& L, OutputSchedule sched) {
  const double y0 = 0.0;
  S.init(0.0, &y0);
  long restarts = 0;
  const bool ok = drive(S, 1, 1, sched, L, restarts);
  return {ok, restarts};
}

TEST(EventDriver, AnswersTheInstantsOfAStepInTimeOrderBeforeItsRoot) {
  ScriptedSolver S(0.3, {0.4, 0.75});
  LoggingLoop L;
  const Outcome r = run(S, L, OutputSchedule(0.125, 0.25, 1.0, false));
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.restarts, 0);
  const std::vector<std::string> want = {"q 0.125 o", "q 0.25 o", "q 0.375 o", "r 0.4",     "q 0.5 o",
                                         "q 0.625 o", "q 0.75 o", "r 0.75",    "q 0.875 o", "q 1 o l"};
  EXPECT_EQ(L.log, want);
  EXPECT_TRUE(L.failures.empty());
}

TEST(EventDriver, MarksSamplingInstantsAndTEnd) {
  ScriptedSolver S(0.3, {});
  LoggingLoop L;
  EXPECT_TRUE(run(S, L, OutputSchedule(0.5, 0.25, 0.875, true)).ok);
  const std::vector<std::string> want = {"q 0.25 s", "q 0.5 o s", "q 0.75 s", "q 0.875 l"};
  EXPECT_EQ(L.log, want);
}

TEST(EventDriver, ARestartAtAnInstantDiscardsTheRestOfTheStepAndItsRoot) {
  ScriptedSolver S(0.3, {0.28});
  LoggingLoop L;
  L.restart_at = {0.25};
  const Outcome r = run(S, L, OutputSchedule(0.125, 0.25, 0.5, false));
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.restarts, 1);
  ASSERT_EQ(S.restarts.size(), 1u);
  EXPECT_EQ(S.restarts[0].t, 0.25);
  EXPECT_EQ(S.restarts[0].y, 0.25);  // from the interpolant at the instant
  const std::vector<std::string> want = {"q 0.125 o", "q 0.25 o", "q 0.375 o", "q 0.5 o l"};
  EXPECT_EQ(L.log, want);  // the root at 0.28 of the discarded step is not acted on
}

TEST(EventDriver, ARestartAtARootRestartsFromTheRootState) {
  ScriptedSolver S(0.3, {0.2});
  LoggingLoop L;
  L.restart_at = {0.2};
  const Outcome r = run(S, L, OutputSchedule(0.125, 0.25, 0.375, false));
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.restarts, 1);
  ASSERT_EQ(S.restarts.size(), 1u);
  EXPECT_EQ(S.restarts[0].t, 0.2);
  EXPECT_EQ(S.restarts[0].y, 0.2);
  const std::vector<std::string> want = {"q 0.125 o", "r 0.2", "q 0.25 o", "q 0.375 o l"};
  EXPECT_EQ(L.log, want);
}

TEST(EventDriver, ARootOnAnInstantComesAfterTheInstant) {
  ScriptedSolver S(0.3, {0.25});
  LoggingLoop L;
  EXPECT_TRUE(run(S, L, OutputSchedule(0.125, 0.25, 0.375, false)).ok);
  const std::vector<std::string> want = {"q 0.125 o", "q 0.25 o", "r 0.25", "q 0.375 o l"};
  EXPECT_EQ(L.log, want);
}

TEST(EventDriver, StopsWhereTheLoopStops) {
  ScriptedSolver S(0.3, {0.4});
  LoggingLoop L;
  L.stop_at = {0.4};
  EXPECT_FALSE(run(S, L, OutputSchedule(0.125, 0.25, 1.0, false)).ok);
  EXPECT_EQ(L.log.back(), "r 0.4");
  EXPECT_TRUE(L.failures.empty());
}

TEST(EventDriver, AFailedSolverCallStopsTheRunNamedOnce) {
  ScriptedSolver S(0.3, {});
  S.fail_dense_at_ = 0.25;
  LoggingLoop L;
  EXPECT_FALSE(run(S, L, OutputSchedule(0.125, 0.25, 1.0, false)).ok);
  ASSERT_EQ(L.failures.size(), 1u);
  EXPECT_EQ(L.failures[0], "dense output " + std::to_string(CV_BAD_T) + " at 0.3");  // the step's end
  EXPECT_EQ(L.log.back(), "q 0.125 o");

  ScriptedSolver S2(0.3, {});
  S2.fail_step_at_ = 0.6;
  LoggingLoop L2;
  EXPECT_FALSE(run(S2, L2, OutputSchedule(0.125, 0.25, 1.0, false)).ok);
  ASSERT_EQ(L2.failures.size(), 1u);
  EXPECT_EQ(L2.failures[0].rfind("step ", 0), 0u);
  EXPECT_EQ(L2.log.back(), "q 0.5 o");
}

}  // namespace
}  // namespace ftaudit::sim
