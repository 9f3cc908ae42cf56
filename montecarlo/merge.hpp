#pragma once
// `ftaudit merge`: shard directories (`sweep --shard i/N`) into the single-run result, in
// memory bounded independently of the number of rows.
//
// plan_merge checks everything before any output exists: each shard's manifest digests, that
// the shards come from the same sweep (sweep.json equal apart from the shard, the same
// scenario.toml and columns), that each shard's rows pass the row check and carry exactly the
// shard's indices [begin, end), and that the shards tile [0, n). It reads the rows once to do
// so and keeps none. stream_merge then reads them again, in index order, into a sink (the
// merged samples.csv and the summary's accumulator), checking each row again, so a shard that
// changed between the two passes is refused as well.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/sweep.hpp"
#include "montecarlo/table.hpp"

namespace ftaudit::montecarlo {

struct MergePlan {
  nlohmann::json sweep;           ///< the merged sweep.json (shard 0 of 1, [0, n))
  std::string scenario_toml;      ///< the shards' common scenario
  SweepTable header;              ///< the shards' common columns (rows empty)
  std::vector<std::string> dirs;  ///< the shard directories in index order
  std::uint64_t rows = 0;         ///< n
};

/// Checks the shards (any order; see above); InvalidParameter naming the shard, file and field.
MergePlan plan_merge(const std::vector<std::string>& dirs, const RowCheck& check = {});
/// The rows of a plan's shards in index order into sink.
void stream_merge(const MergePlan& plan, const RowCheck& check, const RowSink& sink);

/// plan_merge + stream_merge into one table (for callers that want the rows in memory).
LoadedSweep merge_sweeps(const std::vector<std::string>& dirs, const RowCheck& check = {});

}  // namespace ftaudit::montecarlo
