// Sweep throughput (target: >= 1000 samples/s on 2 cores, numerical
// example, sampled monitoring). Counters: samples_per_s (wall clock).
//   BM_SweepSampled/threads:2          the sweep's defaults (apply_sweep_defaults: dopri5 plant
//                                      solver, radau5 observer, observer splice), paper
//                                      parameters, t_end = 20 s
//   BM_SweepSampledReference/threads:2 the same samples with the reference solver (CVODE,
//                                      no splice): the in-run baseline of the ratio printed last
//   BM_SweepFixedStep/threads:2        fixed-step RK4 monitor at T_s, for comparison
//   BM_SweepOverhead/threads:2         the sweep machinery alone (trivial model)
//   BM_SweepMotorArm/threads:2,        the order-n examples (montecarlo/sim_model_n.hpp), sweep
//   BM_SweepChain3/threads:2           defaults, sampled (target: >= 500 samples/s); their runs stop
//                                      at a barrier within the transient (docs/reconstruction.md)
//   BM_SweepChain3Full/threads:2       the chain of order 3 where its runs reach t_end: under the
//                                      opt-in regularisation control.sig_eps = 0.01 (a departure),
//                                      from a small box (e1 in +-0.05, e2 and e3 in +-0.1, d_hat(0)
//                                      = 0), so that the rate is that of whole runs
//   BM_SweepMotorArmFull/threads:2     the motor-arm where its runs reach t_end: the same
//                                      regularisation and box at sim.Ts = 0.005 s (at the
//                                      example's 0.01 s they stop at the e3 barrier)
// The order-3 sweeps also print their mean simulated horizon (t_final) and how many runs reach
// t_end: a rate of runs that stop early is not the rate of whole runs.
// The floor of each whole-run sweep: kFloorRuns of its samples run again one at a time for their
// counts of right-hand sides and law evaluations; each is priced at its cost measured here, at the
// states of those runs: a right-hand side of ClosedLoopN; one full evaluation of the laws
// (BacksteppingN::eval) per sampling instant in (0, t_final], the least sampled monitoring makes,
// and every other law evaluation at the cost of BacksteppingN::errors, the cheaper of the two
// kinds. Their sum is CPU time that no schedule of the same evaluations avoids, so `threads` over
// it bounds the sweep's rate from above.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bench/same_run.hpp"
#include "montecarlo/sim_model.hpp"
#include "montecarlo/sweep.hpp"
#include "src/scenario/components.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/closed_loop_n.hpp"
#include "src/sim/simulate_n.hpp"

namespace mc = ftaudit::montecarlo;
namespace sim = ftaudit::sim;

namespace {

// [defaults, reference, motor-arm, chain n = 3, chain n = 3 whole runs, motor-arm whole runs]
// samples/s
double g_rate[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
struct Horizon {  // over the last iteration's samples
  double mean_s = 0.0;
  long reach_end = 0, samples = 0;
};
Horizon g_horizon[6];
// The whole-run sweeps' first samples, for their floor (g_rate[4], g_rate[5]).
constexpr std::size_t kFloorRuns = 8;
struct FloorSamples {
  sim::Scenario base;
  std::vector<std::string> keys;
  std::vector<std::vector<double>> set;  // the first kFloorRuns rows' overrides
  int threads = 0;
};
FloorSamples g_floor[6];

struct SweepCase {
  sim::Example ex = sim::Example::numerical;
  std::vector<std::pair<std::string, std::string>> sets;  // scenario overrides
  std::vector<std::string> ranges;                        // --range specs over the admissible box
};

void sweep_bench(benchmark::State& state, const char* monitor, std::uint64_t n, int which = -1,
                 const SweepCase& k = {}) {
  auto base = sim::default_scenario(k.ex);
  if (which != 1) mc::apply_sweep_defaults(base);
  sim::set_value(base, "sim.monitor", monitor);
  for (const auto& [key, value] : k.sets) sim::set_value(base, key, value);
  mc::SweepConfig c;
  c.n = n;
  c.threads = static_cast<int>(state.range(0));
  c.space = mc::admissible_space(base, 0.01);
  mc::apply_ranges(c.space, k.ranges, base);
  const auto model = mc::make_sim_model(base, c.space);
  double samples = 0, wall = 0, cpu = 0;
  for (auto _ : state) {
    const auto run = mc::run_sweep(c, model);
    samples += static_cast<double>(run.table.rows.size());
    wall += run.wall_s;
    cpu += run.cpu_s;
    if (which >= 2 && !run.table.rows.empty()) {
      Horizon h;
      for (const auto& r : run.table.rows) {
        const double t = run.table.metric(r, "t_final");
        h.mean_s += t;
        h.reach_end += t >= base.sim.t_end * (1.0 - 1e-9) ? 1 : 0;
      }
      h.samples = static_cast<long>(run.table.rows.size());
      h.mean_s /= static_cast<double>(h.samples);
      g_horizon[which] = h;
    }
    if (which >= 4) {
      FloorSamples& f = g_floor[which];
      f = {base, run.table.set_keys, {}, c.threads};
      for (std::size_t r = 0; r < run.table.rows.size() && r < kFloorRuns; ++r) f.set.push_back(run.table.rows[r].set);
    }
    benchmark::DoNotOptimize(run.table.rows.data());
  }
  state.counters["samples_per_s"] = samples / wall;
  // What the same CPU work gives on `threads` uncontended cores.
  state.counters["uncontended_samples_per_s"] = samples / cpu * static_cast<double>(c.threads);
  state.counters["threads"] = static_cast<double>(c.threads);
  if (which >= 0) g_rate[which] = samples / wall;
}

void BM_SweepSampled(benchmark::State& state) {
  sweep_bench(state, "sampled", 400, 0);
}
void BM_SweepSampledReference(benchmark::State& state) {
  sweep_bench(state, "sampled", 100, 1);
}
void BM_SweepFixedStep(benchmark::State& state) {
  sweep_bench(state, "fixed-step", 400);
}

void BM_SweepMotorArm(benchmark::State& state) {
  sweep_bench(state, "sampled", 400, 2, {.ex = sim::Example::motor_arm, .sets = {}, .ranges = {}});
}
void BM_SweepChain3(benchmark::State& state) {
  sweep_bench(state, "sampled", 400, 3, {.ex = sim::Example::chain, .sets = {{"plant.n", "3"}}, .ranges = {}});
}
// The sweeps of whole runs (g_rate[4], g_rate[5]): a case, the box both start from, and the
// case as the summary names it.
const std::vector<std::string> kWholeRunBox = {"e1=-0.05:0.05", "e2=-0.1:0.1", "e3=-0.1:0.1", "init.dhat=off"};
const char* const kWholeRunCase[6] = {
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    "chain n = 3, control.sig_eps = 0.01 (a departure), e1 in ±0.05, e2 and e3 in ±0.1",
    "motor-arm, sim.Ts = 0.005, control.sig_eps = 0.01 (a departure), e1 in ±0.05, e2 and e3 in ±0.1"};

void BM_SweepChain3Full(benchmark::State& state) {
  sweep_bench(
      state, "sampled", 200, 4,
      {.ex = sim::Example::chain, .sets = {{"plant.n", "3"}, {"control.sig_eps", "0.01"}}, .ranges = kWholeRunBox});
}
void BM_SweepMotorArmFull(benchmark::State& state) {
  sweep_bench(state, "sampled", 100, 5,
              {.ex = sim::Example::motor_arm,
               .sets = {{"control.sig_eps", "0.01"}, {"sim.Ts", "0.005"}},
               .ranges = kWholeRunBox});
}

void BM_SweepOverhead(benchmark::State& state) {
  mc::Model m;
  m.set_keys = {"a", "b"};
  m.metric_names = {"margin_e1"};
  m.map = [](const std::vector<double>& c) { return c; };
  m.evaluate = [](const std::vector<double>& v) { return mc::SampleResult{{v[0] + v[1]}, "ok"}; };
  mc::SweepConfig c;
  c.n = 100000;
  c.threads = static_cast<int>(state.range(0));
  c.space.coords = {{"e1", -1, 1}, {"e2", -1, 1}};
  double samples = 0, wall = 0;
  for (auto _ : state) {
    const auto run = mc::run_sweep(c, m);
    samples += static_cast<double>(run.table.rows.size());
    wall += run.wall_s;
  }
  state.counters["samples_per_s"] = samples / wall;
}

/// The floor of a whole-run sweep (see the header): per run, the mean counts of right-hand sides,
/// law evaluations and sampling instants over its first samples, the cost of a right-hand side, a
/// full evaluation and an evaluation of the errors alone (medians over interleaved rounds at the
/// recorded states of those runs), and the CPU time they take.
struct Floor {
  long runs = 0;
  double rhs_per_run = 0, laws_per_run = 0, instants_per_run = 0;
  double rhs_us = 0, full_us = 0, errors_us = 0, cpu_ms = 0, cap = 0;
};
Floor floor_of(const FloorSamples& f) {
  Floor F;
  struct Point {
    double t;
    sim::ClosedLoopN::Y y;
  };
  std::vector<Point> pts;
  for (const auto& v : f.set) {
    const sim::Scenario s = mc::apply_overrides(f.base, f.keys, v);
    const sim::RunResultN r = sim::simulate_n(s, true);
    F.rhs_per_run += static_cast<double>(r.summary.rhs_evals);
    F.laws_per_run += static_cast<double>(r.summary.law_evals);
    const double t_end = r.summary.status == sim::RunStatus::ok ? r.summary.t_final : r.summary.fail_t;
    if (s.sim.monitor == sim::Monitor::sampled)
      F.instants_per_run += std::min(static_cast<double>(r.summary.law_evals), std::floor(t_end / s.sim.Ts));
    ++F.runs;
    const auto& tr = r.trajectory;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      Point p{tr.t[k], {}};
      for (std::size_t i = 0; i < tr.x.size(); ++i) p.y[i] = tr.x[i][k];
      p.y[tr.x.size()] = tr.dhat[k];          // the implementable FTDO's d_hat
      p.y[tr.x.size() + 1] = tr.x.back()[k];  // and z = x_n (sigma = 0)
      pts.push_back(p);
    }
  }
  if (F.runs == 0 || pts.empty()) return F;
  F.rhs_per_run /= static_cast<double>(F.runs);
  F.laws_per_run /= static_cast<double>(F.runs);
  F.instants_per_run /= static_cast<double>(F.runs);
  // The loop of the first sample (the samples differ in their initial state alone).
  const sim::Scenario s = mc::apply_overrides(f.base, f.keys, f.set.front());
  const sim::OrderNPlant truth = sim::true_plant_n(s);
  const sim::BacksteppingN law = sim::make_laws_n(s);
  const sim::Trigger trig{s.trigger, s.control.r};
  const sim::Observer obs{s.observer};
  sim::ClosedLoopN sys(sim::LoopModelN{truth, law, trig, obs, s.observer.form == sim::ObserverForm::implementable},
                       false, false);
  constexpr int kRounds = 5;
  std::vector<double> rhs, full, err;
  const auto n = static_cast<std::size_t>(truth.n);
  for (int k = 0; k < kRounds; ++k) {
    rhs.push_back(ftaudit::bench::wall_time<std::micro>([&] {
                    sim::ClosedLoopN::Y yd{};
                    for (const Point& p : pts) {
                      sys.rhs(p.t, p.y.data(), yd.data());
                      benchmark::DoNotOptimize(yd);
                    }
                  }) /
                  static_cast<double>(pts.size()));
    full.push_back(ftaudit::bench::wall_time<std::micro>([&] {
                     for (const Point& p : pts) benchmark::DoNotOptimize(law.eval(p.t, p.y.data(), p.y[n]));
                   }) /
                   static_cast<double>(pts.size()));
    err.push_back(ftaudit::bench::wall_time<std::micro>([&] {
                    for (const Point& p : pts) benchmark::DoNotOptimize(law.errors(p.t, p.y.data()));
                  }) /
                  static_cast<double>(pts.size()));
  }
  F.rhs_us = ftaudit::bench::median(rhs);
  F.full_us = ftaudit::bench::median(full);
  F.errors_us = ftaudit::bench::median(err);
  F.cpu_ms = (F.rhs_per_run * F.rhs_us + F.instants_per_run * F.full_us +
              (F.laws_per_run - F.instants_per_run) * F.errors_us) /
             1000.0;
  F.cap = static_cast<double>(f.threads) * 1000.0 / F.cpu_ms;
  return F;
}

}  // namespace

BENCHMARK(BM_SweepSampled)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepSampledReference)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepFixedStep)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepMotorArm)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepChain3)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepChain3Full)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepMotorArmFull)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SweepOverhead)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_rate[0] > 0.0 && g_rate[1] > 0.0)
    std::printf(
        "sweep numerical/sampled, 2 threads: %.0f samples/s with the sweep defaults (target 1000), "
        "%.0f with the reference solver, ratio %.1f\n",
        g_rate[0], g_rate[1], g_rate[0] / g_rate[1]);
  if (g_rate[0] > 0.0 && g_rate[2] > 0.0 && g_rate[3] > 0.0)
    std::printf(
        "sweep order 3, sampled, 2 threads: motor-arm %.0f, chain %.0f samples/s (target 500), ratio to the "
        "numerical example %.2f and %.2f (mean horizon %.3g s and %.3g s; %ld of %ld and %ld of %ld runs reach "
        "t_end)\n",
        g_rate[2], g_rate[3], g_rate[2] / g_rate[0], g_rate[3] / g_rate[0], g_horizon[2].mean_s, g_horizon[3].mean_s,
        g_horizon[2].reach_end, g_horizon[2].samples, g_horizon[3].reach_end, g_horizon[3].samples);
  for (int w : {4, 5})
    if (g_rate[w] > 0.0)
      std::printf(
          "sweep order 3, whole runs, sampled, 2 threads: %s: %.0f samples/s (target 500), mean horizon %.3g s, "
          "%ld of %ld runs reach t_end\n",
          kWholeRunCase[w], g_rate[w], g_horizon[w].mean_s, g_horizon[w].reach_end, g_horizon[w].samples);
  for (int w : {4, 5})
    if (g_rate[w] > 0.0 && !g_floor[w].set.empty()) {
      const Floor F = floor_of(g_floor[w]);
      std::printf(
          "floor of the whole-run sweep: %s: over %ld of its runs, %.0f right-hand sides at %.4f us and %.0f law "
          "evaluations per run, %.0f of them full at %.4f us (one per sampling instant) and the others of the errors "
          "alone at %.4f us, take %.3g ms of CPU per run: at most %.0f samples/s on %d threads (the sweep: %.0f, "
          "%.0f %% of it)\n",
          kWholeRunCase[w], F.runs, F.rhs_per_run, F.rhs_us, F.laws_per_run, F.instants_per_run, F.full_us, F.errors_us,
          F.cpu_ms, F.cap, g_floor[w].threads, g_rate[w], 100.0 * g_rate[w] / F.cap);
    }
  return 0;
}
