// Reading a sweep.json back (montecarlo/sweep_json.hpp): what ftaudit sweep writes reads back
// to its configuration; anything else is refused naming the field.
#include "montecarlo/sweep_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "src/core/error.hpp"

namespace ftaudit::montecarlo {
namespace {

using Json = nlohmann::json;

SweepConfig config() {
  SweepConfig c;
  c.n = 10;
  c.sampler = SamplerKind::lhs;
  c.seed = 7;
  c.shard.index = 1;
  c.shard.count = 3;
  c.space.coords = {{"e1", -0.5, 0.5}, {"dhat", -1.0, 2.0}};
  return c;
}

Json model() {
  return {
      {"example", "numerical"},      {"monitor", "continuous"}, {"settle_metric", "band_1pct_s"},
      {"sampling_period_s", "0.01"}, {"t_bound", "2.5"},        {"zeno", {{"window_s", "0.001"}, {"max_events", 200}}}};
}

/// The field sweep_config_of, summary_options_of and zeno_options_of refuse j with ("" if all accept).
std::string refused_field(const Json& j) {
  try {
    sweep_config_of(j, "D/sweep.json");
    summary_options_of(j, "D/sweep.json");
    zeno_options_of(j, "D/sweep.json");
  } catch (const InvalidParameter& e) {
    return e.field();
  }
  return "";
}

TEST(SweepJson, WhatSweepJsonWritesReadsBackToItsConfigurationAndOptions) {
  const Json j = sweep_json(config(), model());
  const SweepConfig c = sweep_config_of(j, "D/sweep.json");
  EXPECT_EQ(c.n, 10u);
  EXPECT_EQ(c.sampler, SamplerKind::lhs);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.shard.index, 1u);
  EXPECT_EQ(c.shard.count, 3u);
  ASSERT_EQ(c.space.coords.size(), 2u);
  EXPECT_EQ(c.space.coords[1].name, "dhat");
  EXPECT_EQ(c.space.coords[1].hi, 2.0);
  EXPECT_EQ(sweep_json(c, j.at("model")), j);
  const SummaryOptions o = summary_options_of(j, "D/sweep.json");
  EXPECT_TRUE(o.continuous_monitoring);
  EXPECT_EQ(o.settle_metric, "band_1pct_s");
  EXPECT_EQ(o.sampling_period_s, 0.01);
  ASSERT_TRUE(o.t_bound_s.has_value());
  EXPECT_EQ(*o.t_bound_s, 2.5);
  const ZenoOptions z = zeno_options_of(j, "D/sweep.json");
  EXPECT_EQ(z.window_s, 0.001);
  EXPECT_EQ(z.max_events, 200u);
  Json none = j;
  none["model"]["t_bound"] = nullptr;
  EXPECT_FALSE(summary_options_of(none, "D/sweep.json").t_bound_s.has_value());
  EXPECT_EQ(refused_field(j), "");
}

TEST(SweepJson, AFieldMissingOrOfAnotherTypeOrEditedIsRefusedNamingIt) {
  const Json good = sweep_json(config(), model());
  struct Case {
    const char* ptr;
    Json value;  // null: the field removed
    const char* named;
  };
  const Case cases[] = {
      {"/n", "10", "D/sweep.json/n"},
      {"/n", -10, "D/sweep.json/n"},
      {"/n", 10.5, "D/sweep.json/n"},
      {"/seed", nullptr, "D/sweep.json/seed"},
      {"/sampler", "halton", "D/sweep.json/sampler"},
      {"/shard", 3, "D/sweep.json/shard/index"},
      {"/shard/index", 3, "D/sweep.json/shard"},
      {"/shard/begin", 0, "D/sweep.json/shard/begin"},
      {"/shard/end", 100, "D/sweep.json/shard/end"},
      {"/space", Json::object(), "D/sweep.json/space"},
      {"/space/0/lo", -0.5, "D/sweep.json/space/0/lo"},
      {"/space/0/lo", "-0.5x", "D/sweep.json/space/0/lo"},
      {"/model", 7, "D/sweep.json/model"},
      {"/model/settle_metric", nullptr, "D/sweep.json/model/settle_metric"},
      {"/model/sampling_period_s", 0.01, "D/sweep.json/model/sampling_period_s"},
      {"/model/zeno/max_events", "200", "D/sweep.json/model/zeno/max_events"},
      {"/model/t_bound", 2.5, "D/sweep.json/model/t_bound"},
  };
  for (const Case& k : cases) {
    Json j = good;
    const Json::json_pointer p(k.ptr);
    if (k.value.is_null())
      j.at(p.parent_pointer()).erase(p.back());
    else
      j[p] = k.value;
    EXPECT_EQ(refused_field(j), k.named) << k.ptr << " = " << k.value.dump();
  }
  EXPECT_EQ(refused_field(Json::array()), "D/sweep.json");
}

}  // namespace
}  // namespace ftaudit::montecarlo
