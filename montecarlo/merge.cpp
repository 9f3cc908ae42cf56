#include "montecarlo/merge.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "montecarlo/sweep_json.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"

namespace ftaudit::montecarlo {

namespace {

/// One shard as plan_merge sees it: its files' contents apart from the rows, and what the
/// rows were (how many, first and last index).
struct ShardInfo {
  std::string dir;
  nlohmann::json sweep;
  std::string scenario_toml;
  SweepTable header;
  std::uint64_t rows = 0, first = 0, last = 0;
};

std::uint64_t shard_field(const nlohmann::json& sweep, const char* key) {
  return sweep.at("shard").at(key).get<std::uint64_t>();
}

/// Streams dir/samples.csv into sink; returns its columns.
SweepTable stream_rows_of(const std::string& dir, const RowCheck& check, const RowSink& sink) {
  const std::string path = dir + "/samples.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidParameter("file", path, "a readable file");
  return stream_csv(in, path, check, sink);
}

ShardInfo read_shard(const std::string& dir, const RowCheck& check) {
  verify_manifest(dir, {"sweep.json", "samples.csv", "scenario.toml"});
  ShardInfo s;
  s.dir = dir;
  // Its fields as ftaudit sweep writes them (a shard without a manifest gets no digest check).
  s.sweep = read_sweep_json(dir + "/sweep.json").json;
  s.header = stream_rows_of(dir, check, [&s](SampleRecord&& r) {
    if (s.rows == 0) s.first = r.index;
    s.last = r.index;
    ++s.rows;
  });
  s.scenario_toml = read_text_file(dir + "/scenario.toml");
  return s;
}

nlohmann::json without_shard(nlohmann::json j) {
  j.erase("shard");
  return j;
}

}  // namespace

MergePlan plan_merge(const std::vector<std::string>& dirs, const RowCheck& check) {
  FTAUDIT_THROW_UNLESS(!dirs.empty(), "merge.inputs", 0, ">= 1 shard directory");
  std::vector<ShardInfo> parts;
  for (const auto& d : dirs) parts.push_back(read_shard(d, check));
  const auto ref = without_shard(parts[0].sweep);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto here = without_shard(parts[k].sweep);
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
    const auto& h = parts[k].header;
    FTAUDIT_THROW_UNLESS(h.set_keys == parts[0].header.set_keys && h.coord_names == parts[0].header.coord_names &&
                             h.metric_names == parts[0].header.metric_names,
                         dirs[k] + "/samples.csv", "header differs", "the same columns as " + dirs[0]);
    const auto b = shard_field(parts[k].sweep, "begin"), e = shard_field(parts[k].sweep, "end");
    const auto& p = parts[k];
    FTAUDIT_THROW_UNLESS(p.rows == e - b && (p.rows == 0 || (p.first == b && p.last == e - 1)),
                         dirs[k] + "/samples.csv", std::to_string(p.rows) + " rows",
                         "exactly the shard's indices [" + std::to_string(b) + ", " + std::to_string(e) + ")");
  }
  std::sort(parts.begin(), parts.end(), [](const ShardInfo& a, const ShardInfo& b) {
    return shard_field(a.sweep, "begin") < shard_field(b.sweep, "begin");
  });
  const auto n = ref.at("n").get<std::uint64_t>();
  MergePlan plan;
  std::uint64_t expect = 0;
  for (const auto& p : parts) {
    const auto b = shard_field(p.sweep, "begin");
    FTAUDIT_THROW_UNLESS(b == expect, "merge.shards", "gap or overlap at index " + std::to_string(b),
                         "shards tiling [0, n) exactly, next expected " + std::to_string(expect));
    expect = shard_field(p.sweep, "end");
    plan.dirs.push_back(p.dir);
  }
  FTAUDIT_THROW_UNLESS(expect == n, "merge.shards", "cover [0, " + std::to_string(expect) + ")",
                       "shards covering [0, " + std::to_string(n) + ")");
  plan.scenario_toml = parts[0].scenario_toml;
  plan.header = parts[0].header;
  plan.rows = n;
  plan.sweep = ref;
  plan.sweep["shard"] = {{"index", 0}, {"count", 1}, {"begin", 0}, {"end", n}};
  return plan;
}

void stream_merge(const MergePlan& plan, const RowCheck& check, const RowSink& sink) {
  std::uint64_t expect = 0;
  for (const auto& d : plan.dirs)
    stream_rows_of(d, check, [&](SampleRecord&& r) {
      FTAUDIT_THROW_UNLESS(r.index == expect, d + "/samples.csv index", r.index,
                           "the next index " + std::to_string(expect) + " (the shard changed during the merge)");
      ++expect;
      sink(std::move(r));
    });
  FTAUDIT_THROW_UNLESS(expect == plan.rows, "merge.rows", expect,
                       std::to_string(plan.rows) + " (a shard changed during the merge)");
}

LoadedSweep merge_sweeps(const std::vector<std::string>& dirs, const RowCheck& check) {
  const MergePlan plan = plan_merge(dirs, check);
  LoadedSweep out;
  out.sweep = plan.sweep;
  out.scenario_toml = plan.scenario_toml;
  out.table = plan.header;
  stream_merge(plan, check, [&out](SampleRecord&& r) { out.table.rows.push_back(std::move(r)); });
  return out;
}

}  // namespace ftaudit::montecarlo
