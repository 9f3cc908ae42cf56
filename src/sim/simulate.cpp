#include "src/scenario/components.hpp"
#include "src/sim/simulate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>

#include "src/control/barrier.hpp"
#include "src/control/observer.hpp"
#include "src/control/trigger.hpp"
#include "src/control/virtual_law.hpp"
#include "src/core/error.hpp"
#include "src/core/provenance.hpp"
#include "src/core/spsc_ring.hpp"
#include "src/core/worker_thread.hpp"
#include "src/model/plant.hpp"
#include "src/observer/observer_track.hpp"
#include "src/observer/reference_cache.hpp"
#include "src/solvers/plant_solver.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

namespace {

constexpr double kLemma5 = 0.2785;  // Lemma 5: 0 <= |x| - x tanh(x/k) <= 0.2785 k

/// Everything the controller and the metrics see at one instant.
struct Point {
  double t, x1, x2, dhat, d, xd, e1, e2, e2dot, Omega1, Omega2, alpha1, alpha1_dot, ubar, rho, h, varpi, cond;
  VirtualLaw::Eval E;
};

/// The controller at one instant: the Point at (t, y) under the held u, with the last
/// Point and the last sines and cosines remembered. One per thread that evaluates points
/// (the loop's, and the grid worker's when RunOptions::threads = 2); the memo only saves
/// work, it never changes a bit of the result.
class PointEval {
 public:
  PointEval(const VirtualLaw& law, const Trigger& trig, const Plant& truth, TrigMath m)
      : law_(law), trig_(trig), truth_(truth), trigm_(m) {}

  /// The sines and cosines at (t, x1, x2) (TrigPoint), remembered for the last point: full()
  /// and at() ask for the same one.
  const TrigPoint& trig_at(double t, double x1, double x2) const {
    TrigMemo& m = trig_memo_;
    if (!(t == m.t && x1 == m.x1 && x2 == m.x2)) {
      m = {t, x1, x2, TrigPoint::at(law_.ref, truth_, t, x1, x2, trigm_), 0.0};
      m.d = truth_.d_of(m.q.sin_w1t, m.q.cos_w2t);
    }
    return m.q;
  }
  /// truth_.d(t), through trig_at().
  double d_at(double t, double x1, double x2) const {
    trig_at(t, x1, x2);
    return trig_memo_.d;
  }

  /// y: the full state (x1, x2, d_hat[, z]). The Point is the remembered one, valid until the
  /// next call (callers that keep it copy it).
  /// Identical arguments (t, x1, x2, d_hat and u) give the remembered Point: at an event the
  /// root finder's last evaluation and the loop's, and the restart's first root evaluation
  /// and fire()'s, are the same instant.
  const Point& at(double t, const double* y, double u) const {
    const bool same_state = memo_ok_ && t == memo_.t && y[0] == memo_.x1 && y[1] == memo_.x2 && y[2] == memo_.dhat;
    if (same_state && u == memo_u_) return memo_;
    compute(memo_, same_state, t, y, u);
    memo_u_ = u;
    memo_ok_ = true;
    return memo_;
  }

 private:
  /// p at (t, y) under u, in place. The control law does not depend on u: with keep_law
  /// (the same instant and state, only u changed by fire()), p.E is kept and only the
  /// thresholds and the condition are computed again.
  void compute(Point& p, bool keep_law, double t, const double* y, double u) const {
    p.t = t;
    p.x1 = y[0];
    p.x2 = y[1];
    p.dhat = y[2];
    const TrigPoint& q = trig_at(t, y[0], y[1]);
    if (!keep_law) p.E = law_.eval(y[0], y[1], y[2], q.wt, q.x1, q.x2);
    const auto& E = p.E;
    p.d = d_at(t, y[0], y[1]);
    p.xd = E.xd;
    p.e1 = E.e1;
    p.e2 = E.e2;
    p.Omega1 = E.Omega1;
    p.Omega2 = E.Omega2;
    p.alpha1 = E.alpha1;
    p.alpha1_dot = E.alpha1_dot;
    p.ubar = E.ubar;
    // Delta(e2) = d|e2|/dt from measured signals (d_hat for d).
    const double e2dot = E.f2 + E.g2 * u + p.dhat - E.alpha1_dot;
    p.e2dot = e2dot;
    const double delta = (E.e2 > 0.0 ? e2dot : (E.e2 < 0.0 ? -e2dot : 0.0));
    const Thresholds th = trig_.thresholds(E.e2, delta);
    p.rho = th.rho;
    p.h = th.h;
    p.varpi = trig_.varpi(E.e2, E.ubar, th.rho);
    p.cond = Trigger::condition(p.varpi, u, th);
  }

  const VirtualLaw& law_;
  const Trigger& trig_;
  const Plant& truth_;
  TrigMath trigm_;
  struct TrigMemo {
    double t, x1, x2;
    TrigPoint q;
    double d;  // truth_.d(t)
  };
  mutable TrigMemo trig_memo_{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, {}, 0.0};
  mutable Point memo_{};
  mutable double memo_u_ = 0.0;
  mutable bool memo_ok_ = false;
};

class Loop final : public OdeSystem {
 public:
  Loop(const Scenario& s, const RunOptions& o)
      : s_(s),
        opt_(o),
        truth_(true_plant(s)),
        truth_is_model_(s.plant.f1_scale == 1.0 && s.plant.g1_scale == 1.0 && s.plant.f2_scale == 1.0 &&
                        s.plant.g2_scale == 1.0),
        law_(make_law(s)),
        trig_{s.trigger, s.control.r},
        trigm_(s.sim.trig == TrigMath::libmvec && libmvec_available() ? TrigMath::libmvec : TrigMath::libm),
        obs_{s.observer},
        n_(s.observer.form == ObserverForm::implementable ? 4 : 3),
        // The literal FTDO does not depend on the plant or on u: integrated on its own
        // (ObserverTrack), never restarted; the naive baseline keeps the coupled loop.
        split_(s.observer.form == ObserverForm::literal && !o.naive_baseline && s.sim.monitor != Monitor::fixed_step),
        ny_(split_ ? 2 : n_),
        ev_(law_, trig_, truth_, trigm_) {
    if (o.mutation == Mutation::flip_alpha1_young_sign) law_.young_sign = +1.0;
    if (o.mutation == Mutation::flip_ubar_cross_sign) law_.cross_sign = +1.0;
  }

  RunResult run();

  // --- closed-loop right-hand side (u held) --------------------------------
  void rhs(double t, const double* y, double* yd) override {
    ++rhs_evals_;
    const double x1 = y[0], x2 = y[1];
    // sin and cos of x1, x2 and sin(w1 t), cos(w2 t) in one call (src/core/vector_trig.hpp)
    const Trig4 r = sin_cos4({x1, x2, truth_.dist.w1 * t, 0.0}, {x1, x2, truth_.dist.w2 * t, 0.0}, trigm_);
    const double d = truth_.d_of(r.s[2], r.c[2]);
    const Plant::AtX1 P1 = truth_.at_x1(SinCos{r.s[0], r.c[0]});
    const Plant::AtX2 P2 = truth_.at_x2(x2, SinCos{r.s[0], r.c[0]}, SinCos{r.s[1], r.c[1]});
    yd[0] = P1.f1 + P1.g1 * x2;
    yd[1] = P2.f2 + P2.g2 * u_ + d;
    if (split_) return;  // y = (x1, x2): the FTDO is the ObserverTrack's
    const double dhat = y[2];
    if (n_ == 3) {
      yd[2] = obs_.dhat_dot_literal(d - dhat);
    } else {
      const double model_f2_g2u = law_.model.f2(x1, x2) + law_.model.g2(x1, x2) * u_;
      obs_.implementable(x2 - y[3], model_f2_g2u, dhat, yd[3], yd[2]);
    }
  }

  // Analytic Jacobian of rhs (column-major accessor J(i, j) = d rhs_i / d y_j).
  template <class Set>
  void jac(double t, const double* y, Set J) const {
    (void)t;
    const double x1 = y[0], x2 = y[1];
    J(0, 0, truth_.df1(x1) + truth_.dg1(x1) * x2);
    J(0, 1, truth_.g1(x1));
    J(1, 0, truth_.df2_dx1(x1, x2));
    J(1, 1, truth_.df2_dx2(x1, x2) + truth_.dg2_dx2(x1, x2) * u_);
    if (split_) return;
    const double dhat = y[2];
    if (n_ == 3) {
      J(2, 2, -obs_.p.kd * obs_.dphi2(truth_.d(t) - dhat));
    } else {
      const double sg = x2 - y[3];
      const double a = law_.model.df2_dx1(x1, x2);
      const double b = law_.model.df2_dx2(x1, x2) + law_.model.dg2_dx2(x1, x2) * u_;
      const double l1 = obs_.p.l * obs_.dphi1(sg), k2 = obs_.p.kd * obs_.dphi2(sg);
      J(2, 1, k2);
      J(2, 3, -k2);
      J(3, 0, a);
      J(3, 1, b + l1);
      J(3, 2, 1.0);
      J(3, 3, -l1);
    }
  }

  /// The full state (x1, x2, d_hat[, z]) at t from the integrator's y: with the split
  /// observer, d_hat comes from its dense output (ensure_observer(t) first).
  std::array<double, 4> full(double t, const double* y) const {
    std::array<double, 4> f{};
    std::copy(y, y + ny_, f.begin());
    if (split_) f[2] = d_at(t, y[0], y[1]) - track_->dtilde(t);  // = track_->dhat(t)
    return f;
  }
  double d_at(double t, double x1, double x2) const { return ev_.d_at(t, x1, x2); }
  /// full() for a failure report: d_hat is NaN where the observer has not reached t.
  std::array<double, 4> failure_state(double t, const double* y) const {
    std::array<double, 4> f{};
    std::copy(y, y + ny_, f.begin());
    if (split_) f[2] = track_ && t <= track_->reached() ? track_->dhat(t) : std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  bool ensure_observer(double t, const double* y) {
    if (!split_ || track_->ensure(t)) return true;
    fail(RunStatus::solver_failure, track_->message(), t, failure_state(t, y).data(), track_->code(),
         track_->code_name());
    return false;
  }

  void jacobian(double t, const double* y, double* J) override {
    jac(t, y, [J, n = ny_](int i, int j, double v) { J[j * n + i] = v; });
  }

  /// The Point at (t, y) under the held u (y: the full state, see full(); PointEval::at).
  const Point& point(double t, const double* y) const { return ev_.at(t, y, u_); }

  // Root functions: [0] barrier margin of e1, [1] of e2, [2] event condition (continuous only).
  // y is the integrator's state; returns false when the observer track failed.
  bool roots(double t, const double* yi, double* g) override {
    ++root_evals_;
    if (nroots_ == 3 && !ensure_observer(t, yi)) return false;
    const std::array<double, 4> yf = full(t, yi);
    const double* y = yf.data();
    if (nroots_ == 2) {  // barrier margins only: alpha_1 in plain doubles, no u_bar / varpi
      const double e1 = y[0] - law_.ref.xd(t);
      const double e2 = y[1] - law_.alpha1(y[0], t);
      g[0] = law_.b1.margin(e1);
      g[1] = law_.b2.margin(e2);
      if (!std::isfinite(g[0])) g[0] = -1.0;
      if (!std::isfinite(g[1])) g[1] = -1.0;
      return true;
    }
    const Point& p = point(t, y);
    g[0] = law_.b1.margin(p.e1);
    g[1] = law_.b2.margin(p.e2);
    if (nroots_ == 3) g[2] = p.cond;
    if (!std::isfinite(g[0])) g[0] = -1.0;
    if (!std::isfinite(g[1])) g[1] = -1.0;
    if (nroots_ == 3 && std::isnan(g[2])) g[2] = 1.0;
    if (switches_) {  // where the thresholds, hence g[2], may jump (PlantSolverSettings::switches)
      const auto w = trig_.switches(p.e2, p.e2dot);
      std::copy(w.begin(), w.end(), g + 3);
    }
    return true;
  }


 private:
  // --- solver helpers --------------------------------------------------------
  /// true when flag is a success; otherwise records a solver failure named by the solver,
  /// with the state built from the integrator's y (failure_state) only then.
  bool solver_ok(int flag, const char* what, double t, const double* y);
  PlantSolverKind solver_kind() const;

  // --- events, metrics -------------------------------------------------------
  bool fire(double t, const double* y, Point& p);  // returns false when the run must stop
  /// The metrics at an evaluation point (p at y under u, ne events so far), in time order.
  void record_point(const Point& p, const double* y, double u, long ne, bool record);
  /// record_point() at a Point the loop has computed (with the grid worker: queued for it).
  void observe(const Point& p, const double* y, bool record);
  /// An output-grid point at t (yi: the integrator's state): the full state, its Point,
  /// check_finite() and record_point(), or with the grid worker all of it queued (with the
  /// split observer the worker forms d_hat = d(t) - d~(t) itself). false: stop the run.
  bool observe_grid(double t, const double* yi, bool record);
  struct Unusable {
    std::string message;
    bool barrier;  // the state reached the barrier (constraints violated)
  };
  /// Why p (at the full state y; grid: an output-grid point) cannot be used, or nothing.
  std::optional<Unusable> unusable(const double* y, const Point& p, bool grid = false) const;
  bool check_finite(double t, const double* y, const Point& p, bool grid = false);
  void finish(RunResult& r);
  /// x1dot: the true x1' at p (observe() has it already).
  double eq57_residual(const Point& p, const double* y, double u, double x1dot) const;
  /// The true x1' and x2' at p (y: its full state), from p.E's f_i, g_i when truth = model.
  double true_x1dot(const Point& p, const double* y) const {
    if (truth_is_model_) return p.E.f1 + p.E.g1 * y[1];
    const Plant::AtX1 P1 = truth_.at_x1(y[0]);
    return P1.f1 + P1.g1 * y[1];
  }
  double true_x2dot(const Point& p, const double* y, double u) const {
    if (truth_is_model_) return p.E.f2 + p.E.g2 * u + p.d;
    const Plant::AtX2 P2 = truth_.at_x2(y[0], y[1]);
    return P2.f2 + P2.g2 * u + p.d;
  }
  void consistency(const Point& p, const double* y, double u);
  void fail(RunStatus st, const std::string& msg, double t, const double* y, int code = 0,
            const std::string& code_name = "") {
    if (failed_) return;
    failed_ = true;
    sum_.status = st;
    sum_.message = msg;
    sum_.fail_t = t;
    sum_.fail_state.assign(y, y + n_);
    sum_.cvode_code = code;
    sum_.cvode_code_name = code ? (code_name.empty() ? cvode_name(code) : code_name) : "";
  }

  bool run_cvode();
  bool run_fixed_step();

  // --- the output grid on a second thread (RunOptions::threads = 2) -----------
  // The grid's Points do not act on the loop (continuous monitoring never fires at a grid
  // point; sampled monitoring computes its sampling instants' Points itself), so a worker
  // thread computes them and does every record_point() in the sequential order, from a
  // queue the loop fills. The two threads write disjoint state: the worker the metrics
  // (record_point), the loop everything else. A grid point that check_finite() would stop
  // the run at makes the worker stop; the loop then stops, and simulate() runs the scenario
  // again on one thread, so a failed run reports exactly what the sequential run does.
  // With the literal FTDO (no splice) the worker also integrates it (start_worker()).
  // An item is one cache line (the line is what moves between the cores): the instant, the
  // full state, the held u and the event count. The worker computes the Point itself, also
  // for the loop's own Points (kind point): a Point is a function of (t, y, u), so it gets
  // the same bits, and 31 doubles no longer cross over at every event.
  struct alignas(64) GridItem {
    enum class Kind : unsigned char { grid, point, end } kind = Kind::end;
    bool record = false;
    bool dtilde = false;  // y[2] is the split observer's d~(t): the worker forms d_hat = d(t) - d~
    long ne = 0;      // events so far
    double u = 0.0;   // the held control
    double t = 0.0;
    std::array<double, 4> y{};
  };
  static_assert(sizeof(GridItem) == 64);
  void queue(GridItem::Kind kind, double t, const double* y, long ne, bool record, bool dtilde = false);
  void start_worker();
  void stop_worker();
  void work();

 public:
  /// true when the grid worker met a point the run must stop at: the result is discarded.
  bool worker_failed() const { return worker_failed_.load(std::memory_order_acquire); }
  ~Loop() override {
    try {
      stop_worker();  // only on an exception out of run(): run() stops the worker itself
    } catch (...) {
      // the worker's own exception was not asked for; the one in flight is the caller's
    }
  }

 private:
  void finish_track() {
    if (!track_) return;
    track_rhs_ = track_->rhs_evals();
    track_steps_ = track_->steps();
    if (track_->spliced()) sum_.observer_splice_s = track_->splice_time();
    track_.reset();
  }
  // The members come in three groups, each on cache lines of its own: what no thread writes
  // during the run, what the loop writes, and what record_point() writes (the grid worker
  // while it runs). Sharing a line between the last two cost more than the worker saved.

  // --- read by both threads, written by none during the run --------------------
  const Scenario& s_;
  RunOptions opt_;
  Plant truth_;
  bool truth_is_model_;  // no f/g mismatch: the true x1', x2' are the controller's (Point::E)
  VirtualLaw law_;
  Trigger trig_;
  TrigMath trigm_;  // sin and cos of the hot path (src/core/vector_trig.hpp)
  Observer obs_;
  int n_;
  bool split_;
  int ny_;  // length of the integrator's state: 2 with the split observer, else n_

  // --- the loop's ---------------------------------------------------------------
  alignas(64) PointEval ev_;  // the loop's points (the grid worker has its own)
  std::unique_ptr<ObserverTrack> track_;
  int nroots_ = 2;
  bool switches_ = false;  // roots() also writes the trigger's switching functions
  double u_ = 0.0;
  SUNContext ctx_ = nullptr;
  std::unique_ptr<PlantSolver> solver_;
  long rhs_evals_ = 0, root_evals_ = 0, steps_ = 0, restarts_ = 0;
  long track_rhs_ = 0, track_steps_ = 0;
  RunResult* out_ = nullptr;
  std::vector<double> ev_t_;
  double max_abs_u_ = 0.0;    // finish() copies it to the summary
  bool barrier_hit_ = false;  // the loop's finding that constraints_ok is false (finish() merges)
  bool failed_ = false;       // fail() was called (sum_.status is not ok)
  std::unique_ptr<SpscRing<GridItem>> ring_;
  std::optional<WorkerThread::Lease> worker_;  // the grid worker's thread, from the pool
  // The FTDO on the worker (split observer without splice): the integrating track, its own
  // SUNContext, the steps it hands over, and the loop's track's view of them.
  struct WorkerFeed final : ObserverTrack::Feed {
    WorkerFeed(SpscRing<ObserverTrack::StepRecord>& r, const ObserverTrack& s) : ring(r), src(s) {}
    ObserverTrack::StepRecord next() override {
      const ObserverTrack::StepRecord rec = ring.front();
      ring.pop();
      return rec;
    }
    std::string failure_message() override { return src.message(); }  // written before the record
    SpscRing<ObserverTrack::StepRecord>& ring;
    const ObserverTrack& src;
  };
  SUNContext src_ctx_ = nullptr;
  std::unique_ptr<ObserverTrack> src_;
  std::unique_ptr<SpscRing<ObserverTrack::StepRecord>> steps_ring_;
  std::unique_ptr<WorkerFeed> feed_;
  bool step_source(ObserverTrack::StepRecord& r);  // the worker: one step of src_ into r
  /// The split FTDO's track of this scenario (the loop's, and the worker's identical one).
  std::unique_ptr<ObserverTrack> make_track(SUNContext ctx) const {
    ObserverTrack::Tuning tuning;
    tuning.solver = s_.sim.observer_solver;
    return std::make_unique<ObserverTrack>(ctx, obs_, truth_,
                                           ObserverTrack::Settings{.dhat0 = s_.init.dhat,
                                                                   .rtol = s_.sim.rtol,
                                                                   .atol = s_.sim.atol,
                                                                   .t_end = s_.sim.t_end,
                                                                   .max_steps = s_.sim.max_steps,
                                                                   .tuning = tuning});
  }
  alignas(64) std::atomic<bool> worker_failed_{false};

  // --- record_point()'s (and the loop's on a failure: status, message, fail_*) ------
  alignas(64) Summary sum_;
  Trajectory traj_;                           // finish() moves it to the result
  std::vector<double> pt_t_, pt_e1_, pt_dt_;  // |e1| and |d~| at evaluation points
  double max_xd_ = 0.0, max_d_ = 0.0;
  bool have_prev_ = false;
  double prev_t_ = 0.0, prev_varpi_ = 0.0, prev_rho_ = 0.0;
  long prev_event_count_ = -1;
  long eq57_points_ = 0;
  double prev_e1_ = 0.0, prev_e1dot_ = 0.0, prev_e1_t_ = -1.0;
  alignas(64) char end_[1] = {};  // keeps the next object off record_point()'s last line
};

bool Loop::solver_ok(int flag, const char* what, double t, const double* y) {
  if (cvode_ok(flag)) return true;
  const std::string name = solver_->code_name(flag);
  const std::string& m = solver_->message();
  fail(RunStatus::solver_failure, std::string(what) + " returned " + name + (m.empty() ? "" : " (" + m + ")"), t,
       failure_state(t, y).data(), flag, name);
  return false;
}

PlantSolverKind Loop::solver_kind() const {
  if (opt_.naive_baseline) return PlantSolverKind::naive;
  if (s_.sim.solver == Solver::erk) return PlantSolverKind::erk;
  if (s_.sim.solver == Solver::dopri5) return PlantSolverKind::dopri5;
  const bool bdf = s_.sim.lmm == Lmm::bdf || (s_.sim.lmm == Lmm::automatic && !split_);
  return bdf ? PlantSolverKind::cvode_bdf : PlantSolverKind::cvode_adams;
}

std::optional<Loop::Unusable> Loop::unusable(const double* y, const Point& p, bool grid) const {
  if (grid && opt_.mutation == Mutation::unusable_grid_point && p.t > 1.0)
    return Unusable{"an output-grid point after t = 1 s (Mutation::unusable_grid_point)", false};
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(y[i])) return Unusable{"non-finite state", false};
  char buf[200];
  if (!law_.b1.inside(p.e1) || !law_.b2.inside(p.e2)) {
    std::snprintf(buf, sizeof buf, "state reached the barrier (e1 = %.17g, e2 = %.17g): Omega, V undefined", p.e1,
                  p.e2);
    return Unusable{buf, true};
  }
  if (!std::isfinite(p.varpi) || !std::isfinite(p.ubar) || !std::isfinite(p.alpha1_dot)) {
    std::snprintf(buf, sizeof buf, "non-finite control (alpha1' = %g, u_bar = %g, varpi = %g, e1 = %g)",
                  p.alpha1_dot, p.ubar, p.varpi, p.e1);
    return Unusable{buf, false};
  }
  return std::nullopt;
}

bool Loop::check_finite(double t, const double* y, const Point& p, bool grid) {
  const auto bad = unusable(y, p, grid);
  if (!bad) return true;
  if (bad->barrier) barrier_hit_ = true;
  fail(RunStatus::non_finite, bad->message, t, y);
  return false;
}

void Loop::observe(const Point& p, const double* y, bool record) {
  const long ne = static_cast<long>(ev_t_.size());
  if (!ring_) {
    record_point(p, y, u_, ne, record);
    return;
  }
  queue(GridItem::Kind::point, p.t, y, ne, record);
}

void Loop::queue(GridItem::Kind kind, double t, const double* y, long ne, bool record, bool dtilde) {
  GridItem& it = ring_->slot();
  it.kind = kind;
  it.record = record;
  it.dtilde = dtilde;
  it.ne = ne;
  it.u = u_;
  it.t = t;
  it.y = {y[0], y[1], y[2], n_ == 4 ? y[3] : 0.0};  // four stores (a copy of n_ doubles called memmove)
  ring_->publish();
}

bool Loop::observe_grid(double t, const double* yi, bool record) {
  const long ne = static_cast<long>(ev_t_.size());
  if (!ring_) {
    const std::array<double, 4> yf = full(t, yi);
    const Point& p = point(t, yf.data());
    if (!check_finite(t, yf.data(), p, true)) return false;
    record_point(p, yf.data(), u_, ne, record);
    return true;
  }
  if (worker_failed()) return false;
  if (!split_) {
    queue(GridItem::Kind::grid, t, yi, ne, record);
    return true;
  }
  const double y[3] = {yi[0], yi[1], track_->dtilde(t)};  // d(t) - d~(t) is full()'s d_hat
  queue(GridItem::Kind::grid, t, y, ne, record, true);
  return true;
}

void Loop::start_worker() {
  ring_ = std::make_unique<SpscRing<GridItem>>(1024, 8);
  if (split_ && !s_.sim.observer_splice) {
    // The FTDO on the worker too: an identical track integrates there and hands its steps
    // over; the loop's track takes them as it needs them (ObserverTrack::feed_from).
    if (SUNContext_Create(nullptr, &src_ctx_) != 0) src_ctx_ = nullptr;
    if (src_ctx_) {
      src_ = make_track(src_ctx_);  // constructed as track_ was
      steps_ring_ = std::make_unique<SpscRing<ObserverTrack::StepRecord>>(256);
      feed_ = std::make_unique<WorkerFeed>(*steps_ring_, *src_);
      track_->feed_from(feed_.get());
    }
  }
  worker_.emplace();
  (*worker_)->start([this] { work(); });
}

void Loop::stop_worker() {
  if (!worker_) return;
  ring_->slot().kind = GridItem::Kind::end;
  ring_->publish();
  ring_->flush();
  (*worker_)->wait();
  worker_.reset();
  // The loop's track keeps the steps it took; the feed and the integrating track go.
  feed_.reset();
  steps_ring_.reset();
  src_.reset();
  if (src_ctx_) SUNContext_Free(&src_ctx_);
}

bool Loop::step_source(ObserverTrack::StepRecord& r) {
  if (!src_->ensure(std::nextafter(src_->reached(), HUGE_VAL))) {
    r = ObserverTrack::StepRecord{};
    r.code = src_->code();
    return false;
  }
  r = src_->last_step();
  return src_->reached() < s_.sim.t_end;
}

void Loop::work() {
  const PointEval ev(law_, trig_, truth_, trigm_);  // its own memo
  bool failed = false;
  bool feeding = src_ != nullptr;  // the FTDO's steps go ahead of the loop, a step at a time
  for (Backoff idle;;) {
    bool worked = false;
    if (feeding)
      if (ObserverTrack::StepRecord* r = steps_ring_->try_slot()) {
        feeding = step_source(*r);
        steps_ring_->publish();
        worked = true;
      }
    const GridItem* next = ring_->try_front();
    if (!next) {
      if (worked) idle.reset();
      else idle.wait();
      continue;
    }
    idle.reset();
    const GridItem& it = *next;
    if (it.kind == GridItem::Kind::end) break;
    if (!failed) {
      std::array<double, 4> y = it.y;
      if (it.dtilde) y[2] = ev.d_at(it.t, y[0], y[1]) - y[2];  // as full() forms it
      const Point& p = ev.at(it.t, y.data(), it.u);
      if (it.kind == GridItem::Kind::grid && unusable(y.data(), p, true)) {
        failed = true;  // the loop stops at its next step; simulate() runs again on one thread
        worker_failed_.store(true, std::memory_order_release);
      } else {
        record_point(p, y.data(), it.u, it.ne, it.record);
      }
    }
    ring_->pop();
  }
}

// Control update at t: u = varpi(t). Zero thresholds: the infimum of eq. 47 is t
// itself, so the update repeats at the same instant until the Zeno guard stops it.
bool Loop::fire(double t, const double* y, Point& p) {
  for (;;) {
    if (!check_finite(t, y, p)) return false;
    u_ = p.varpi;
    max_abs_u_ = std::max(max_abs_u_, std::fabs(u_));
    const std::size_t k = ev_t_.size();
    ev_t_.push_back(t);
    if (opt_.record_events) {
      Event e{t, u_, std::nullopt};
      if (k > 0) e.inter_event_s = t - ev_t_[k - 1];
      out_->events.push_back(e);
    }
    const auto M = static_cast<std::size_t>(s_.sim.zeno_max_events);
    if (k >= M && t - ev_t_[k - M] < s_.sim.zeno_window) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "Zeno guard: %zu events within %g s (last at t = %.17g)", M + 1,
                    s_.sim.zeno_window, t);
      fail(RunStatus::zeno_guard, buf, t, y);
      return false;
    }
    if (static_cast<long>(ev_t_.size()) >= s_.sim.max_events) {
      fail(RunStatus::zeno_guard, "event budget sim.max_events exhausted", t, y);
      return false;
    }
    p = point(t, y);
    // Sampled/fixed-step monitoring checks again only at the next sample.
    if (nroots_ != 3 || s_.sim.monitor != Monitor::continuous || !(p.cond >= 0.0)) return true;
  }
}

double Loop::eq57_residual(const Point& p, const double* y, double u, double x1dot) const {
  // V2' along the true closed loop vs the right-hand side of eq. 57.
  const int r = s_.control.r;
  const auto& E = p.E;
  const double x2dot = true_x2dot(p, y, u);
  // alpha_1 depends on (x1, t) only: along the true flow its derivative equals the
  // controller's E.alpha1_dot whenever the true x1' is the model's (no f1/g1 mismatch).
  const double x1dot_model = E.f1 + E.g1 * y[1];
  const double a1dot = x1dot == x1dot_model ? E.alpha1_dot : law_.alpha1(Dual(y[0], x1dot), Dual(p.t, 1.0)).d;
  const double V1dot = E.Omega1 * ipow(E.e1, 2 * r - 1) * (x1dot - E.xd_dot);
  const double V2dot = V1dot + E.Omega2 * ipow(E.e2, 2 * r - 1) * (x2dot - a1dot);
  const double rhs = law_.decay_terms(E) + E.Omega2 * ipow(E.e2, 2 * r - 1) * (p.d - p.dhat) +
                     E.Omega2 * E.g2 * (kLemma5 * s_.trigger.kappa + 0.5 * p.h * p.h);
  // Normalised so that rounding does not look like a violation: > 0 means eq. 57 fails.
  return (V2dot - rhs) / std::max({1.0, std::fabs(V2dot), std::fabs(rhs)});
}

template <class T>
T total_V(const VirtualLaw& L, const T& x1, const T& x2, const T& t) {
  const int r = L.r;
  auto V = [r](const Barrier& b, const T& e) {
    const double k2r = b.k2r(value(e));
    return log(T(k2r) / (T(k2r) - ipow(e, 2 * r))) / T(2.0 * r);
  };
  const T e1 = x1 - L.ref.xd(t);
  const T e2 = x2 - L.alpha1(x1, t);
  return V(L.b1, e1) + V(L.b2, e2);
}

void Loop::consistency(const Point& p, const double* y, double u) {
  // eq. 33: V1' from the closed loop (true flow) vs the paper's expression.
  const int r = s_.control.r;
  const auto& E = p.E;
  const double x1dot = true_x1dot(p, y);
  const double x2dot = true_x2dot(p, y, u);
  const double V1dot = E.Omega1 * ipow(E.e1, 2 * r - 1) * (x1dot - E.xd_dot);
  const double e33 = law_.eq33(E);
  const double scale33 = std::fabs(V1dot) + std::fabs(e33) + 1e-12;
  sum_.worst_eq33_residual = std::max(sum_.worst_eq33_residual, std::fabs(V1dot - e33) / scale33);
  // eq. 56: V2' by forward AD of V1 + V2 along the true flow vs the expression of eq. 56.
  const Dual Vd = total_V(law_, Dual(y[0], x1dot), Dual(y[1], x2dot), Dual(p.t, 1.0));
  const double z = E.Omega2 * ipow(E.e2, 2 * r - 1);
  const double a1dot_true = law_.alpha1(Dual(y[0], x1dot), Dual(p.t, 1.0)).d;
  const double e56 = V1dot + z * truth_.f2(y[0], y[1]) + z * truth_.g2(y[0], y[1]) * u + z * p.d - z * a1dot_true;
  const double scale56 = std::fabs(Vd.d) + std::fabs(e56) + 1e-12;
  sum_.worst_eq56_residual = std::max(sum_.worst_eq56_residual, std::fabs(Vd.d - e56) / scale56);
}

void Loop::record_point(const Point& p, const double* y, double u, long ne, bool record) {
  const double ae1 = std::fabs(p.e1), ae2 = std::fabs(p.e2);
  sum_.max_abs_e1 = std::max(sum_.max_abs_e1, ae1);
  sum_.max_abs_e2 = std::max(sum_.max_abs_e2, ae2);
  const double m1 = law_.b1.margin(p.e1), m2 = law_.b2.margin(p.e2);
  if (pt_t_.empty() || m1 < sum_.margin_e1) {
    sum_.margin_e1 = m1;
    sum_.t_margin_e1 = p.t;
  }
  if (pt_t_.empty() || m2 < sum_.margin_e2) {
    sum_.margin_e2 = m2;
    sum_.t_margin_e2 = p.t;
  }
  if (!(m1 > 0.0) || !(m2 > 0.0)) sum_.constraints_ok = false;
  max_xd_ = std::max(max_xd_, std::fabs(p.xd));
  max_d_ = std::max(max_d_, std::fabs(p.d));
  const double dtil = y[2] - p.d;
  const double x1dot = true_x1dot(p, y);
  {
    const double e1dot = x1dot - p.E.xd_dot;
    if (!pt_t_.empty() && p.t > prev_e1_t_ && ((p.e1 > 0.0 && prev_e1_ < 0.0) || (p.e1 < 0.0 && prev_e1_ > 0.0)) &&
        std::fabs(e1dot) >= 1e-6 && std::fabs(prev_e1dot_) >= 1e-6 && (e1dot > 0.0) == (prev_e1dot_ > 0.0))
      ++sum_.e1_transversal_crossings;
    prev_e1_ = p.e1;
    prev_e1dot_ = e1dot;
    prev_e1_t_ = p.t;
  }
  pt_t_.push_back(p.t);
  pt_e1_.push_back(ae1);
  pt_dt_.push_back(std::fabs(dtil));
  sum_.max_abs_varpi = std::max(sum_.max_abs_varpi, std::fabs(p.varpi));
  if (have_prev_ && ne == prev_event_count_ && p.t > prev_t_ && p.rho == prev_rho_)
    sum_.max_abs_varpi_dot = std::max(sum_.max_abs_varpi_dot, std::fabs(p.varpi - prev_varpi_) / (p.t - prev_t_));
  have_prev_ = true;
  prev_t_ = p.t;
  prev_varpi_ = p.varpi;
  prev_rho_ = p.rho;
  prev_event_count_ = ne;
  // eq. 57 holds where eq. 50 does (|varpi - u| <= rho|u| + h), with the true plant = model.
  if (p.cond <= 0.0) {
    sum_.worst_eq57_residual = std::max(sum_.worst_eq57_residual, eq57_residual(p, y, u, x1dot));
    ++eq57_points_;
  }
  if (opt_.check_consistency) consistency(p, y, u);
  if (record) {
    auto& tr = traj_;
    tr.t.push_back(p.t);
    tr.x1.push_back(p.x1);
    tr.x2.push_back(p.x2);
    tr.xd.push_back(p.xd);
    tr.e1.push_back(p.e1);
    tr.e2.push_back(p.e2);
    tr.d.push_back(p.d);
    tr.dhat.push_back(p.dhat);
    tr.u.push_back(u);
    tr.varpi.push_back(p.varpi);
    tr.V.push_back(law_.b1.V(p.e1) + law_.b2.V(p.e2));
  }
}

// Uniform grids by index (no accumulation of rounding): t_j = j * dt.
struct Grid {
  double dt;
  long n;  // last index with j*dt <= t_end (+1e-9 relative slack)
  long j = 0;
  Grid(double step, double t_end) : dt(step), n(static_cast<long>(std::floor(t_end / step * (1 + 1e-12) + 1e-9))) {}
  double next() const { return static_cast<double>(j) * dt; }
  bool done() const { return j > n; }
};

bool Loop::run_cvode() {
  const bool continuous = s_.sim.monitor == Monitor::continuous && s_.trigger.mode != TriggerMode::ttm;
  nroots_ = continuous ? 3 : 2;
  const double t_end = s_.sim.t_end;
  std::array<double, 4> y0{};
  y0[0] = s_.init.x1;
  y0[1] = s_.init.x2;
  y0[2] = s_.init.dhat;
  if (n_ == 4) y0[3] = s_.init.x2;  // the copy starts at the measured x2
  if (split_) {
    track_ = make_track(ctx_);
    if (s_.sim.observer_splice) {
      const ObserverSolver os = s_.sim.observer_solver;
      auto ref =
          opt_.observer_cache
              ? opt_.observer_cache->get(obs_, truth_, s_.sim.rtol, s_.sim.atol, t_end, s_.sim.max_steps, os)
              : ObserverReferenceCache::build(obs_, truth_, s_.sim.rtol, s_.sim.atol, t_end, s_.sim.max_steps, os);
      if (ref) track_->set_reference(std::move(ref));
    }
  }
  if (opt_.threads == 2) start_worker();
  if (split_ && !ensure_observer(0.0, y0.data())) return false;
  Point p = point(0.0, y0.data());
  if (!fire(0.0, y0.data(), p)) {
    observe(p, y0.data(), false);
    return false;
  }
  PlantSolverSettings ps;
  ps.kind = solver_kind();
  ps.n = ny_;
  ps.root_directions.assign({-1, -1, +1});
  ps.root_directions.resize(static_cast<std::size_t>(nroots_));
  // The event condition jumps where the adaptive thresholds switch (dopri5 locates such a
  // jump as the zero of the switch behind it).
  switches_ = nroots_ == 3 && s_.trigger.mode == TriggerMode::aetm;
  ps.switches = switches_ ? Trigger::kSwitches : 0;
  ps.rtol = s_.sim.rtol;
  ps.atol = s_.sim.atol;
  ps.max_steps = s_.sim.max_steps;
  solver_ = make_plant_solver(ps, *this, ctx_);
  sum_.plant_solver = to_string(ps.kind);
  if (!solver_ok(solver_->init(0.0, y0.data()), "solver init", 0.0, y0.data())) return false;
  Grid out(s_.sim.output_dt, t_end);
  Grid samp(s_.sim.Ts, t_end);
  samp.j = 1;
  const bool sampled = !continuous;
  // t = 0 grid point
  observe(p, y0.data(), opt_.record_trajectory);
  out.j = 1;
  bool end_done = false;
  // One internal step at a time; every query instant (output grid, sampling instants,
  // t_end) inside the step is answered from the solver's interpolant, in time order,
  // before a root found in the step is acted on. A control update at a sampling instant
  // restarts the solver there and discards the rest of the step (and any root in it).
  std::array<double, 4> yq{};
  double tr = 0.0;
  for (;;) {
    const int flag = solver_->step(t_end, tr);
    if (failed_) return false;                         // the observer track failed inside a callback
    if (worker_failed()) return false;                 // the run is discarded (see GridItem)
    double* ys = solver_->y();
    if (!solver_ok(flag, "step", tr, ys)) return false;
    const bool root = flag == CV_ROOT_RETURN;  // == ARK_ROOT_RETURN
    bool restarted = false;
    for (;;) {
      double tq = HUGE_VAL;
      if (!out.done()) tq = out.next();
      if (sampled && !samp.done()) tq = std::min(tq, samp.next());
      if (!end_done) tq = std::min(tq, t_end);
      if (tq == HUGE_VAL || tq > tr) break;
      const bool at_out = !out.done() && out.next() == tq;
      const bool at_samp = sampled && !samp.done() && samp.next() == tq;
      if (tq >= t_end) end_done = true;
      if (!solver_ok(solver_->dense(tq, yq.data()), "dense output", tr, ys)) return false;
      if (!ensure_observer(tq, yq.data())) return false;
      if (!at_samp) {  // the output grid (or t_end off it): its Point does not act on the loop
        if (!observe_grid(tq, yq.data(), at_out && opt_.record_trajectory)) return false;
        if (at_out) ++out.j;
        continue;
      }
      std::array<double, 4> yf = full(tq, yq.data());
      p = point(tq, yf.data());
      if (!check_finite(tq, yf.data(), p)) return false;
      if (at_out) {
        observe(p, yf.data(), opt_.record_trajectory);
        ++out.j;
      }
      ++samp.j;
      if (tq < t_end && (s_.trigger.mode == TriggerMode::ttm || p.cond >= 0.0)) {
        if (!at_out) observe(p, yf.data(), false);
        if (!fire(tq, yf.data(), p)) return false;
        ++restarts_;
        if (!solver_ok(solver_->restart(tq, yq.data()), "restart", tq, yq.data())) return false;
        restarted = true;
        break;
      }
    }
    if (restarted) continue;
    if (end_done && out.done() && (!sampled || samp.done())) return true;
    if (!root || tr > t_end) continue;
    int found[3] = {0, 0, 0};
    if (!ensure_observer(tr, ys)) return false;
    std::array<double, 4> yf = full(tr, ys);
    if (!solver_ok(solver_->root_info(found), "root_info", tr, ys)) return false;
    p = point(tr, yf.data());
    if (found[0] || found[1]) {
      observe(p, yf.data(), false);
      barrier_hit_ = true;
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s reached the barrier (e1 = %.17g, e2 = %.17g)", found[0] ? "e1" : "e2", p.e1,
                    p.e2);
      fail(RunStatus::non_finite, buf, tr, yf.data());
      return false;
    }
    observe(p, yf.data(), false);
    if (!fire(tr, yf.data(), p)) return false;
    ++restarts_;
    if (!solver_ok(solver_->restart(tr, ys), "restart", tr, ys)) return false;
  }
}

bool Loop::run_fixed_step() {
  const double Ts = s_.sim.Ts, t_end = s_.sim.t_end;
  const long N = static_cast<long>(std::floor(t_end / Ts * (1 + 1e-12) + 1e-9));
  const long stride = std::max(1L, std::lround(s_.sim.output_dt / Ts));
  std::vector<double> y(n_), k1(n_), k2(n_), k3(n_), k4(n_), tmp(n_);
  y[0] = s_.init.x1;
  y[1] = s_.init.x2;
  y[2] = s_.init.dhat;
  if (n_ == 4) y[3] = s_.init.x2;
  Point p = point(0.0, y.data());
  if (!fire(0.0, y.data(), p)) {
    observe(p, y.data(), false);
    return false;
  }
  observe(p, y.data(), opt_.record_trajectory);
  const bool rk4 = s_.sim.integrator == FixedStepMethod::rk4;
  for (long k = 1; k <= N; ++k) {
    const double t0 = static_cast<double>(k - 1) * Ts, t = static_cast<double>(k) * Ts;
    const double hstep = t - t0;
    rhs(t0, y.data(), k1.data());
    if (rk4) {
      for (int i = 0; i < n_; ++i) tmp[i] = y[i] + 0.5 * hstep * k1[i];
      rhs(t0 + 0.5 * hstep, tmp.data(), k2.data());
      for (int i = 0; i < n_; ++i) tmp[i] = y[i] + 0.5 * hstep * k2[i];
      rhs(t0 + 0.5 * hstep, tmp.data(), k3.data());
      for (int i = 0; i < n_; ++i) tmp[i] = y[i] + hstep * k3[i];
      rhs(t, tmp.data(), k4.data());
      for (int i = 0; i < n_; ++i) y[i] += hstep / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    } else {
      for (int i = 0; i < n_; ++i) y[i] += hstep * k1[i];
    }
    ++steps_;
    p = point(t, y.data());
    if (!check_finite(t, y.data(), p)) return false;
    const bool at_out = (k % stride == 0) || k == N;
    if (at_out) observe(p, y.data(), opt_.record_trajectory);
    if (k < N && (s_.trigger.mode == TriggerMode::ttm || p.cond >= 0.0)) {
      if (!at_out) observe(p, y.data(), false);
      if (!fire(t, y.data(), p)) return false;
    }
  }
  return true;
}

// Linear-interpolation percentile (type 7) of sorted x.
double percentile(const std::vector<double>& x, double q) {
  const double pos = q * static_cast<double>(x.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < x.size() ? x[i] + f * (x[i + 1] - x[i]) : x[i];
}

// First evaluation time from which v stays <= level (none if the last point is above).
std::optional<double> enter_and_stay(const std::vector<double>& t, const std::vector<double>& v, double level) {
  if (t.empty()) return std::nullopt;
  std::size_t last_above = t.size();
  for (std::size_t i = t.size(); i-- > 0;)
    if (v[i] > level) {
      last_above = i;
      break;
    }
  if (last_above == t.size()) return t.front();
  if (last_above + 1 == t.size()) return std::nullopt;
  return t[last_above + 1];
}

void Loop::finish(RunResult& r) {
  Summary& S = sum_;
  S.events = static_cast<long>(ev_t_.size());
  S.ttm_updates = std::lround(s_.sim.t_end / s_.sim.Ts);
  S.saving_percent = S.ttm_updates > 0 ? 100.0 * (1.0 - static_cast<double>(S.events) / static_cast<double>(S.ttm_updates)) : 0.0;
  std::vector<double> dts;
  for (std::size_t i = 1; i < ev_t_.size(); ++i) dts.push_back(ev_t_[i] - ev_t_[i - 1]);
  if (!dts.empty()) {
    std::sort(dts.begin(), dts.end());
    S.min_inter_event_s = dts.front();
    S.inter_event_p5_s = percentile(dts, 0.05);
    S.inter_event_p50_s = percentile(dts, 0.50);
    S.inter_event_p95_s = percentile(dts, 0.95);
  }
  S.max_abs_xd = max_xd_;
  S.max_abs_d = max_d_;
  S.t_final = pt_t_.empty() ? 0.0 : pt_t_.back();
  if (S.status == RunStatus::ok) {
    S.settling_time_e1_s = enter_and_stay(pt_t_, pt_e1_, s_.sim.settle_band * max_xd_);
    S.band_5pct_s = enter_and_stay(pt_t_, pt_e1_, 0.05 * max_xd_);
    S.band_1pct_s = enter_and_stay(pt_t_, pt_e1_, 0.01 * max_xd_);
    S.band_05pct_s = enter_and_stay(pt_t_, pt_e1_, 0.005 * max_xd_);
    S.observer_settling_s = enter_and_stay(pt_t_, pt_dt_, s_.sim.observer_band * max_d_);
  }
  if (barrier_hit_) S.constraints_ok = false;
  S.max_abs_u = max_abs_u_;
  r.trajectory = std::move(traj_);
  if (eq57_points_ == 0) S.worst_eq57_residual = 0.0;
  rhs_evals_ += track_rhs_;
  steps_ += track_steps_;
  S.rhs_evals = rhs_evals_;
  S.root_evals = root_evals_;
  S.steps = steps_;
  S.restarts = restarts_;
  r.summary = S;
}

RunResult Loop::run() {
  RunResult r;
  out_ = &r;
  const auto t0 = std::chrono::steady_clock::now();
  sum_.trig_math = to_string(trigm_);
  const long npts = static_cast<long>(s_.sim.t_end / s_.sim.output_dt) + 4;
  pt_t_.reserve(static_cast<std::size_t>(npts) * 2);
  pt_e1_.reserve(static_cast<std::size_t>(npts) * 2);
  pt_dt_.reserve(static_cast<std::size_t>(npts) * 2);
  if (s_.sim.monitor == Monitor::fixed_step) {
    sum_.plant_solver = "fixed-step";
    run_fixed_step();
  } else {
    if (SUNContext_Create(nullptr, &ctx_) != 0) {
      std::vector<double> y0{s_.init.x1, s_.init.x2, s_.init.dhat};
      fail(RunStatus::solver_failure, "SUNContext_Create failed", 0.0, y0.data());
    } else {
      run_cvode();  // starts the grid worker (RunOptions::threads = 2)
      stop_worker();
      if (solver_) steps_ += solver_->steps();
      solver_.reset();
      finish_track();
      SUNContext_Free(&ctx_);
    }
  }
  finish(r);
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out_ = nullptr;
  return r;
}

}  // namespace

RunResult simulate(const Scenario& s, const RunOptions& opt) {
  validate(s);
  if (opt.threads != 1 && opt.threads != 2)
    throw InvalidParameter("threads", std::to_string(opt.threads), "1 or 2");
  RunResult r;
  {
    Loop loop(s, opt);
    r = loop.run();
    if (!loop.worker_failed() || !opt.grid_worker_rerun) return r;
  }
  // The grid worker met a point the run stops at: the sequential run says what happens there.
  RunOptions one = opt;
  one.threads = 1;
  const double first_s = r.summary.wall_s;
  Loop loop(s, one);
  r = loop.run();
  r.summary.wall_s += first_s;
  return r;
}

void raise_if_failed(const RunResult& r) {
  const Summary& S = r.summary;
  if (S.status == RunStatus::ok) return;
  const std::string code_name = S.cvode_code ? S.cvode_code_name : to_string(S.status);
  throw SolverFailure(to_string(S.status) + ": " + S.message, S.fail_t, S.fail_state, S.cvode_code, code_name);
}

}  // namespace ftaudit::sim
