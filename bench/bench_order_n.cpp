// The closed loop of order n (src/sim/simulate_n.hpp, src/control/backstepping_n.hpp), Google
// Benchmark, and a same-run summary:
//   BM_LawsN/n        one evaluation of the laws alpha_1..alpha_{n-1}, u_bar with exact alpha_i'
//                     (Taylor jets) at a state inside the barriers, chain of order n = 2..6
//   BM_Chain2Sampled  simulate_n, chain of order 2 (= the numerical example), sampled, 20 s
//   BM_Num2Sampled    simulate(), the numerical example with its closed-form n = 2 laws, sampled,
//                     20 s
// both on the same event loop and plant solver (CVODE, the reference solver).
// The summary prints the cost of the laws per order relative to n = 2 and the order-n loop's
// time against the n = 2 loop's on the same system (medians of interleaved rounds). Runs of
// order >= 3 stop at their barrier within the initial transient (docs/reconstruction.md), so a
// whole run's time says nothing for them: their cost is the laws' cost per sample.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "bench/same_run.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/simulate.hpp"
#include "src/sim/simulate_n.hpp"

namespace {
using namespace ftaudit::sim;

Scenario chain(int n) {
  Scenario s = default_scenario(Example::chain);
  set_value(s, "plant.n", std::to_string(n));
  set_value(s, "sim.monitor", "sampled");
  return s;
}

/// The state at which the laws are timed: x_1 = x_d(0) + 0.1 and x_i = alpha_{i-1} + 0.1.
struct LawCase {
  BacksteppingN law;
  std::array<double, BacksteppingN::kMaxN> x{};
};
LawCase law_case(int n) {
  Scenario s = chain(n);
  LawCase c{make_laws_n(s), {}};
  c.x[0] = 0.1;
  for (int i = 2; i <= n; ++i) c.x[static_cast<std::size_t>(i - 1)] = c.law.alpha(i - 1, 0.0, c.x.data()) + 0.1;
  return c;
}

void BM_LawsN(benchmark::State& st) {
  const LawCase c = law_case(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(c.law.eval(0.0, c.x.data(), 0.0).ubar);
}
void BM_Chain2Sampled(benchmark::State& st) {
  const Scenario s = chain(2);
  for (auto _ : st) benchmark::DoNotOptimize(simulate_n(s, false).summary.events);
}
void BM_Num2Sampled(benchmark::State& st) {
  Scenario s = default_scenario(Example::numerical);
  set_value(s, "sim.monitor", "sampled");
  RunOptions o;
  o.record_trajectory = false;
  for (auto _ : st) benchmark::DoNotOptimize(simulate(s, o).summary.events);
}

double us_of(const std::function<void()>& f, int reps) {
  return ftaudit::bench::wall_time<std::micro>(f, reps);
}
using ftaudit::bench::median;
}  // namespace

BENCHMARK(BM_LawsN)->DenseRange(2, 6);
BENCHMARK(BM_Chain2Sampled)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Num2Sampled)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  constexpr int kRounds = 9;
  std::vector<LawCase> cases;
  for (int n = 2; n <= 6; ++n) cases.push_back(law_case(n));
  const Scenario c2 = chain(2);
  Scenario num = default_scenario(Example::numerical);
  set_value(num, "sim.monitor", "sampled");
  RunOptions o;
  o.record_trajectory = false;
  std::vector<std::vector<double>> laws(cases.size());
  std::vector<double> ratio_loop;
  std::vector<double> loop_n, loop_2;
  for (int k = 0; k < kRounds; ++k) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      laws[i].push_back(us_of([&] { benchmark::DoNotOptimize(cases[i].law.eval(0.0, cases[i].x.data(), 0.0)); }, 2000));
    const double a = us_of([&] { benchmark::DoNotOptimize(simulate_n(c2, false).summary.events); }, 1);
    const double b = us_of([&] { benchmark::DoNotOptimize(simulate(num, o).summary.events); }, 1);
    loop_n.push_back(a / 1000.0);
    loop_2.push_back(b / 1000.0);
    ratio_loop.push_back(a / b);
  }
  std::printf("order-n laws, median over %d interleaved rounds (us per evaluation, ratio to n = 2):", kRounds);
  std::vector<double> r;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<double> q;
    for (int k = 0; k < kRounds; ++k)
      q.push_back(laws[i][static_cast<std::size_t>(k)] / laws[0][static_cast<std::size_t>(k)]);
    std::printf(" n=%zu %.2f (x%.1f)", i + 2, median(laws[i]), median(q));
  }
  std::printf(
      "\nsampled 20 s, numerical system: order-n loop (chain, n = 2) %.2f ms | n = 2 loop %.2f ms | ratio %.2f\n",
      median(loop_n), median(loop_2), median(ratio_loop));
  return 0;
}
