// One 20-s run of each paper example in each monitoring mode (Google Benchmark):
// median wall time, RHS and root-function evaluations, steps, restarts; plus the
// in-run naive baseline (CVODE BDF with dense Newton, memory rebuilt at each event)
// and the ratio naive / optimised for the numerical example under continuous
// monitoring at rtol 1e-8 (the target: <= 2 ms median).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "src/sim/simulate.hpp"

namespace {
using namespace ftaudit::sim;

Scenario make(Example ex, Monitor m, TriggerMode tr) {
  Scenario s = default_scenario(ex);
  s.sim.monitor = m;
  s.trigger.mode = tr;
  return s;
}

void run_case(benchmark::State& st, Scenario s, bool naive, bool record) {
  RunOptions o;
  o.record_trajectory = record;
  o.record_events = record;
  o.naive_baseline = naive;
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

void register_all() {
  const std::pair<const char*, Example> exs[] = {{"numerical", Example::numerical}, {"robot_arm", Example::robot_arm}};
  const std::pair<const char*, Monitor> mons[] = {
      {"continuous", Monitor::continuous}, {"sampled", Monitor::sampled}, {"fixed_step", Monitor::fixed_step}};
  for (auto [en, ex] : exs)
    for (auto [mn, m] : mons) {
      const std::string name = std::string("simulate/") + en + "/" + mn + "/aetm";
      benchmark::RegisterBenchmark(name.c_str(), run_case, make(ex, m, TriggerMode::aetm), false, false)
          ->Unit(benchmark::kMillisecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
    }
  benchmark::RegisterBenchmark("naive_bdf_full_reinit/numerical/continuous/aetm", run_case,
                               make(Example::numerical, Monitor::continuous, TriggerMode::aetm), true, false)
      ->Unit(benchmark::kMillisecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
}

double median_ms(const Scenario& s, bool naive, int reps) {
  RunOptions o;
  o.record_trajectory = o.record_events = false;
  o.naive_baseline = naive;
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const auto a = std::chrono::steady_clock::now();
    RunResult r = simulate(s, o);
    benchmark::DoNotOptimize(r.summary.events);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const Scenario s = make(Example::numerical, Monitor::continuous, TriggerMode::aetm);
  const double fast = median_ms(s, false, 21), naive = median_ms(s, true, 11);
  std::printf("numerical/continuous/aetm rtol %g: median %.3f ms (target 2 ms), naive BDF+full re-init %.3f ms, ratio %.1f\n",
              s.sim.rtol, fast, naive, naive / fast);
  Scenario ss = make(Example::numerical, Monitor::sampled, TriggerMode::aetm);
  std::printf("numerical/sampled/aetm (recording off): median %.3f ms (Monte Carlo budget ~1.5 ms)\n",
              median_ms(ss, false, 21));
  return 0;
}
