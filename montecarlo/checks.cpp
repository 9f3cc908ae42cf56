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

namespace {
int coord_column(const std::vector<std::string>& names, const char* name) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}
}  // namespace

SummaryAccumulator::SummaryAccumulator(const SweepTable& header, SummaryOptions opt) : opt_(std::move(opt)) {
  head_.set_keys = header.set_keys;
  head_.coord_names = header.coord_names;
  head_.metric_names = header.metric_names;
  c1_ = coord_column(head_.coord_names, "e1");
  c2_ = coord_column(head_.coord_names, "e2");
}

void SummaryAccumulator::add(const SampleRecord& r) {
  const SweepTable& t = head_;
  ++n_;
  ++status_[r.status];
  // 1. Constraints.
  const double m1 = t.metric(r, "margin_e1"), m2 = t.metric(r, "margin_e2");
  if (!std::isnan(m1) && m1 < con_.w1.v) con_.w1 = {m1, r.index, t.metric(r, "t_margin_e1"), true};
  if (!std::isnan(m2) && m2 < con_.w2.v) con_.w2 = {m2, r.index, t.metric(r, "t_margin_e2"), true};
  if ((!std::isnan(m1) && m1 <= 0) || (!std::isnan(m2) && m2 <= 0)) {
    ++con_.violations;
    if (con_.first_violators.size() < 5) con_.first_violators.push_back(r.index);
  }
  // Settling time.
  const double v = t.metric(r, opt_.settle_metric);
  if (std::isnan(v)) {
    if (r.status == "ok") ++set_.undefined;
  } else if (!std::isfinite(v)) {
    ++set_.unsettled;
  } else {
    set_.st.push_back(v);
    if (v > set_.max) set_.max = v, set_.max_idx = r.index;
  }
  // 2. Controller independence: (size, settling time) of the runs that ended ok.
  if ((c1_ >= 0 || c2_ >= 0) && r.status == "ok") {
    const double a = c1_ >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c1_)]) : 0.0;
    const double b = c2_ >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c2_)]) : 0.0;
    set_.size.push_back(std::hypot(a, b));
    set_.settle.push_back(v);
  }
  // 3. Inter-event times.
  const double m = t.metric(r, "min_inter_event_s");
  if (!std::isnan(m)) {
    iet_.miet.push_back(m);
    if (m < iet_.best) iet_.best = m, iet_.best_idx = r.index, iet_.best_coords = r.coords;
    const double bnd = t.metric(r, "iet_bound_s");
    if (!std::isnan(bnd) && bnd > 0) {
      iet_.ratio.push_back(m / bnd);
      if (m < bnd * (1 - 1e-9)) {
        ++iet_.below;
        if (iet_.below_idx.size() < 5) iet_.below_idx.push_back(r.index);
      }
    }
  }
  // 4. Zeno.
  const double z = t.metric(r, "zeno");
  if ((!std::isnan(z) && z > 0) || r.status == "zeno_guard") {
    if (zeno_.flagged == 0)
      zeno_.first = {{"index", r.index},
                     {"t", json_number(t.metric(r, "zeno_t"))},
                     {"x1", json_number(t.metric(r, "zeno_x1"))},
                     {"x2", json_number(t.metric(r, "zeno_x2"))},
                     {"status", r.status},
                     {"replay", replay(r.index)}};
    ++zeno_.flagged;
  }
}

std::string SummaryAccumulator::replay(std::uint64_t idx) const {
  return "ftaudit simulate --replay " + (opt_.replay_dir.empty() ? std::string("DIR") : opt_.replay_dir) + ":" +
         std::to_string(idx);
}

nlohmann::json SummaryAccumulator::finish() const {
  const SweepTable& t = head_;
  const auto& opt = opt_;
  nlohmann::json s;
  const std::size_t n = n_;
  s["samples"] = n;
  s["status"] = status_;
  const auto ok_it = status_.find("ok");
  const std::size_t failed = n - (ok_it != status_.end() ? ok_it->second : 0);
  const char* no_samples_reason = "the slice holds 0 samples: no evidence either way (not a success)";

  // 1. Constraints.
  s["violations"] = con_.violations;
  s["worst_margin_e1"] = con_.w1.any ? json_number(con_.w1.v) : nlohmann::json(nullptr);
  s["worst_margin_e2"] = con_.w2.any ? json_number(con_.w2.v) : nlohmann::json(nullptr);
  {
    nlohmann::json c;
    c["claim"] = "Theorem 2 (1): -k_a1 < e1 < k_b1 and -k_a2 < e2 < k_b2 for all t, for every admissible initial state";
    c["verdict"] = n == 0                ? "no_samples"
                   : con_.violations > 0 ? "violated"
                                         : (failed > 0 ? "inconclusive" : "satisfied");
    if (n == 0) c["reason"] = no_samples_reason;
    c["violations"] = con_.violations;
    c["failed_runs"] = failed;
    c["first_violating_samples"] = con_.first_violators;
    if (con_.w1.any)
      c["worst_e1"] = {{"margin", json_number(con_.w1.v)},
                       {"index", con_.w1.idx},
                       {"t", json_number(con_.w1.t)},
                       {"replay", replay(con_.w1.idx)}};
    if (con_.w2.any)
      c["worst_e2"] = {{"margin", json_number(con_.w2.v)},
                       {"index", con_.w2.idx},
                       {"t", json_number(con_.w2.t)},
                       {"replay", replay(con_.w2.idx)}};
    s["checks"]["constraints"] = c;
  }

  // Settling time statistics.
  {
    const auto& st = set_.st;
    nlohmann::json j;
    j["metric"] = opt.settle_metric;
    j["min"] = st.empty() ? nlohmann::json(nullptr) : json_number(*std::min_element(st.begin(), st.end()));
    j["median"] = json_number(median(st));
    j["max"] = st.empty() ? nlohmann::json(nullptr) : json_number(set_.max);
    j["max_index"] = st.empty() ? nlohmann::json(nullptr) : nlohmann::json(set_.max_idx);
    j["unsettled"] = set_.unsettled;
    if (set_.undefined > 0) {
      j["undefined"] = set_.undefined;
      j["undefined_reason"] = opt.settle_undefined_reason;
    }
    s["settling_time_s"] = j;

    // 2. Controller independence over the (bounded) admissible set.
    if (c1_ >= 0 || c2_ >= 0) {
      IndependenceOptions io;
      io.bound_s = opt.t_bound_s;
      io.top_decades = 1.0;
      auto ind = judge_independence(set_.size, set_.settle, io);
      ind["claim"] = "Theorem 2 (1): the tracking error converges within T (eq. 68) independent of the initial state";
      ind["size"] = "s = |(e1(0), e2(0))|_2 over the sampled admissible set";
      ind["note"] =
          "the admissible set is bounded, so the supremum is finite for any convergent law; compare the "
          "trend with the finite-time baseline (--baseline) and the supremum with the corrected T (--t-bound)";
      if (n == 0) {
        ind["verdict"] = "no_samples";
        ind["reason"] = no_samples_reason;
      } else if (set_.undefined > 0 && set_.st.empty() && set_.unsettled == 0) {
        ind["verdict"] = "inconclusive";
        ind["reason"] = "no run has a settling time: " + j["undefined_reason"].get<std::string>();
      }
      s["checks"]["controller_independence"] = ind;
    }
  }

  // 3. Inter-event times.
  {
    const auto& miet = iet_.miet;
    const auto& ratio = iet_.ratio;
    s["min_inter_event_s"] = miet.empty() ? nlohmann::json(nullptr) : json_number(iet_.best);
    nlohmann::json c;
    c["claim"] = "eq. 70: t_{k+1} - t_k >= (rho|u| + h) / varpi_bar >= h / varpi_bar > 0";
    c["monitoring"] = opt.continuous_monitoring ? "continuous" : "sampled";
    c["distribution"] = {{"min", miet.empty() ? nlohmann::json(nullptr) : json_number(iet_.best)},
                         {"p05", json_number(percentile(miet, 0.05))},
                         {"median", json_number(median(miet))},
                         {"runs", miet.size()}};
    if (!miet.empty()) {
      c["worst"] = {{"index", iet_.best_idx}, {"replay", replay(iet_.best_idx)}};
      for (std::size_t k = 0; k < t.coord_names.size() && k < iet_.best_coords.size(); ++k)
        c["worst"]["coords"][t.coord_names[k]] = json_number(iet_.best_coords[k]);
    }
    c["ratio_to_bound"] = {
        {"min", json_number(percentile(ratio, 0.0))}, {"median", json_number(median(ratio))}, {"runs", ratio.size()}};
    c["below_bound"] = iet_.below;
    c["below_bound_samples"] = iet_.below_idx;
    if (n == 0) {
      c["verdict"] = "no_samples";
      c["reason"] = no_samples_reason;
    } else if (!opt.continuous_monitoring) {
      c["verdict"] = "trivial";
      c["reason"] =
          "under sampled monitoring every inter-event time is a multiple of the sampling period T_s = " +
          format_number(opt.sampling_period_s) +
          " s, so t* >= T_s holds by construction and is no evidence for eq. 70; rerun with --monitor continuous";
    } else if (miet.empty() || ratio.empty()) {
      c["verdict"] = "inconclusive";
      c["reason"] = "no run with two events and a finite varpi_bar estimate";
    } else {
      c["verdict"] = iet_.below > 0 ? "bound_violated" : "bound_holds";
      c["reason"] = iet_.below > 0
                        ? "some runs have an inter-event time shorter than h_min / varpi_bar of the same run, with "
                          "varpi_bar >= max_k |u_{k+1} - u_k| / tau_k (mean value theorem), i.e. an event fired "
                          "with |e_m| < h_min: varpi jumps between events (eq. 47 with a switching rho) or the "
                          "trigger fired below its threshold"
                        : "every run's minimum inter-event time is at least h_min / varpi_bar of that run (eq. 70 "
                          "holds per run; it is a positive bound only as long as varpi_bar is finite)";
    }
    c["uniform_lower_bound_s"] = miet.empty() ? nlohmann::json(nullptr) : json_number(iet_.best);
    c["note"] =
        "eq. 70 bounds each run by h / varpi_bar, which depends on the run; the infimum over the sampled "
        "set (uniform_lower_bound_s) is what Theorem 2 (2) needs to exclude Zeno behaviour uniformly";
    s["checks"]["inter_event"] = c;
  }

  // 4. Zeno.
  {
    nlohmann::json c;
    c["claim"] = "Theorem 2 (2): no Zeno phenomenon";
    c["flagged"] = zeno_.flagged;
    c["first"] = zeno_.first;
    c["verdict"] = n == 0 ? "no_samples" : zeno_.flagged > 0 ? "zeno_like_accumulation" : "none_detected";
    if (n == 0) c["reason"] = no_samples_reason;
    if (!opt.continuous_monitoring)
      c["note"] =
          "sampled monitoring cannot accumulate events faster than 1/T_s; Zeno detection needs --monitor continuous";
    s["checks"]["zeno"] = c;
  }
  return s;
}

nlohmann::json summarize(const SweepTable& t, const SummaryOptions& opt) {
  SummaryAccumulator acc(t, opt);
  for (const auto& r : t.rows) acc.add(r);
  return acc.finish();
}

}  // namespace ftaudit::montecarlo
