#include "montecarlo/sweep_json.hpp"

#include <nlohmann/json.hpp>

#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

namespace {

constexpr const char* kWritten = "a sweep.json written by ftaudit sweep";
using Json = nlohmann::json;

/// The field at ptr (a JSON pointer) as T, or a refusal naming where + ptr with what stands
/// there ("(absent)" if nothing) and the type ftaudit sweep writes.
template <class T>
T field(const Json& sweep, const std::string& ptr, const std::string& where) {
  const Json::json_pointer p(ptr);
  const bool present = sweep.is_object() && sweep.contains(p);
  static const Json kAbsent;
  const Json& v = present ? sweep.at(p) : kAbsent;
  bool ok = present;
  const char* want = "";
  if constexpr (std::is_same_v<T, std::string>) {
    ok = ok && v.is_string();
    want = "a string";
  } else if constexpr (std::is_same_v<T, const Json*>) {
    ok = ok && v.is_object();
    want = "an object";
  } else {
    ok = ok && (v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0));
    want = "an unsigned integer";
  }
  if (!ok)
    throw InvalidParameter(where + ptr, present ? v.dump() : "(absent)", std::string(want) + ", as in " + kWritten);
  if constexpr (std::is_same_v<T, const Json*>)
    return &v;
  else
    return v.get<T>();
}

/// A number that ftaudit sweep writes as a string (%.17g, inf, -inf).
double number(const Json& sweep, const std::string& ptr, const std::string& where) {
  return parse_number(field<std::string>(sweep, ptr, where), where + ptr);
}

}  // namespace

SweepConfig sweep_config_of(const Json& sweep, const std::string& where) {
  FTAUDIT_THROW_UNLESS(sweep.is_object(), where, sweep.dump().substr(0, 40), kWritten);
  field<const Json*>(sweep, "/model", where);
  SweepConfig c;
  c.n = field<std::uint64_t>(sweep, "/n", where);
  const std::string sampler = field<std::string>(sweep, "/sampler", where);
  try {
    c.sampler = parse_sampler(sampler);
  } catch (const InvalidParameter& e) {
    throw InvalidParameter(where + "/sampler", sampler, e.allowed());
  }
  c.seed = field<std::uint64_t>(sweep, "/seed", where);
  c.shard.index = field<std::uint64_t>(sweep, "/shard/index", where);
  c.shard.count = field<std::uint64_t>(sweep, "/shard/count", where);
  FTAUDIT_THROW_UNLESS(c.shard.count >= 1 && c.shard.index < c.shard.count, where + "/shard",
                       std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count),
                       "index/count with 0 <= index < count");
  static const Json kAbsent;
  const Json& space = sweep.contains("space") ? sweep.at("space") : kAbsent;
  FTAUDIT_THROW_UNLESS(space.is_array(), where + "/space", space.is_null() ? "(absent)" : space.dump().substr(0, 40),
                       std::string("an array, as in ") + kWritten);
  for (std::size_t k = 0; k < space.size(); ++k) {
    const std::string at = "/space/" + std::to_string(k);
    c.space.coords.push_back({field<std::string>(sweep, at + "/name", where), number(sweep, at + "/lo", where),
                              number(sweep, at + "/hi", where)});
  }
  const Json again = sweep_json(c, sweep.at("model"));
  if (again != sweep) {
    // Name the first field the reading does not reproduce, with the value it would have.
    const Json patch = Json::diff(sweep, again);
    const std::string ptr = patch.empty() ? "" : patch[0].value("path", std::string());
    const Json::json_pointer jp(ptr);
    throw InvalidParameter(where + ptr, sweep.contains(jp) ? sweep.at(jp).dump() : "(absent)",
                           std::string(again.contains(jp) ? again.at(jp).dump() : "(absent)") +
                               ", what the rest of it gives, as in " + kWritten);
  }
  return c;
}

SweepJsonFile read_sweep_json(const std::string& path) {
  SweepJsonFile f;
  try {
    f.json = Json::parse(read_text_file(path));
  } catch (const Json::exception& e) {
    throw InvalidParameter(path, e.what(), kWritten);
  }
  f.config = sweep_config_of(f.json, path);
  return f;
}

SummaryOptions summary_options_of(const Json& sweep, const std::string& where) {
  SummaryOptions o;
  o.settle_metric = field<std::string>(sweep, "/model/settle_metric", where);
  o.continuous_monitoring = field<std::string>(sweep, "/model/monitor", where) == "continuous";
  o.sampling_period_s = number(sweep, "/model/sampling_period_s", where);
  const Json::json_pointer tb("/model/t_bound");
  if (!sweep.contains(tb) || !sweep.at(tb).is_null()) o.t_bound_s = number(sweep, "/model/t_bound", where);
  return o;
}

ZenoOptions zeno_options_of(const Json& sweep, const std::string& where) {
  ZenoOptions z;
  z.window_s = number(sweep, "/model/zeno/window_s", where);
  z.max_events = field<std::uint64_t>(sweep, "/model/zeno/max_events", where);
  return z;
}

}  // namespace ftaudit::montecarlo
