#pragma once
// The comparison of Section 4.1 (Figures 1-6; docs/baselines.md): one record per (method,
// scenario) with the metrics that decide "faster convergence and lower tracking error", and
// the documented protocol: every method at its documented defaults, the paper's initial state.
//   method    proposed (the paper's laws, FTDO and AETM: simulate) | proposed-ttm (the same,
//             time-triggered) | rbfnn | fts | fteso
//             (simulate_baseline); rbfnn and fts time-triggered (ttm), proposed and fteso under
//             the AETM (trigger.mode = aetm);
//   metrics   band_5pct_s, band_1pct_s, band_05pct_s (enter and stay), iae_e1 = int |e1| dt,
//             itae_e1 = int t |e1| dt (trapezoids on the sampling grid), rms_e1_5_20s (RMS of e1
//             over [5, 20] s, or to t_end), max_abs_e1_after_1s, max_abs_e2, margin_e1, margin_e2,
//             max_abs_u, int_u2 = int u^2 dt and tv_u = sum |u_k - u_{k-1}| (u piecewise constant
//             between its updates), updates (control updates, events or samples),
//             max_abs_dtilde_after_1s and observer_settling_s (null for the designs with no
//             disturbance estimate: rbfnn, fts); plant_solver, the run's integrator (the same
//             for every method of a comparison under continuous or sampled monitoring).
// e2 is each design's own second error (x2 - alpha_1, rbfnn: x2 - its filtered alpha_1).
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "src/core/field_table.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/simulate.hpp"

namespace ftaudit::sim {

struct CompareRecord {
  std::string method, example, monitor, trigger, plant_solver;
  RunStatus status = RunStatus::ok;
  std::string message;
  std::optional<double> band_5pct_s, band_1pct_s, band_05pct_s;
  double iae_e1 = 0.0, itae_e1 = 0.0;
  std::optional<double> rms_e1_5_20s;
  double max_abs_e1_after_1s = 0.0, max_abs_e2 = 0.0, margin_e1 = 0.0, margin_e2 = 0.0;
  double max_abs_u = 0.0, int_u2 = 0.0, tv_u = 0.0;
  long updates = 0;
  std::optional<double> max_abs_dtilde_after_1s, observer_settling_s;
};

using CompareMember = std::variant<std::string CompareRecord::*, RunStatus CompareRecord::*, double CompareRecord::*,
                                   long CompareRecord::*, std::optional<double> CompareRecord::*>;
struct CompareField {
  FieldInfo info;
  CompareMember member;
  bool lower_is_better = false;  // a metric the comparison ranks on
};

/// The field table of CompareRecord: the one description of its JSON.
std::span<const CompareField> compare_fields();
nlohmann::json to_json(const CompareRecord& r);

/// The record of one run (trajectory and events recorded) of method on scenario s.
CompareRecord compare_record(const std::string& method, const Scenario& s, const RunResult& r);

/// proposed | proposed-ttm (the proposed laws and FTDO, time-triggered: u = varpi at every Ts,
/// which separates the laws from the trigger) | rbfnn | fts | fteso.
inline constexpr const char* kCompareMethods = "proposed | proposed-ttm | rbfnn | fts | fteso";
bool is_compare_method(const std::string& m);

/// The documented protocol's scenario of method on example ex under monitor m.
Scenario documented_scenario(const std::string& method, Example ex, Monitor m);
/// The `ftaudit simulate` arguments that replay it.
std::vector<std::string> replay_argv(const std::string& method, Example ex, Monitor m);

struct CompareRun {
  CompareRecord record;
  RunResult run;
};
/// Runs one method of the documented protocol (trajectory and events recorded).
CompareRun run_documented(const std::string& method, Example ex, Monitor m);

/// For one baseline against the proposed method on one scenario: per ranked metric the ratio
/// baseline / proposed (> 1: the proposed method is better) and who wins; null where a value
/// is missing (a band never entered counts as worse than any time).
nlohmann::json compare_pair(const CompareRecord& proposed, const CompareRecord& baseline);

}  // namespace ftaudit::sim
