// Benchmarks of lemmas/: the proofs of Lemmas 2-5 (issue budget: all four
// together <= 10 s on this machine), their mutated twins, and the unit costs of
// the interval core (MPFR-backed enclosures, directed-rounding arithmetic).
// Counters: boxes = boxes examined by the prover per run.
#include <benchmark/benchmark.h>

#include <string>

#include "lemmas/interval/interval.hpp"
#include "lemmas/proofs/catalogue.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace pf = ftaudit::lemmas::proofs;

namespace {

void run_ids(benchmark::State& state, bool twins, const std::string& only) {
  const std::vector<pf::EntrySpec> all = pf::catalogue();
  std::size_t boxes = 0;
  for (auto _ : state) {
    boxes = 0;
    for (const pf::EntrySpec& s : all) {
      if (twins != !s.twin_of.empty()) continue;
      if (!only.empty() && s.id != only) continue;
      const pf::EntryResult r = pf::run_entry(s, {});
      if (r.status != s.expected) state.SkipWithError(("unexpected status: " + s.id).c_str());
      boxes += r.boxes;
    }
  }
  state.counters["boxes"] = static_cast<double>(boxes);
}

void BM_Lemma(benchmark::State& state, const char* id) {
  run_ids(state, false, id);
}
void BM_AllFourLemmas(benchmark::State& state) {
  run_ids(state, false, "");
}
void BM_AllTwins(benchmark::State& state) {
  run_ids(state, true, "");
}
void BM_Lemma5SharpConstant(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(pf::catalogue());
}

void BM_ExpPoint(benchmark::State& state) {
  double x = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ia::exp(ia::Interval(x)));
    x += 1e-9;
  }
}
void BM_TanhInterval(benchmark::State& state) {
  double x = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ia::tanh(ia::Interval(x, x + 1e-3)));
    x += 1e-9;
  }
}
void BM_PowBox(benchmark::State& state) {
  double x = 0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ia::pow(ia::Interval(x, x + 0.1), ia::Interval(1.5, 2.5)));
    x += 1e-9;
  }
}
void BM_DirectedArithmetic(benchmark::State& state) {
  ia::Interval a(0.1, 0.2), b(3.0);
  for (auto _ : state) {
    a = a * a + a / b;
    a = ia::Interval(0.1, 0.2) + a * ia::Interval(1e-3);
    benchmark::DoNotOptimize(a);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_Lemma, lemma2, "lemma2")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lemma, lemma3, "lemma3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lemma, lemma4, "lemma4")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lemma, lemma5, "lemma5")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllFourLemmas)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllTwins)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lemma5SharpConstant)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ExpPoint);
BENCHMARK(BM_TanhInterval);
BENCHMARK(BM_PowBox);
BENCHMARK(BM_DirectedArithmetic);

BENCHMARK_MAIN();
