#include "montecarlo/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

Shard Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t p1 = 0, p2 = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    s.index = std::stoull(a, &p1);
    s.count = std::stoull(b, &p2);
    if (p1 != a.size() || p2 != b.size() || a.empty() || b.empty() || a[0] == '-' || b[0] == '-')
      throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InvalidParameter("shard", text, "i/N with integers 0 <= i < N");
  }
  FTAUDIT_THROW_UNLESS(s.count >= 1 && s.count <= 1000000 && s.index < s.count, "shard", text,
                       "i/N with 0 <= i < N <= 1000000");
  return s;
}

std::uint64_t Shard::begin(std::uint64_t n) const {
  return n * index / count;  // n <= 1e9 and count <= 1e6: no overflow
}
std::uint64_t Shard::end(std::uint64_t n) const {
  return n * (index + 1) / count;
}

double SweepRun::samples_per_s() const {
  return wall_s > 0 ? static_cast<double>(rows) / wall_s : 0.0;
}
double SweepRun::samples_per_cpu_s() const {
  return cpu_s > 0 ? static_cast<double>(rows) / cpu_s : 0.0;
}

void check_sweep_config(const SweepConfig& cfg, const Model& model) {
  FTAUDIT_THROW_UNLESS(cfg.n >= 1 && cfg.n <= 1000000000ULL, "n", cfg.n, "1..1e9");
  FTAUDIT_THROW_UNLESS(cfg.threads >= 0 && cfg.threads <= 1024, "threads", cfg.threads, "0 (all cores)..1024");
  FTAUDIT_THROW_UNLESS(cfg.space.dimension() >= 1, "space", cfg.space.dimension(), ">= 1 coordinate");
  cfg.space.validate();
  FTAUDIT_THROW_UNLESS(model.map && model.evaluate, "model", "empty", "map and evaluate");
}

SampleRecord make_sample(const SweepConfig& cfg, const Model& model, std::uint64_t index) {
  const Sampler sampler(cfg.sampler, cfg.space.dimension(), cfg.n, cfg.seed);
  SampleRecord r;
  r.index = index;
  r.coords = sampler.point(cfg.space, index);
  r.set = model.map(r.coords);
  return r;
}

SweepRun run_sweep(const SweepConfig& cfg, const Model& model, const ProgressFn& progress, const RowSink& sink) {
  check_sweep_config(cfg, model);
  const Sampler sampler(cfg.sampler, cfg.space.dimension(), cfg.n, cfg.seed);
  SweepRun run;
  run.threads = resolve_threads(cfg.threads);
  run.table.set_keys = model.set_keys;
  run.table.metric_names = model.metric_names;
  for (const auto& c : cfg.space.coords) run.table.coord_names.push_back(c.name);
  const std::uint64_t e = cfg.shard.end(cfg.n);
  const std::uint64_t b = std::min(e, std::max(cfg.shard.begin(cfg.n), cfg.resume_from));
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  std::function<SampleRecord(std::uint64_t)> f = [&](std::uint64_t i) {
    SampleRecord r;
    r.index = i;
    r.coords = sampler.point(cfg.space, i);
    r.set = model.map(r.coords);
    SampleResult res = model.evaluate(r.set);
    if (res.metrics.size() != model.metric_names.size())
      throw CommandFailed("model returned " + std::to_string(res.metrics.size()) + " metrics, expected " +
                          std::to_string(model.metric_names.size()));
    r.metrics = std::move(res.metrics);
    r.status = std::move(res.status);
    return r;
  };
  const std::function<void(SampleRecord &&)> to = [&](SampleRecord&& r) {
    ++run.rows;
    if (sink)
      sink(std::move(r));
    else
      run.table.rows.push_back(std::move(r));
  };
  const std::uint64_t k = parallel_stream<SampleRecord>(b, e, run.threads, f, to, progress, cfg.stop);
  run.interrupted = k < e;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return run;
}

nlohmann::json sweep_json(const SweepConfig& cfg, const nlohmann::json& extra) {
  nlohmann::json j;
  j["n"] = cfg.n;
  j["sampler"] = to_string(cfg.sampler);
  j["seed"] = cfg.seed;
  j["shard"] = {{"index", cfg.shard.index},
                {"count", cfg.shard.count},
                {"begin", cfg.shard.begin(cfg.n)},
                {"end", cfg.shard.end(cfg.n)}};
  nlohmann::json sp = nlohmann::json::array();
  for (const auto& c : cfg.space.coords)
    sp.push_back({{"name", c.name}, {"lo", format_number(c.lo)}, {"hi", format_number(c.hi)}});
  j["space"] = sp;
  j["model"] = extra;
  return j;
}

void write_sweep_dir(const std::string& dir, const SweepTable& table, const nlohmann::json& sweep,
                     const std::string& scenario_toml) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  write_csv(csv, table);
  write_text_file(dir + "/samples.csv", csv.str());
  write_text_file(dir + "/scenario.toml", scenario_toml);
  write_text_file(dir + "/sweep.json", sweep.dump(2) + "\n");
}

void write_sweep_dir(OutDir& out, const std::string& sub, const SweepTable& table, const nlohmann::json& sweep,
                     const std::string& scenario_toml) {
  const std::string p = sub.empty() ? "" : sub + "/";
  std::ostringstream csv;
  write_csv(csv, table);
  out.write(p + "samples.csv", csv.str());
  out.write(p + "scenario.toml", scenario_toml);
  out.write(p + "sweep.json", sweep.dump(2) + "\n");
}

}  // namespace ftaudit::montecarlo
