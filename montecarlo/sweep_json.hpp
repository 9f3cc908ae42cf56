#pragma once
// Reading a sweep.json back (merge, sweep --resume): the SweepConfig it describes and the
// options its model names for the summary and the Zeno check.
//
// A sweep.json is accepted only as ftaudit sweep writes it: every field that sweep_json()
// writes, of the type it writes, and sweep_json(config, model) reproduces the text's JSON
// exactly (so the shard's begin and end are those of its index, count and n). Anything else, a
// field missing or of another type, a shard outside [0, n), a value edited by hand, is refused
// as InvalidParameter(where, what was found, "a sweep.json written by ftaudit sweep"): exit 2,
// before any output is written, never an internal error. A shard directory without a manifest
// (whose digests would have caught an edit) gets the same checks.
#include <nlohmann/json.hpp>
#include <string>

#include "montecarlo/checks.hpp"
#include "montecarlo/sweep.hpp"
#include "montecarlo/zeno.hpp"

namespace ftaudit::montecarlo {

/// n, sampler, seed, shard (index, count) and space of a sweep.json; threads and resume_from
/// keep their defaults.
SweepConfig sweep_config_of(const nlohmann::json& sweep, const std::string& where);
/// A sweep.json file: its JSON and its configuration (sweep_config_of); text that is not JSON
/// is refused naming path.
struct SweepJsonFile {
  nlohmann::json json;
  SweepConfig config;
};
SweepJsonFile read_sweep_json(const std::string& path);
/// The summary options of its model: settle_metric, monitor, sampling_period_s, t_bound
/// (replay_dir and the spill settings are the caller's).
SummaryOptions summary_options_of(const nlohmann::json& sweep, const std::string& where);
/// The Zeno check's window and event count of its model (model.zeno).
ZenoOptions zeno_options_of(const nlohmann::json& sweep, const std::string& where);

}  // namespace ftaudit::montecarlo
