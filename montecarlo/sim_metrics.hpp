#pragma once
// The field table of the sweep's per-sample metrics (the metric columns of samples.csv,
// in order): the one description of their names, units, meanings and aggregation.
// Code addresses a metric by SimMetric (the column is its position in kSimMetrics) or by
// name (SweepTable::metric), never by a literal index.
//
// NaN = undefined, +inf = never happened within the horizon (a failed run's "never" is NaN).
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "src/core/field_table.hpp"

namespace ftaudit::montecarlo {

enum class SimMetric : std::size_t {
  margin_e1,
  t_margin_e1,
  margin_e2,
  t_margin_e2,
  max_abs_e1,
  max_abs_e2,
  band_5pct_s,
  band_1pct_s,
  band_05pct_s,
  observer_settling_s,
  events,
  min_inter_event_s,
  iet_p05_s,
  iet_p50_s,
  iet_p95_s,
  iet_bound_s,
  max_abs_u,
  max_abs_varpi,
  max_abs_varpi_dot,
  varpi_dot_implied,
  min_event_jump,
  worst_eq57_residual,
  t_final,
  zeno,
  zeno_t,
  zeno_x1,
  zeno_x2,
};

struct SimMetricField {
  SimMetric id;
  FieldInfo info;
  bool finite_when_ok = false;  ///< a non-finite value in an ok run makes the sample non_finite
};

inline constexpr SimMetricField kSimMetrics[] = {
    {SimMetric::margin_e1, {"margin_e1", "1", "min distance of e1 to its barrier", Aggregation::min_over_grid}, true},
    {SimMetric::t_margin_e1, {"t_margin_e1", "s", "where margin_e1 occurs", Aggregation::time_of_min}},
    {SimMetric::margin_e2, {"margin_e2", "1", "min distance of e2 to its barrier", Aggregation::min_over_grid}, true},
    {SimMetric::t_margin_e2, {"t_margin_e2", "s", "where margin_e2 occurs", Aggregation::time_of_min}},
    {SimMetric::max_abs_e1, {"max_abs_e1", "1", "max |e1|", Aggregation::max_over_grid}},
    {SimMetric::max_abs_e2, {"max_abs_e2", "1", "max |e2|", Aggregation::max_over_grid}},
    {SimMetric::band_5pct_s, {"band_5pct_s", "s", "|e1| in 5 % of max|x_d|", Aggregation::enter_and_stay}},
    {SimMetric::band_1pct_s, {"band_1pct_s", "s", "|e1| in 1 % of max|x_d|", Aggregation::enter_and_stay}},
    {SimMetric::band_05pct_s, {"band_05pct_s", "s", "|e1| in 0.5 % of max|x_d|", Aggregation::enter_and_stay}},
    {SimMetric::observer_settling_s,
     {"observer_settling_s", "s", "|d~| in the band sim.observer_band max|d|", Aggregation::enter_and_stay}},
    {SimMetric::events, {"events", "1", "control updates, including the one at t = 0", Aggregation::count}},
    {SimMetric::min_inter_event_s,
     {"min_inter_event_s", "s", "smallest inter-event time", Aggregation::min_over_events}},
    {SimMetric::iet_p05_s, {"iet_p05_s", "s", "5th percentile of the inter-event times", Aggregation::percentile}},
    {SimMetric::iet_p50_s, {"iet_p50_s", "s", "median inter-event time", Aggregation::percentile}},
    {SimMetric::iet_p95_s, {"iet_p95_s", "s", "95th percentile of the inter-event times", Aggregation::percentile}},
    {SimMetric::iet_bound_s,
     {"iet_bound_s", "s", "eq. 70: h_min / max(max_abs_varpi_dot, varpi_dot_implied)", Aggregation::derived}},
    {SimMetric::max_abs_u, {"max_abs_u", "1", "max |u|", Aggregation::max_over_grid}, true},
    {SimMetric::max_abs_varpi, {"max_abs_varpi", "1", "max |varpi|", Aggregation::max_over_grid}, true},
    {SimMetric::max_abs_varpi_dot,
     {"max_abs_varpi_dot", "1/s", "max |varpi'| (difference quotients)", Aggregation::max_over_grid},
     true},
    {SimMetric::varpi_dot_implied,
     {"varpi_dot_implied", "1/s", "max_k |u_{k+1} - u_k| / tau_k, a lower bound of sup|varpi'|",
      Aggregation::max_over_events}},
    {SimMetric::min_event_jump,
     {"min_event_jump", "1", "min_k |u_{k+1} - u_k| (continuous monitoring: >= h_min)", Aggregation::min_over_events}},
    {SimMetric::worst_eq57_residual,
     {"worst_eq57_residual", "1", "max relative residual of eq. 57 (<= 0: held)", Aggregation::max_over_grid}},
    {SimMetric::t_final, {"t_final", "s", "time the run reached", Aggregation::final_value}},
    {SimMetric::zeno,
     {"zeno", "1", "1 if Zeno-like accumulation was detected (zeno.hpp), else 0", Aggregation::derived}},
    {SimMetric::zeno_t, {"zeno_t", "s", "time of the detected accumulation", Aggregation::derived}},
    {SimMetric::zeno_x1, {"zeno_x1", "1", "x1 at zeno_t", Aggregation::derived}},
    {SimMetric::zeno_x2, {"zeno_x2", "1", "x2 at zeno_t", Aggregation::derived}},
};

inline constexpr std::size_t kSimMetricCount = std::size(kSimMetrics);

/// The column of a metric in a sample's metric vector.
constexpr std::size_t column(SimMetric m) {
  return static_cast<std::size_t>(m);
}

namespace detail {
constexpr bool table_follows_enum() {
  for (std::size_t k = 0; k < kSimMetricCount; ++k)
    if (column(kSimMetrics[k].id) != k) return false;
  return true;
}
}  // namespace detail
static_assert(detail::table_follows_enum(), "kSimMetrics lists SimMetric in order");
static_assert(column(SimMetric::zeno_x2) + 1 == kSimMetricCount, "every SimMetric has a row");

inline std::span<const SimMetricField> sim_metric_fields() {
  return kSimMetrics;
}

}  // namespace ftaudit::montecarlo
