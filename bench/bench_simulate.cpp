// One 20-s run of each paper example in each monitoring mode (Google Benchmark):
// median wall time, RHS and root-function evaluations, steps, restarts, for
//   the reference solver   (sim.solver = cvode: Adams for the plant, the literal FTDO on its own)
//   the ERK plant solver   (sim.solver = erk, ARKODE)
//   the dopri5 plant solver (sim.solver = dopri5, Boost.Odeint, the same Dormand-Prince pair)
//   dopri5 + radau5        (sim.observer_solver = radau5: the FTDO by the scalar Radau IIA(5))
//   ... + libmvec          (sim.trig = libmvec: sin and cos by glibc's AVX2 vector functions)
//   ... on two threads     (RunOptions::threads = 2, `simulate --threads 2`: the output grid's
//                           Points and metrics and the FTDO on a second thread; the same bits),
//                           with libm and with libmvec
//   the sweep's settings   (dopri5 + radau5 + sim.observer_splice with a shared reference)
//   the naive baseline     (one coupled CVODE BDF system, difference-quotient Jacobian,
//                           CVODE memory rebuilt at every event: what a first loop does)
//   the observer alone     (ObserverTrack over 20 s, cvode and radau5: the floor of a single
//                           run with the literal FTDO at this tolerance)
// and, last, the medians and ratios against the naive loop measured in the same run
// (target: <= 2 ms for numerical/continuous at rtol 1e-8). docs/performance.md.
// The loop of order n (simulate_n): whole runs of the chain of order 2..6 and of the motor-arm,
// sampled and continuous, from the gentle start (e2(0) = 0.1, Ts = 0.001 s: docs_tables.py's
// gentle_start()), each printed with the horizon it reached (runs of order >= 3 stop at their
// barrier or at the Zeno guard, docs/reconstruction.md), and the ratio of the chain of order 3's
// continuous run to the chain of order 2's, over the whole runs and over the same horizon
// (the order-2 run cut at the order-3 run's stop); issue target: within 3x. Each order-n row
// names its events, solver steps and evaluations of the laws (SummaryN::law_evals), and the
// regularised pairs split the ratio of whole runs into the ratio of law evaluations and the
// ratio of time per law evaluation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <tuple>
#include <vector>

#include <sundials/sundials_context.h>

#include "bench/same_run.hpp"
#include "src/observer/observer_track.hpp"
#include "src/observer/reference_cache.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/simulate.hpp"
#include "src/sim/simulate_n.hpp"

namespace {
using namespace ftaudit::sim;

enum class Variant {
  reference,
  erk,
  dopri5,
  dopri5_radau5,
  dopri5_radau5_libmvec,
  dopri5_radau5_2threads,
  dopri5_radau5_libmvec_2threads,
  sweep,
  naive
};

bool two_threads(Variant v) {
  return v == Variant::dopri5_radau5_2threads || v == Variant::dopri5_radau5_libmvec_2threads;
}
bool libmvec(Variant v) {
  return v == Variant::dopri5_radau5_libmvec || v == Variant::dopri5_radau5_libmvec_2threads;
}

Scenario make(Example ex, Monitor m, Variant v) {
  Scenario s = default_scenario(ex);
  s.sim.monitor = m;
  if (v == Variant::erk) s.sim.solver = Solver::erk;
  const bool radau5 = v == Variant::dopri5_radau5 || libmvec(v) || two_threads(v) || v == Variant::sweep;
  if (radau5 || v == Variant::dopri5) s.sim.solver = Solver::dopri5;
  if (radau5) s.sim.observer_solver = ObserverSolver::radau5;
  if (libmvec(v)) s.sim.trig = ftaudit::TrigMath::libmvec;
  if (v == Variant::sweep) s.sim.observer_splice = true;
  return s;
}

ObserverReferenceCache& shared_cache() {
  static ObserverReferenceCache c;  // the bench's one sweep
  return c;
}

RunOptions options(Variant v) {
  RunOptions o;
  o.record_trajectory = o.record_events = false;
  o.naive_baseline = v == Variant::naive;
  o.threads = two_threads(v) ? 2 : 1;
  if (v == Variant::sweep) o.observer_cache = &shared_cache();
  return o;
}

void run_case(benchmark::State& st, Scenario s, Variant v) {
  const RunOptions o = options(v);
  Summary last;
  for (auto _ : st) {
    RunResult r = simulate(s, o);
    benchmark::DoNotOptimize(r.summary.events);
    last = r.summary;
  }
  st.counters["rhs_evals"] = static_cast<double>(last.rhs_evals);
  st.counters["root_evals"] = static_cast<double>(last.root_evals);
  st.counters["steps"] = static_cast<double>(last.steps);
  st.counters["events"] = static_cast<double>(last.events);
  st.counters["restarts"] = static_cast<double>(last.restarts);
  st.counters["ok"] = last.status == RunStatus::ok ? 1.0 : 0.0;
}

long observer_alone(Example ex, ObserverSolver solver) {
  const Scenario s = default_scenario(ex);
  ObserverTrack::Tuning tuning;
  tuning.solver = solver;
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  long steps = 0;
  {
    ObserverTrack T(ctx, Observer{s.observer}, true_plant(s),
                    {.dhat0 = s.init.dhat,
                     .rtol = s.sim.rtol,
                     .atol = s.sim.atol,
                     .t_end = s.sim.t_end,
                     .max_steps = s.sim.max_steps,
                     .tuning = tuning});
    T.ensure(s.sim.t_end);
    steps = T.steps();
  }
  SUNContext_Free(&ctx);
  return steps;
}

void observer_case(benchmark::State& st, Example ex, ObserverSolver solver) {
  long steps = 0;
  for (auto _ : st) benchmark::DoNotOptimize(steps = observer_alone(ex, solver));
  st.counters["steps"] = static_cast<double>(steps);
}

void register_all() {
  const std::pair<const char*, Example> exs[] = {{"numerical", Example::numerical}, {"robot_arm", Example::robot_arm}};
  const std::pair<const char*, Monitor> mons[] = {
      {"continuous", Monitor::continuous}, {"sampled", Monitor::sampled}, {"fixed_step", Monitor::fixed_step}};
  const std::pair<const char*, Variant> vars[] = {
      {"reference", Variant::reference},
      {"erk", Variant::erk},
      {"dopri5", Variant::dopri5},
      {"dopri5_radau5", Variant::dopri5_radau5},
      {"dopri5_radau5_libmvec", Variant::dopri5_radau5_libmvec},
      {"dopri5_radau5_2threads", Variant::dopri5_radau5_2threads},
      {"dopri5_radau5_libmvec_2threads", Variant::dopri5_radau5_libmvec_2threads},
      {"sweep", Variant::sweep}};
  for (auto [en, ex] : exs) {
    for (auto [mn, m] : mons)
      for (auto [vn, v] : vars) {
        if (m == Monitor::fixed_step && v != Variant::reference) continue;  // no CVODE/ARKODE there
        const std::string name = std::string("simulate/") + en + "/" + mn + "/aetm/" + vn;
        benchmark::RegisterBenchmark(name.c_str(), run_case, make(ex, m, v), v)
            ->Unit(benchmark::kMillisecond)
            ->Repetitions(5)
            ->ReportAggregatesOnly(true);
      }
    for (auto [on, os] : {std::pair{"cvode", ObserverSolver::cvode}, std::pair{"radau5", ObserverSolver::radau5}})
      benchmark::RegisterBenchmark((std::string("observer_alone/") + en + "/" + on).c_str(), observer_case, ex, os)
          ->Unit(benchmark::kMillisecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
  }
  benchmark::RegisterBenchmark("naive_bdf_full_reinit/numerical/continuous/aetm", run_case,
                               make(Example::numerical, Monitor::continuous, Variant::naive), Variant::naive)
      ->Unit(benchmark::kMillisecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
}

/// The order-n examples from the gentle start: x2(0) = alpha_1(0) + 0.1, Ts = 0.001 s.
Scenario gentle(Example ex, int n, Monitor m) {
  Scenario s = default_scenario(ex);
  if (ex == Example::chain) s.plant.n = n;
  s.sim.monitor = m;
  s.sim.Ts = 0.001;
  s.init.x2 = -4.31228524746027;
  return s;
}
void order_n_case(benchmark::State& st, Scenario s) {
  SummaryN S;
  for (auto _ : st) {
    S = simulate_n(s, false).summary;
    benchmark::DoNotOptimize(S.events);
  }
  st.counters["horizon_s"] = S.status == RunStatus::ok ? S.t_final : S.fail_t;
  st.counters["events"] = static_cast<double>(S.events);
}
void register_order_n() {
  for (const Monitor m : {Monitor::sampled, Monitor::continuous}) {
    const std::string mn = m == Monitor::sampled ? "sampled" : "continuous";
    for (int n = 2; n <= 6; ++n)
      benchmark::RegisterBenchmark(("order_n/chain" + std::to_string(n) + "/" + mn).c_str(), order_n_case,
                                   gentle(Example::chain, n, m))
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("order_n/motor-arm/" + mn).c_str(), order_n_case, gentle(Example::motor_arm, 3, m))
        ->Unit(benchmark::kMillisecond);
  }
}

double ms_of(const std::function<void()>& f) {
  return ftaudit::bench::wall_time<std::milli>(f);
}
using ftaudit::bench::median;

/// One row of the same-run summary: its run, and its times over the interleaved rounds.
struct Row {
  const char* name;
  std::function<void()> run;
  std::vector<double> t;
};
std::function<void()> sim_run(Monitor m, Variant v) {
  return
      [s = make(Example::numerical, m, v), o = options(v)] { benchmark::DoNotOptimize(simulate(s, o).summary.events); };
}
}  // namespace

/// The order-n rows of the same-run summary, interleaved as above.
void order_n_summary() {
  struct RowN {
    std::string name;
    Scenario s;
    double horizon = 0.0;
    long events = 0;
    std::string status;
    std::vector<double> t;
    long steps = 0, law_evals = 0;
  };
  // A row named NAME for scenario s, run once (the warm-up) for what it reaches.
  auto measured = [](std::string name, Scenario s) {
    RowN r{std::move(name), std::move(s), 0.0, 0, "", {}, 0, 0};
    const SummaryN S = simulate_n(r.s, false).summary;
    r.horizon = S.status == RunStatus::ok ? S.t_final : S.fail_t;
    r.events = S.events;
    r.status = to_string(S.status);
    r.steps = S.steps;
    r.law_evals = S.law_evals;
    return r;
  };
  std::vector<RowN> rows;
  for (const Monitor m : {Monitor::sampled, Monitor::continuous}) {
    const std::string mn = m == Monitor::sampled ? "sampled" : "continuous";
    for (int n = 2; n <= 6; ++n)
      rows.push_back(measured("chain n = " + std::to_string(n) + ", " + mn, gentle(Example::chain, n, m)));
    rows.push_back(measured("motor-arm, " + mn, gentle(Example::motor_arm, 3, m)));
  }
  const std::size_t c2 = 6, c3 = 7;  // the chain of order 2 and 3, continuous
  Scenario cut = rows[c2].s;
  cut.sim.t_end = rows[c3].horizon;
  rows.push_back(measured("chain n = 2, continuous, cut at the n = 3 run's stop", cut));
  // The same continuous runs under the opt-in regularisation (control.sig_eps, a departure from
  // the paper), which removes the singularity at e1 = 0 that stops the runs of order 3: the
  // cost of order 3 against order 2 over the same 20 s; then the chain of order 2 and 3 again
  // with sim.solver = dopri5, which restarts at an event with its last step size (CVODE
  // restarts at order 1).
  constexpr double kSigEps = 0.01;
  auto regularised = [&](Example ex, int n, bool dopri5) {
    Scenario s = gentle(ex, n, Monitor::continuous);
    s.control.sig_eps = kSigEps;
    if (dopri5) s.sim.solver = Solver::dopri5;
    return s;
  };
  const std::size_t r2 = rows.size(), r3 = r2 + 1;
  rows.push_back(measured("chain n = 2, continuous, sig_eps = 0.01", regularised(Example::chain, 2, false)));
  rows.push_back(measured("chain n = 3, continuous, sig_eps = 0.01", regularised(Example::chain, 3, false)));
  rows.push_back(measured("motor-arm, continuous, sig_eps = 0.01", regularised(Example::motor_arm, 3, false)));
  const std::size_t d2 = rows.size(), d3 = d2 + 1;
  for (const int n : {2, 3})
    rows.push_back(measured("chain n = " + std::to_string(n) + ", continuous, sig_eps = 0.01, dopri5",
                            regularised(Example::chain, n, true)));
  constexpr int kRounds = 7;
  for (int k = 0; k < kRounds; ++k)
    for (RowN& r : rows)
      r.t.push_back(ms_of([&r] { benchmark::DoNotOptimize(simulate_n(r.s, false).summary.events); }));
  std::printf("order n, gentle start (e2(0) = 0.1, Ts = 0.001 s), rtol 1e-8, medians over %d interleaved rounds:\n",
              kRounds);
  for (const RowN& r : rows)
    std::printf("  %-52s %9.3f ms  reached t = %-9.4g s (%s, %ld events, %ld solver steps, %ld law evaluations)\n",
                r.name.c_str(), median(r.t), r.horizon, r.status.c_str(), r.events, r.steps, r.law_evals);
  auto ratio = [&](const RowN& a, const RowN& b) {
    std::vector<double> q;
    for (int k = 0; k < kRounds; ++k) q.push_back(a.t[static_cast<std::size_t>(k)] / b.t[static_cast<std::size_t>(k)]);
    return median(q);
  };
  const RowN& cut_row = rows[r2 - 1];  // the order-2 run cut at the order-3 run's stop
  std::printf(
      "  chain n = 3 / n = 2, continuous: whole runs x%.2f (horizons %.4g s and %.4g s); same horizon x%.2f; "
      "per simulated second x%.1f; per event x%.2f; per solver step x%.2f  (issue target: within 3x)\n",
      ratio(rows[c3], rows[c2]), rows[c3].horizon, rows[c2].horizon, ratio(rows[c3], cut_row),
      ratio(rows[c3], rows[c2]) * rows[c2].horizon / rows[c3].horizon,
      ratio(rows[c3], cut_row) * static_cast<double>(cut_row.events) / static_cast<double>(rows[c3].events),
      ratio(rows[c3], rows[c2]) * static_cast<double>(rows[c2].steps) / static_cast<double>(rows[c3].steps));
  for (const auto& [a, b, solver] : {std::tuple{r2, r3, ""}, std::tuple{d2, d3, ", dopri5"}}) {
    const RowN &g2 = rows[a], &g3 = rows[b];
    std::printf(
        "  chain n = 3 / n = 2, continuous, sig_eps = %.2g%s (a departure): whole runs x%.2f (horizons %.4g s and "
        "%.4g s; %ld and %ld events); per event x%.2f; per solver step x%.2f; law evaluations x%.2f (%.1f and %.1f "
        "per event); per law evaluation x%.2f  (issue target: within 3x)\n",
        kSigEps, solver, ratio(g3, g2), g3.horizon, g2.horizon, g3.events, g2.events,
        ratio(g3, g2) * static_cast<double>(g2.events) / static_cast<double>(g3.events),
        ratio(g3, g2) * static_cast<double>(g2.steps) / static_cast<double>(g3.steps),
        static_cast<double>(g3.law_evals) / static_cast<double>(g2.law_evals),
        static_cast<double>(g2.law_evals) / static_cast<double>(g2.events),
        static_cast<double>(g3.law_evals) / static_cast<double>(g3.events),
        ratio(g3, g2) * static_cast<double>(g2.law_evals) / static_cast<double>(g3.law_evals));
  }
}

int main(int argc, char** argv) {
  register_all();
  register_order_n();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  // Same-run summary, interleaved: every round runs every row once, so that the shared
  // machine's slow phases (+-30 % over minutes) fall on all rows alike. A row's figure is its
  // median over the rounds; its ratio, the median over the rounds of naive / row in the same round.
  std::vector<Row> rows;
  // rows 0-11, in the order the printout below indexes them
  const std::tuple<const char*, Monitor, Variant> sims[] = {
      {"naive", Monitor::continuous, Variant::naive},
      {"c-reference", Monitor::continuous, Variant::reference},
      {"c-erk", Monitor::continuous, Variant::erk},
      {"c-dopri5", Monitor::continuous, Variant::dopri5},
      {"c-dopri5-radau5", Monitor::continuous, Variant::dopri5_radau5},
      {"c-libmvec", Monitor::continuous, Variant::dopri5_radau5_libmvec},
      {"c-2threads", Monitor::continuous, Variant::dopri5_radau5_2threads},
      {"c-libmvec-2threads", Monitor::continuous, Variant::dopri5_radau5_libmvec_2threads},
      {"s-reference", Monitor::sampled, Variant::reference},
      {"s-erk", Monitor::sampled, Variant::erk},
      {"s-dopri5", Monitor::sampled, Variant::dopri5},
      {"s-sweep", Monitor::sampled, Variant::sweep}};
  for (const auto& [name, m, v] : sims) rows.push_back({name, sim_run(m, v), {}});
  rows.push_back(
      {"obs-cvode", [] { benchmark::DoNotOptimize(observer_alone(Example::numerical, ObserverSolver::cvode)); }, {}});
  rows.push_back(
      {"obs-radau5", [] { benchmark::DoNotOptimize(observer_alone(Example::numerical, ObserverSolver::radau5)); }, {}});
  constexpr int kRounds = 15;
  for (Row& r : rows) r.run();  // warm-up (the sweep row builds its shared reference here)
  for (int k = 0; k < kRounds; ++k)
    for (Row& r : rows) r.t.push_back(ms_of(r.run));
  auto ms = [&](std::size_t i) { return median(rows[i].t); };
  auto ratio = [&](std::size_t num, std::size_t den) {
    std::vector<double> q;
    for (int k = 0; k < kRounds; ++k)
      q.push_back(rows[num].t[static_cast<std::size_t>(k)] / rows[den].t[static_cast<std::size_t>(k)]);
    return median(q);
  };
  std::printf(
      "numerical, rtol 1e-8, medians over %d interleaved rounds (ms) and ratio naive / variant (median of\n"
      "the rounds' ratios):\n",
      kRounds);
  const char* avx = ftaudit::libmvec_available() ? "" : " (no AVX2: libm)";
  std::printf(
      "  continuous  naive BDF + full re-init %.3f | reference %.3f (x%.1f) | erk %.3f (x%.1f) | "
      "dopri5 %.3f (x%.1f) | dopri5 + radau5 %.3f (x%.1f) | + libmvec %.3f (x%.1f)%s\n",
      ms(0), ms(1), ratio(0, 1), ms(2), ratio(0, 2), ms(3), ratio(0, 3), ms(4), ratio(0, 4), ms(5), ratio(0, 5), avx);
  std::printf(
      "  continuous, two threads (the output grid and the FTDO on the second): dopri5 + radau5 %.3f (x%.1f) | + "
      "libmvec "
      "%.3f (x%.1f)%s  target 2 ms\n",
      ms(6), ratio(0, 6), ms(7), ratio(0, 7), avx);
  std::printf(
      "  sampled     reference %.3f (x%.1f) | erk %.3f (x%.1f) | dopri5 %.3f (x%.1f) | sweep settings %.3f "
      "(x%.1f)  budget for 1000 samples/s on 2 cores: 2 ms\n",
      ms(8), ratio(0, 8), ms(9), ratio(0, 9), ms(10), ratio(0, 10), ms(11), ratio(0, 11));
  std::printf(
      "  observer alone (literal FTDO, 20 s): cvode %.3f ms | radau5 %.3f ms (x%.1f), the floor of a single "
      "run without the splice\n",
      ms(12), ms(13), ratio(12, 13));
  order_n_summary();
  return 0;
}
