#pragma once
// One row of a record's field table: the name a field is written under (JSON key, CSV
// column), its unit, what it means and how it is aggregated over a run. Records
// (sim::Summary, the sweep's per-sample metrics) keep one constexpr table each and
// generate their JSON, CSV columns and name lists from it.
#include "src/core/enum_names.hpp"

namespace ftaudit {

enum class Aggregation {
  value,            ///< one value of the run (status, a name, a configuration echo)
  final_value,      ///< the value at the end of the run
  count,            ///< a count over the run
  max_over_grid,    ///< max over the output grid (or the evaluation points)
  min_over_grid,    ///< min over the output grid (or the evaluation points)
  time_of_min,      ///< the time at which the min over the grid occurs
  min_over_events,  ///< min over the control updates
  max_over_events,  ///< max over the control updates
  percentile,       ///< a percentile over the control updates (type 7, src/core/stats.hpp)
  enter_and_stay,   ///< the first time from which the quantity stays in its band (src/core/stats.hpp)
  derived,          ///< a formula over other fields (see the meaning)
};

inline constexpr EnumName<Aggregation> kAggregationNames[] = {
    {"value", Aggregation::value},
    {"final", Aggregation::final_value},
    {"count", Aggregation::count},
    {"max over grid", Aggregation::max_over_grid},
    {"min over grid", Aggregation::min_over_grid},
    {"time of min", Aggregation::time_of_min},
    {"min over events", Aggregation::min_over_events},
    {"max over events", Aggregation::max_over_events},
    {"percentile", Aggregation::percentile},
    {"enter-and-stay time", Aggregation::enter_and_stay},
    {"derived", Aggregation::derived},
};

struct FieldInfo {
  const char* name;     ///< JSON key / CSV column, exactly as written
  const char* unit;     ///< "s", "1" (dimensionless), "" (not a number)
  const char* meaning;  ///< one line
  Aggregation how;
};

}  // namespace ftaudit
