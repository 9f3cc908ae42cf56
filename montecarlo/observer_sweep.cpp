#include "montecarlo/observer_sweep.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "montecarlo/checks.hpp"
#include "montecarlo/table.hpp"
#include "src/control/observer.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/model/plant.hpp"
#include "src/scenario/components.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::montecarlo {

namespace {
struct ErrData {
  sim::Observer obs;
  sim::Plant plant;
  double band2 = 0.0;
};

int err_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* ud) {
  const auto* d = static_cast<const ErrData*>(ud);
  const double e = NV_Ith_S(y, 0);
  NV_Ith_S(ydot, 0) = d->plant.ddot(t) - d->obs.dhat_dot_literal(e);
  return std::isfinite(NV_Ith_S(ydot, 0)) ? 0 : 1;
}

int err_root(sunrealtype, N_Vector y, sunrealtype* g, void* ud) {
  const auto* d = static_cast<const ErrData*>(ud);
  const double e = NV_Ith_S(y, 0);
  g[0] = e * e - d->band2;
  return 0;
}

struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check(int flag, const char* what) {
  if (flag < 0) throw CommandFailed(std::string("CVODE set-up failed in ") + what + ": " + cvode_name(flag));
}
}  // namespace

ObserverRun observer_error_run(const sim::Scenario& s, double d0, bool c2_on, double horizon_s) {
  ErrData data;
  data.obs.p = s.observer;
  if (!c2_on) data.obs.p.c2 = 0.0;
  data.plant = model_plant(s);
  const double maxd = std::fabs(s.disturbance.a1) + std::fabs(s.disturbance.a2);  // bound of max|d|
  const double band = s.sim.observer_band * (s.example == sim::Example::robot_arm ? maxd / s.plant.J : maxd);
  data.band2 = band * band;
  ObserverRun run;
  run.d0 = d0;
  Cvode cv;
  check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create");
  cv.y = N_VNew_Serial(1, cv.ctx);
  NV_Ith_S(cv.y, 0) = d0;
  cv.mem = CVodeCreate(CV_BDF, cv.ctx);
  if (!cv.mem || !cv.y) throw CommandFailed("CVODE allocation failed");
  check(CVodeInit(cv.mem, err_rhs, 0.0, cv.y), "CVodeInit");
  check(CVodeSetUserData(cv.mem, &data), "CVodeSetUserData");
  check(CVodeSStolerances(cv.mem, s.sim.rtol, std::fmin(s.sim.atol, 1e-3 * band)), "CVodeSStolerances");
  cv.A = SUNDenseMatrix(1, 1, cv.ctx);
  cv.LS = SUNLinSol_Dense(cv.y, cv.A, cv.ctx);
  check(CVodeSetLinearSolver(cv.mem, cv.LS, cv.A), "CVodeSetLinearSolver");
  check(CVodeRootInit(cv.mem, 1, err_root), "CVodeRootInit");
  check(CVodeSetMaxNumSteps(cv.mem, 100000), "CVodeSetMaxNumSteps");
  check(CVodeSetStopTime(cv.mem, horizon_s), "CVodeSetStopTime");
  // Last time at which |d~| entered the band (0 if it starts inside).
  double entered = std::fabs(d0) <= band ? 0.0 : std::numeric_limits<double>::infinity();
  double t = 0.0;
  long total_steps = 0;
  while (t < horizon_s) {
    const int flag = CVode(cv.mem, horizon_s, cv.y, &t, CV_NORMAL);
    long nst = 0;
    CVodeGetNumSteps(cv.mem, &nst);
    total_steps = nst;
    if (flag < 0) {
      run.status = cvode_name(flag);
      run.settle_s = std::nan("");
      run.final_error = NV_Ith_S(cv.y, 0);
      run.steps = total_steps;
      return run;
    }
    if (flag == CV_ROOT_RETURN) {
      int dir = 0;
      CVodeGetRootInfo(cv.mem, &dir);
      if (dir < 0)
        entered = t;  // entering the band
      else if (dir > 0)
        entered = std::numeric_limits<double>::infinity();  // leaving it
    }
    if (flag == CV_TSTOP_RETURN) break;
  }
  run.final_error = NV_Ith_S(cv.y, 0);
  if (std::fabs(run.final_error) > band) entered = std::numeric_limits<double>::infinity();
  run.settle_s = entered;
  run.steps = total_steps;
  return run;
}

void check_observer_config(const sim::Scenario& s, const ObserverSweepConfig& cfg) {
  FTAUDIT_THROW_UNLESS(cfg.lo > 0 && cfg.hi > cfg.lo && std::isfinite(cfg.hi), "observer-min:observer-max",
                       format_lossless(cfg.lo) + ":" + format_lossless(cfg.hi), "0 < min < max < inf");
  FTAUDIT_THROW_UNLESS(cfg.per_decade >= 1 && cfg.per_decade <= 100, "observer-per-decade", cfg.per_decade, "1..100");
  FTAUDIT_THROW_UNLESS(s.observer.form == sim::ObserverForm::literal, "observer.form", "implementable",
                       "literal (the error dynamics of the implementable form involve the plant)");
}

nlohmann::json observer_sweep(const sim::Scenario& s, const ObserverSweepConfig& cfg) {
  check_observer_config(s, cfg);
  const double horizon = cfg.horizon_s > 0 ? cfg.horizon_s : s.sim.t_end;
  const double l0 = std::log10(cfg.lo), l1 = std::log10(cfg.hi);
  const int steps = static_cast<int>(std::ceil((l1 - l0) * cfg.per_decade - 1e-9));
  std::vector<double> sizes;
  for (int k = 0; k <= steps; ++k) sizes.push_back(std::pow(10.0, l0 + (l1 - l0) * k / steps));
  nlohmann::json out;
  out["claim"] = "Theorem 1: the literal FTDO's estimation error converges within T1 for every d~(0)";
  out["dynamics"] = "d~' = d'(t) - k_d (c1 sig^iota(d~) + c2 sig^varsigma(d~))";
  out["parameters"] = {{"kd", s.observer.kd},
                       {"c1", s.observer.c1},
                       {"c2", s.observer.c2},
                       {"iota", s.observer.iota},
                       {"varsigma", s.observer.varsigma}};
  out["band"] = "sim.observer_band * (|a1| + |a2|)";
  out["horizon_s"] = horizon;
  for (const bool c2_on : {true, false}) {
    std::vector<double> sz, ts;
    nlohmann::json runs = nlohmann::json::array();
    std::size_t failures = 0;
    for (double m : sizes)
      for (double sign : {1.0, -1.0}) {
        const auto r = observer_error_run(s, sign * m, c2_on, horizon);
        runs.push_back({{"d0", sign * m},
                        {"settle_s", json_number(r.settle_s)},
                        {"settled", std::isfinite(r.settle_s)},
                        {"steps", r.steps},
                        {"status", r.status}});
        if (r.status != "ok") {
          ++failures;
          continue;
        }
        sz.push_back(m);
        ts.push_back(r.settle_s);
      }
    IndependenceOptions io;
    io.top_decades = 3.0;
    if (c2_on) io.bound_s = cfg.t1_bound_s;
    auto j = judge_independence(sz, ts, io);
    if (failures > 0) {
      j["verdict"] = "inconclusive";
      j["reason"] = std::to_string(failures) + " CVODE failure(s)";
    }
    j["design"] = c2_on ? "fixed-time (c1 sig^iota + c2 sig^varsigma)" : "finite-time baseline (c2 = 0)";
    j["runs"] = runs;
    out[c2_on ? "fixed_time" : "finite_time"] = j;
  }
  out["t1_bound_s"] = cfg.t1_bound_s ? json_number(*cfg.t1_bound_s) : nlohmann::json(nullptr);
  if (!cfg.t1_bound_s) out["note"] = "pass --t1-bound (corrected T1 from the bounds issue) to compare the supremum";
  return out;
}

}  // namespace ftaudit::montecarlo
