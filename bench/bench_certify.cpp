// Same-run benchmark of `ftaudit certify` (lemmas/reach): the certified loop of the numerical
// example and of the robot arm, each from its paper's initial state, over 0.2 s (the defaults:
// order 12, 16 plant and 1000 FTDO steps per period; and the cheaper settings of the tests)
// against `simulate` of the same example and horizon (sampled monitoring, aetm, the default
// solver settings), interleaved over 5 rounds; the figures are the medians and each ratio the
// median of the rounds' certify / simulate. Not a test: build/bench/bench_certify.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <functional>
#include <vector>

#include "bench/same_run.hpp"
#include "lemmas/reach/certify_loop.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/simulate.hpp"

namespace reach = ftaudit::lemmas::reach;
namespace sim = ftaudit::sim;

namespace {

/// One example's rows: simulate, certify at the defaults, certify at the cheaper settings, in
/// interleaved rounds; prints the medians and the medians of the rounds' ratios.
void bench_example(sim::Example example, double horizon) {
  sim::Scenario s = sim::default_scenario(example);
  s.sim.monitor = sim::Monitor::sampled;
  s.sim.t_end = horizon;
  reach::CertifyOptions o;  // the defaults
  o.t_end = horizon;
  reach::CertifyOptions q = o;  // the report's quick profile and the tests: cheaper, wider
  q.order = 10;
  q.substeps = 8;
  q.observer_substeps = 100;
  const std::function<void()> run_sim = [&] { benchmark::DoNotOptimize(sim::simulate(s).summary.events); };
  const std::function<void()> run_cert = [&] {
    benchmark::DoNotOptimize(reach::certify_example(example, o).events.size());
  };
  const std::function<void()> run_quick = [&] {
    benchmark::DoNotOptimize(reach::certify_example(example, q).events.size());
  };
  constexpr int kRounds = 5;
  std::vector<double> ts, tc, tq, rc, rq;
  run_sim();  // warm-up
  for (int k = 0; k < kRounds; ++k) {
    ts.push_back(ftaudit::bench::wall_time<std::milli>(run_sim));
    tc.push_back(ftaudit::bench::wall_time<std::milli>(run_cert));
    tq.push_back(ftaudit::bench::wall_time<std::milli>(run_quick));
    rc.push_back(tc.back() / ts.back());
    rq.push_back(tq.back() / ts.back());
  }
  using ftaudit::bench::median;
  std::printf(
      "%s, aetm, sampled, %.1f s horizon, medians over %d interleaved rounds (ms) and ratio to simulate "
      "(median of the rounds' ratios):\n  simulate %.3f | certify (order %d, %d plant and %d FTDO steps per "
      "period) %.1f (x%.0f) | certify (order %d, %d and %d steps) %.1f (x%.0f)\n",
      sim::to_string(example).c_str(), horizon, kRounds, median(ts), o.order, o.substeps, o.observer_substeps,
      median(tc), median(rc), q.order, q.substeps, q.observer_substeps, median(tq), median(rq));
}

}  // namespace

int main() {
  constexpr double kHorizon = 0.2;
  bench_example(sim::Example::numerical, kHorizon);
  bench_example(sim::Example::robot_arm, kHorizon);
  return 0;
}
