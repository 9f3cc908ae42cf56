#include "montecarlo/checks.hpp"

#include "src/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ftaudit::montecarlo {

nlohmann::json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.points = std::min(x.size(), y.size());
  if (f.points < 2) {
    f.intercept = f.slope = f.r = std::nan("");
    return f;
  }
  const double n = static_cast<double>(f.points);
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < f.points; ++k) mx += x[k], my += y[k];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < f.points; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (sxx <= 0) {
    f.slope = f.r = std::nan("");
    f.intercept = my;
    return f;
  }
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r = syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
  return f;
}

double median(std::vector<double> v) {
  return percentile(std::move(v), 0.5);
}

double percentile(std::vector<double> v, double q) {
  return ftaudit::percentile(std::move(v), q);
}

static nlohmann::json fit_json(const LineFit& f) {
  return {{"intercept", json_number(f.intercept)},
          {"slope", json_number(f.slope)},
          {"r", json_number(f.r)},
          {"points", f.points}};
}

nlohmann::json judge_independence(const std::vector<double>& size, const std::vector<double>& settle,
                                  const IndependenceOptions& opt) {
  nlohmann::json j;
  std::vector<double> lx, ly;
  std::size_t unsettled = 0;
  double smax = 0, tsup = 0;
  double s_at_sup = std::nan("");
  for (std::size_t k = 0; k < size.size(); ++k) {
    if (!(size[k] > 0) || std::isnan(settle[k])) continue;
    if (!std::isfinite(settle[k])) {
      ++unsettled;
      continue;
    }
    smax = std::max(smax, size[k]);  // the tail is the top decades of the settled runs
    if (settle[k] > tsup) tsup = settle[k], s_at_sup = size[k];
    if (settle[k] > 0) {
      lx.push_back(std::log10(size[k]));
      ly.push_back(std::log10(settle[k]));
    }
  }
  const LineFit all = fit_line(lx, ly);
  std::vector<double> tx, ty;
  const double cut = std::log10(smax) - opt.top_decades;
  for (std::size_t k = 0; k < lx.size(); ++k)
    if (lx[k] >= cut) tx.push_back(lx[k]), ty.push_back(ly[k]);
  const LineFit tail = fit_line(tx, ty);
  j["trend"] = {{"model", "log10(T_s) = intercept + slope * log10(s)"},
                {"all", fit_json(all)},
                {"top_decades", opt.top_decades},
                {"tail", fit_json(tail)}};
  j["supremum_settling_s"] = json_number(tsup);
  j["size_at_supremum"] = json_number(s_at_sup);
  j["unsettled"] = unsettled;
  j["max_elasticity"] = opt.max_elasticity;
  j["bound_s"] = opt.bound_s ? json_number(*opt.bound_s) : nlohmann::json(nullptr);
  std::string verdict, why;
  if (unsettled > 0) {
    verdict = "not_independent";
    why = std::to_string(unsettled) + " run(s) never settled within the horizon";
  } else if (tail.points < 2 || std::isnan(tail.slope)) {
    verdict = "inconclusive";
    why = "fewer than two settled runs on the top decades";
  } else if (tail.slope > opt.max_elasticity) {
    verdict = "not_independent";
    why = "settling time still grows on the top " + std::to_string(opt.top_decades) + " decades (elasticity " +
          std::to_string(tail.slope) + " > " + std::to_string(opt.max_elasticity) + ")";
  } else if (opt.bound_s && tsup > *opt.bound_s) {
    verdict = "bound_exceeded";
    why = "settling time saturates but its supremum exceeds the bound";
  } else {
    verdict = opt.bound_s ? "independent" : "saturates_no_bound_given";
    why = opt.bound_s ? "settling time saturates below the bound"
                      : "settling time saturates; no bound was given to compare with (--t-bound)";
  }
  j["verdict"] = verdict;
  j["reason"] = why;
  return j;
}

nlohmann::json summarize(const SweepTable& t, const SummaryOptions& opt) {
  nlohmann::json s;
  const std::size_t n = t.rows.size();
  s["samples"] = n;
  const auto replay = [&](std::uint64_t idx) {
    return "ftaudit simulate --replay " + (opt.replay_dir.empty() ? std::string("DIR") : opt.replay_dir) + ":" +
           std::to_string(idx);
  };
  // Status counts.
  std::map<std::string, std::size_t> status;
  for (const auto& r : t.rows) ++status[r.status];
  s["status"] = status;
  const std::size_t failed = n - (status.count("ok") ? status["ok"] : 0);

  // 1. Constraints.
  std::size_t violations = 0;
  struct Worst {
    double v = HUGE_VAL;
    std::uint64_t idx = 0;
    double t = std::nan("");
    bool any = false;
  };
  Worst w1, w2;
  std::vector<std::uint64_t> first_violators;
  for (const auto& r : t.rows) {
    const double m1 = t.metric(r, "margin_e1"), m2 = t.metric(r, "margin_e2");
    if (!std::isnan(m1) && m1 < w1.v) w1 = {m1, r.index, t.metric(r, "t_margin_e1"), true};
    if (!std::isnan(m2) && m2 < w2.v) w2 = {m2, r.index, t.metric(r, "t_margin_e2"), true};
    if ((!std::isnan(m1) && m1 <= 0) || (!std::isnan(m2) && m2 <= 0)) {
      ++violations;
      if (first_violators.size() < 5) first_violators.push_back(r.index);
    }
  }
  s["violations"] = violations;
  s["worst_margin_e1"] = w1.any ? json_number(w1.v) : nlohmann::json(nullptr);
  s["worst_margin_e2"] = w2.any ? json_number(w2.v) : nlohmann::json(nullptr);
  {
    nlohmann::json c;
    c["claim"] = "Theorem 2 (1): -k_a1 < e1 < k_b1 and -k_a2 < e2 < k_b2 for all t, for every admissible initial state";
    c["verdict"] = violations > 0 ? "violated" : (failed > 0 ? "inconclusive" : "satisfied");
    c["violations"] = violations;
    c["failed_runs"] = failed;
    c["first_violating_samples"] = first_violators;
    if (w1.any)
      c["worst_e1"] = {
          {"margin", json_number(w1.v)}, {"index", w1.idx}, {"t", json_number(w1.t)}, {"replay", replay(w1.idx)}};
    if (w2.any)
      c["worst_e2"] = {
          {"margin", json_number(w2.v)}, {"index", w2.idx}, {"t", json_number(w2.t)}, {"replay", replay(w2.idx)}};
    s["checks"]["constraints"] = c;
  }

  // Settling time statistics.
  {
    std::vector<double> st;
    std::size_t unsettled = 0;
    double smax = -1;
    std::uint64_t smax_idx = 0;
    for (const auto& r : t.rows) {
      const double v = t.metric(r, opt.settle_metric);
      if (std::isnan(v)) continue;
      if (!std::isfinite(v)) {
        ++unsettled;
        continue;
      }
      st.push_back(v);
      if (v > smax) smax = v, smax_idx = r.index;
    }
    nlohmann::json j;
    j["metric"] = opt.settle_metric;
    j["min"] = st.empty() ? nlohmann::json(nullptr) : json_number(*std::min_element(st.begin(), st.end()));
    j["median"] = json_number(median(st));
    j["max"] = st.empty() ? nlohmann::json(nullptr) : json_number(smax);
    j["max_index"] = st.empty() ? nlohmann::json(nullptr) : nlohmann::json(smax_idx);
    j["unsettled"] = unsettled;
    s["settling_time_s"] = j;

    // 2. Controller independence over the (bounded) admissible set.
    const int c1 = [&] {
      for (std::size_t k = 0; k < t.coord_names.size(); ++k)
        if (t.coord_names[k] == "e1") return static_cast<int>(k);
      return -1;
    }();
    const int c2 = [&] {
      for (std::size_t k = 0; k < t.coord_names.size(); ++k)
        if (t.coord_names[k] == "e2") return static_cast<int>(k);
      return -1;
    }();
    if (c1 >= 0 || c2 >= 0) {
      std::vector<double> size, settle;
      for (const auto& r : t.rows) {
        if (r.status != "ok") continue;
        const double a = c1 >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c1)]) : 0.0;
        const double b = c2 >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c2)]) : 0.0;
        size.push_back(std::hypot(a, b));
        settle.push_back(t.metric(r, opt.settle_metric));
      }
      IndependenceOptions io;
      io.bound_s = opt.t_bound_s;
      io.top_decades = 1.0;
      auto ind = judge_independence(size, settle, io);
      ind["claim"] = "Theorem 2 (1): the tracking error converges within T (eq. 68) independent of the initial state";
      ind["size"] = "s = |(e1(0), e2(0))|_2 over the sampled admissible set";
      ind["note"] =
          "the admissible set is bounded, so the supremum is finite for any convergent law; compare the "
          "trend with the finite-time baseline (--baseline) and the supremum with the corrected T (--t-bound)";
      s["checks"]["controller_independence"] = ind;
    }
  }

  // 3. Inter-event times.
  {
    std::vector<double> miet, ratio;
    double best = HUGE_VAL;
    std::uint64_t best_idx = 0;
    std::size_t below = 0;
    std::vector<std::uint64_t> below_idx;
    for (const auto& r : t.rows) {
      const double m = t.metric(r, "min_inter_event_s");
      if (std::isnan(m)) continue;
      miet.push_back(m);
      if (m < best) best = m, best_idx = r.index;
      const double b = t.metric(r, "iet_bound_s");
      if (!std::isnan(b) && b > 0) {
        ratio.push_back(m / b);
        if (m < b * (1 - 1e-9)) {
          ++below;
          if (below_idx.size() < 5) below_idx.push_back(r.index);
        }
      }
    }
    s["min_inter_event_s"] = miet.empty() ? nlohmann::json(nullptr) : json_number(best);
    nlohmann::json c;
    c["claim"] = "eq. 70: t_{k+1} - t_k >= (rho|u| + h) / varpi_bar >= h / varpi_bar > 0";
    c["monitoring"] = opt.continuous_monitoring ? "continuous" : "sampled";
    c["distribution"] = {{"min", miet.empty() ? nlohmann::json(nullptr) : json_number(best)},
                         {"p05", json_number(percentile(miet, 0.05))},
                         {"median", json_number(median(miet))},
                         {"runs", miet.size()}};
    if (!miet.empty()) {
      c["worst"] = {{"index", best_idx}, {"replay", replay(best_idx)}};
      for (const auto& r : t.rows)
        if (r.index == best_idx)
          for (std::size_t k = 0; k < t.coord_names.size(); ++k)
            c["worst"]["coords"][t.coord_names[k]] = json_number(r.coords[k]);
    }
    c["ratio_to_bound"] = {
        {"min", json_number(percentile(ratio, 0.0))}, {"median", json_number(median(ratio))}, {"runs", ratio.size()}};
    c["below_bound"] = below;
    c["below_bound_samples"] = below_idx;
    if (!opt.continuous_monitoring) {
      c["verdict"] = "trivial";
      c["reason"] =
          "under sampled monitoring every inter-event time is a multiple of the sampling period T_s = " +
          format_number(opt.sampling_period_s) +
          " s, so t* >= T_s holds by construction and is no evidence for eq. 70; rerun with --monitor continuous";
    } else if (miet.empty() || ratio.empty()) {
      c["verdict"] = "inconclusive";
      c["reason"] = "no run with two events and a finite varpi_bar estimate";
    } else {
      c["verdict"] = below > 0 ? "bound_violated" : "bound_holds";
      c["reason"] = below > 0
                        ? "some runs have an inter-event time shorter than h_min / varpi_bar of the same run, with "
                          "varpi_bar >= max_k |u_{k+1} - u_k| / tau_k (mean value theorem), i.e. an event fired "
                          "with |e_m| < h_min: varpi jumps between events (eq. 47 with a switching rho) or the "
                          "trigger fired below its threshold"
                        : "every run's minimum inter-event time is at least h_min / varpi_bar of that run (eq. 70 "
                          "holds per run; it is a positive bound only as long as varpi_bar is finite)";
    }
    c["uniform_lower_bound_s"] = miet.empty() ? nlohmann::json(nullptr) : json_number(best);
    c["note"] =
        "eq. 70 bounds each run by h / varpi_bar, which depends on the run; the infimum over the sampled "
        "set (uniform_lower_bound_s) is what Theorem 2 (2) needs to exclude Zeno behaviour uniformly";
    s["checks"]["inter_event"] = c;
  }

  // 4. Zeno.
  {
    std::size_t flagged = 0;
    nlohmann::json first = nullptr;
    for (const auto& r : t.rows) {
      const double z = t.metric(r, "zeno");
      const bool guard = r.status == "zeno_guard";
      if ((!std::isnan(z) && z > 0) || guard) {
        if (flagged == 0)
          first = {{"index", r.index},
                   {"t", json_number(t.metric(r, "zeno_t"))},
                   {"x1", json_number(t.metric(r, "zeno_x1"))},
                   {"x2", json_number(t.metric(r, "zeno_x2"))},
                   {"status", r.status},
                   {"replay", replay(r.index)}};
        ++flagged;
      }
    }
    nlohmann::json c;
    c["claim"] = "Theorem 2 (2): no Zeno phenomenon";
    c["flagged"] = flagged;
    c["first"] = first;
    c["verdict"] = flagged > 0 ? "zeno_like_accumulation" : "none_detected";
    if (!opt.continuous_monitoring)
      c["note"] =
          "sampled monitoring cannot accumulate events faster than 1/T_s; Zeno detection needs --monitor continuous";
    s["checks"]["zeno"] = c;
  }
  return s;
}

}  // namespace ftaudit::montecarlo
