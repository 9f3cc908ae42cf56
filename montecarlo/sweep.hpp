#pragma once
// The Monte Carlo sweep: n samples of a SampleSpace, each mapped to scenario
// overrides and evaluated by a thread-safe Model, in parallel, sharded, merged.
//
// Determinism contract: row i depends only on (sampler, seed, n, space, model,
// i). parallel_stream hands rows over in index order as they complete (a reorder
// window of O(threads) rows; memory does not grow with n), so samples.csv is byte-identical
// for any thread count; shard k of N covers indices [floor(k n / N),
// floor((k+1) n / N)), and merging the N shard directories (concatenating their
// rows in index order, then recomputing the summary from the rows, which
// round-trip exactly through %.17g) reproduces the single run byte for byte.
//
// Output directory DIR:
//   DIR/scenario.toml  the full base scenario (lossless), the replay base
//   DIR/samples.csv    index, set:<key>..., coord:<name>..., metrics..., status
//   DIR/sweep.json     the sweep's configuration (n, sampler, seed, shard, space, ...)
//   DIR/summary.json   checks and statistics (deterministic; no timing)
// Timing (samples_per_s, wall_s, threads) is printed on stdout and written to
// DIR/run.json, never into the deterministic files.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/pool.hpp"
#include "montecarlo/sampler.hpp"
#include "montecarlo/table.hpp"
#include "src/core/out_dir.hpp"

namespace ftaudit::montecarlo {

struct SampleResult {
  std::vector<double> metrics;  ///< one per Model::metric_names
  std::string status = "ok";
};

/// What a sweep samples and how a sample is evaluated. Both functions must be
/// thread-safe and pure (same input => same output bits).
struct Model {
  std::vector<std::string> set_keys;      ///< scenario keys a sample overrides
  std::vector<std::string> metric_names;  ///< per-sample metrics
  /// Sample coordinates (in SampleSpace order) -> values of set_keys.
  std::function<std::vector<double>(const std::vector<double>& coords)> map;
  /// Values of set_keys -> metrics.
  std::function<SampleResult(const std::vector<double>& set_values)> evaluate;
};

struct Shard {
  std::uint64_t index = 0;  ///< 0-based
  std::uint64_t count = 1;
  /// "i/N" with 0 <= i < N; throws InvalidParameter otherwise.
  static Shard parse(const std::string& text);
  std::uint64_t begin(std::uint64_t n) const;
  std::uint64_t end(std::uint64_t n) const;
};

struct SweepConfig {
  std::uint64_t n = 1000;
  SamplerKind sampler = SamplerKind::sobol;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = all cores
  Shard shard;
  SampleSpace space;
  /// Resume: evaluate only [max(shard begin, resume_from), shard end) (the rows before it
  /// exist already). Rows depend on their index only, so the union is the whole run.
  std::uint64_t resume_from = 0;
  /// Stop early (SIGINT/SIGTERM): no new sample starts once stop() is true; the rows are
  /// then a prefix of the slice and SweepRun::interrupted is set.
  std::function<bool()> stop;
};

struct SweepRun {
  SweepTable table;        ///< the header; the rows too unless run_sweep streamed them to a sink
  std::uint64_t rows = 0;  ///< rows evaluated by this run
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< process CPU time (all threads) during the sweep
  unsigned threads = 1;
  bool interrupted = false;  ///< stopped before the end of the slice (rows: a prefix)
  double samples_per_s() const;
  /// Samples per CPU-second: the rate one uncontended core would give.
  double samples_per_cpu_s() const;
};

/// Throws InvalidParameter on a bad configuration (n, threads, space, model); run_sweep calls
/// it too, the CLI before it takes the output directory.
void check_sweep_config(const SweepConfig& cfg, const Model& model);

/// Runs the shard's slice of the sweep. Throws InvalidParameter on bad config. With a sink the
/// rows go to it as they complete, in index order, and SweepRun::table holds only the header
/// (memory O(threads) rows); without one they are collected in SweepRun::table.rows.
SweepRun run_sweep(const SweepConfig& cfg, const Model& model, const ProgressFn& progress = {},
                   const RowSink& sink = {});

/// The sample at a given index (coords and overrides), without evaluating it.
SampleRecord make_sample(const SweepConfig& cfg, const Model& model, std::uint64_t index);

/// sweep.json content (deterministic).
nlohmann::json sweep_json(const SweepConfig& cfg, const nlohmann::json& extra);

/// Writes scenario.toml, samples.csv, sweep.json into dir (created if needed).
void write_sweep_dir(const std::string& dir, const SweepTable& table, const nlohmann::json& sweep,
                     const std::string& scenario_toml);

/// The same into DIR/sub of an owned output directory (digests go into its manifest).
void write_sweep_dir(OutDir& out, const std::string& sub, const SweepTable& table, const nlohmann::json& sweep,
                     const std::string& scenario_toml);

struct LoadedSweep {
  nlohmann::json sweep;
  SweepTable table;
  std::string scenario_toml;
};

}  // namespace ftaudit::montecarlo
