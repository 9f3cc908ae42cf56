#include "montecarlo/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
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

LoadedSweep load_sweep_dir(const std::string& dir, const RowCheck& check) {
  verify_manifest(dir, {"sweep.json", "samples.csv", "scenario.toml"});
  LoadedSweep s;
  try {
    s.sweep = nlohmann::json::parse(read_text_file(dir + "/sweep.json"));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidParameter(dir + "/sweep.json", e.what(), "a sweep.json written by ftaudit sweep");
  }
  std::istringstream csv(read_text_file(dir + "/samples.csv"));
  s.table = read_csv(csv, dir + "/samples.csv", check);
  s.scenario_toml = read_text_file(dir + "/scenario.toml");
  return s;
}

LoadedSweep merge_sweeps(const std::vector<std::string>& dirs, const RowCheck& check) {
  FTAUDIT_THROW_UNLESS(!dirs.empty(), "merge.inputs", 0, ">= 1 shard directory");
  std::vector<LoadedSweep> parts;
  for (const auto& d : dirs) parts.push_back(load_sweep_dir(d, check));
  auto strip = [](nlohmann::json j) {
    j.erase("shard");
    return j;
  };
  const auto ref = strip(parts[0].sweep);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto here = strip(parts[k].sweep);
    if (here != ref) {
      // Name the first field that differs, with both values (e.g. seed = 12, not 11).
      const auto patch = nlohmann::json::diff(ref, here);
      std::string field = "sweep.json", value = "differs", want;
      if (!patch.empty()) {
        const std::string ptr = patch[0].value("path", std::string());
        field = "sweep.json" + ptr;
        const nlohmann::json::json_pointer jp(ptr);
        value = here.contains(jp) ? here.at(jp).dump() : "(absent)";
        want = ref.contains(jp) ? ref.at(jp).dump() : "(absent)";
      }
      throw InvalidParameter(
          dirs[k] + ": " + field, value,
          "the same sweep as " + dirs[0] + " apart from the shard" + (want.empty() ? "" : " (there " + want + ")"));
    }
    FTAUDIT_THROW_UNLESS(parts[k].scenario_toml == parts[0].scenario_toml, dirs[k] + "/scenario.toml", "differs",
                         "the same scenario as " + dirs[0]);
    const auto& t = parts[k].table;
    FTAUDIT_THROW_UNLESS(t.set_keys == parts[0].table.set_keys && t.coord_names == parts[0].table.coord_names &&
                             t.metric_names == parts[0].table.metric_names,
                         dirs[k] + "/samples.csv", "header differs", "the same columns as " + dirs[0]);
    const auto b = parts[k].sweep.at("shard").at("begin").get<std::uint64_t>();
    const auto e = parts[k].sweep.at("shard").at("end").get<std::uint64_t>();
    FTAUDIT_THROW_UNLESS(
        t.rows.size() == e - b && (t.rows.empty() || (t.rows.front().index == b && t.rows.back().index == e - 1)),
        dirs[k] + "/samples.csv", std::to_string(t.rows.size()) + " rows",
        "exactly the shard's indices [" + std::to_string(b) + ", " + std::to_string(e) + ")");
  }
  std::sort(parts.begin(), parts.end(), [](const LoadedSweep& a, const LoadedSweep& b) {
    return a.sweep.at("shard").at("begin").get<std::uint64_t>() < b.sweep.at("shard").at("begin").get<std::uint64_t>();
  });
  const auto n = ref.at("n").get<std::uint64_t>();
  LoadedSweep out;
  out.scenario_toml = parts[0].scenario_toml;
  out.table = parts[0].table;
  out.table.rows.clear();
  std::uint64_t expect = 0;
  for (auto& p : parts) {
    const auto b = p.sweep.at("shard").at("begin").get<std::uint64_t>();
    FTAUDIT_THROW_UNLESS(b == expect, "merge.shards", "gap or overlap at index " + std::to_string(b),
                         "shards tiling [0, n) exactly, next expected " + std::to_string(expect));
    expect = p.sweep.at("shard").at("end").get<std::uint64_t>();
    for (auto& r : p.table.rows) out.table.rows.push_back(std::move(r));
  }
  FTAUDIT_THROW_UNLESS(expect == n, "merge.shards", "cover [0, " + std::to_string(expect) + ")",
                       "shards covering [0, " + std::to_string(n) + ")");
  out.sweep = ref;
  out.sweep["shard"] = {{"index", 0}, {"count", 1}, {"begin", 0}, {"end", n}};
  // Keep key order identical to sweep_json (nlohmann::json sorts keys anyway).
  return out;
}

}  // namespace ftaudit::montecarlo
