#include "src/sim/simulate.hpp"

#include <chrono>
#include <memory>
#include <optional>

#include "src/core/error.hpp"
#include "src/observer/observer_track.hpp"
#include "src/observer/reference_cache.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/control_loop.hpp"
#include "src/sim/grid_worker.hpp"
#include "src/sim/track_setup.hpp"
#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim {
namespace {

PlantSolverKind solver_kind(const Scenario& s, const RunOptions& opt, bool split) {
  return opt.naive_baseline ? PlantSolverKind::naive : plant_solver_kind(s, split);
}

/// sim.observer_splice: the shared (or a fresh) reference solution for the track.
void attach_reference(ObserverTrack& track, const Scenario& s, const RunOptions& opt, const Observer& obs,
                      const Plant& truth) {
  const ObserverSolver os = s.sim.observer_solver;
  auto ref = opt.observer_cache
                 ? opt.observer_cache->get(obs, truth, s.sim.rtol, s.sim.atol, s.sim.t_end, s.sim.max_steps, os)
                 : ObserverReferenceCache::build(obs, truth, s.sim.rtol, s.sim.atol, s.sim.t_end, s.sim.max_steps, os);
  if (ref) track.set_reference(std::move(ref));
}

}  // namespace

RunParts standard_parts(const Scenario& s) {
  RunParts p{make_law(s), nullptr};
  p.check = std::make_shared<const PointCheck>(p.law);
  return p;
}

RunResult simulate_attempt(const Scenario& s, const RunOptions& opt, const RunParts& parts, bool& worker_failed) {
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  const Plant truth = true_plant(s);
  const VirtualLaw& law = parts.law;
  const Trigger trig{s.trigger, s.control.r};
  const Observer obs{s.observer};
  const TrigMath trigm = s.sim.trig == TrigMath::libmvec && libmvec_available() ? TrigMath::libmvec : TrigMath::libm;
  const LoopModel model{truth, law, trig, obs, trigm};
  const int n = s.observer.form == ObserverForm::implementable ? 4 : 3;
  const bool fixed = s.sim.monitor == Monitor::fixed_step;
  // The literal FTDO does not depend on the plant or on u: integrated on its own
  // (ObserverTrack), never restarted; the naive baseline keeps the coupled loop.
  const bool split = s.observer.form == ObserverForm::literal && !opt.naive_baseline && !fixed;

  RunFailure failure;
  ControlUpdates updates(s.sim, opt.record_events ? &r.events : nullptr);
  ClosedLoopSystem sys(model, n, split, failure);
  RunMetrics metrics(s, law, truth, opt.check_consistency);
  const PointCheck& check = *parts.check;
  DriverStats stats;
  long track_rhs = 0, track_steps = 0;
  std::optional<double> splice_s;
  // The SUNDIALS context (adaptive monitors only) and the split observer's track.
  std::optional<SundialsContext> ctx;
  std::unique_ptr<ObserverTrack> track;
  if (!fixed) {
    ctx.emplace();
    if (!ctx->ok()) {
      const double y0[4] = {s.init.x1, s.init.x2, s.init.dhat, 0.0};
      failure.fail(RunStatus::solver_failure, "SUNContext_Create failed", 0.0, y0, n);
    } else if (split) {
      track = make_track(s, obs, truth, ctx->get());
      if (s.sim.observer_splice) attach_reference(*track, s, opt, obs, truth);
      sys.set_track(track.get());
    }
  }
  const bool adaptive = ctx && ctx->ok();
  // Where the points go: the grid worker (second thread) or this thread.
  std::unique_ptr<PointSink> sink;
  if (adaptive && opt.threads == 2) {
    GridWorker::TrackFactory factory;
    if (split && !s.sim.observer_splice) factory = [&](SUNContext c) { return make_track(s, obs, truth, c); };
    sink = std::make_unique<GridWorker>(model, sys, check, std::move(metrics), s.sim.t_end, std::move(factory));
  } else {
    sink = std::make_unique<DirectSink>(sys, check, failure, std::move(metrics));
  }
  ControlLoop loop(s, sys, updates, failure, check, *sink);
  if (fixed) {
    stats.plant_solver = "fixed-step";
    run_fixed_step(loop, opt.record_trajectory, stats);
  } else if (adaptive) {
    sink->start(track.get());
    const PlantSolverSettings ps = plant_solver_settings(s, solver_kind(s, opt, split));
    run_adaptive(loop, ps, ctx->get(), opt.record_trajectory, stats);
    sink->stop();
    if (track) {
      track_rhs = track->rhs_evals();
      track_steps = track->steps();
      if (track->spliced()) splice_s = track->splice_time();
    }
  }
  worker_failed = sink->failed();
  Summary S = sink->metrics().finish(!failure.failed(), r.trajectory);
  failure.write_to(S);
  updates.write_to(S);
  S.rhs_evals = sys.rhs_evals() + track_rhs;
  S.root_evals = sys.root_evals();
  S.steps = stats.steps + track_steps;
  S.restarts = stats.restarts;
  S.interior_roots = stats.interior_roots;
  S.plant_solver = stats.plant_solver;
  S.trig_math = to_string(trigm);
  S.observer_splice_s = splice_s;
  r.summary = std::move(S);
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {
/// simulate() after validation: one attempt, and with threads = 2 a second on one thread
/// when the grid worker met a point the run stops at (the sequential run says what happens).
RunResult run_validated(const Scenario& s, const RunOptions& opt, const RunParts& parts) {
  if (is_order_n(s.example))
    throw InvalidParameter("example", to_string(s.example), "numerical | robot-arm (chain and motor-arm: simulate_n)");
  if (opt.threads != 1 && opt.threads != 2) throw InvalidParameter("threads", std::to_string(opt.threads), "1 or 2");
  if (is_baseline(s.control.design))
    throw InvalidParameter("control.design", "a baseline",
                           "fixed-time | finite-time (the baselines: simulate_baseline)");
  bool worker_failed = false;
  RunResult r = simulate_attempt(s, opt, parts, worker_failed);
  if (!worker_failed) return r;
  RunOptions one = opt;
  one.threads = 1;
  const double first_s = r.summary.wall_s;
  r = simulate_attempt(s, one, parts, worker_failed);
  r.summary.wall_s += first_s;
  return r;
}
}  // namespace

RunResult simulate(const Scenario& s, const RunOptions& opt, const RunParts& parts) {
  validate(s);
  return run_validated(s, opt, parts);
}

RunResult simulate(const Scenario& s, const RunOptions& opt) {
  validate(s);
  return run_validated(s, opt, standard_parts(s));
}

void raise_if_failed(const RunResult& r) {
  const Summary& S = r.summary;
  if (S.status == RunStatus::ok) return;
  const std::string code_name = S.cvode_code ? S.cvode_code_name : to_string(S.status);
  throw SolverFailure(to_string(S.status) + ": " + S.message, S.fail_t, S.fail_state, S.cvode_code, code_name);
}

}  // namespace ftaudit::sim
