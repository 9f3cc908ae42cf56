#include "montecarlo/checks.hpp"

#include "src/core/stats.hpp"
#include "src/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

namespace ftaudit::montecarlo {

nlohmann::json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

LineFit fit_line(const PairSource& pairs) {
  LineFit f;
  double mx = 0, my = 0;
  std::size_t n_pairs = 0;
  pairs([&](double x, double y) { mx += x, my += y, ++n_pairs; });
  f.points = n_pairs;
  if (f.points < 2) {
    f.intercept = f.slope = f.r = std::nan("");
    return f;
  }
  const double n = static_cast<double>(f.points);
  mx /= n, my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  pairs([&](double x, double y) {
    sxx += (x - mx) * (x - mx);
    sxy += (x - mx) * (y - my);
    syy += (y - my) * (y - my);
  });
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

namespace {
PairSource pairs_of(const std::vector<double>& x, const std::vector<double>& y) {
  return [&x, &y](const std::function<void(double, double)>& f) {
    const std::size_t n = std::min(x.size(), y.size());
    for (std::size_t k = 0; k < n; ++k) f(x[k], y[k]);
  };
}
}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  return fit_line(pairs_of(x, y));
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
  return judge_independence(pairs_of(size, settle), opt);
}

nlohmann::json judge_independence(const PairSource& size_settle, const IndependenceOptions& opt) {
  nlohmann::json j;
  std::size_t unsettled = 0;
  double smax = 0, tsup = 0;
  double s_at_sup = std::nan("");
  size_settle([&](double size, double settle) {
    if (!(size > 0) || std::isnan(settle)) return;
    if (!std::isfinite(settle)) {
      ++unsettled;
      return;
    }
    smax = std::max(smax, size);  // the tail is the top decades of the settled runs
    if (settle > tsup) tsup = settle, s_at_sup = size;
  });
  // (log10 s, log10 T_s) of the settled runs with T_s > 0, all of them or those on the top decades.
  const double cut_all = -HUGE_VAL, cut_tail = std::log10(smax) - opt.top_decades;
  auto logs = [&size_settle](double cut) -> PairSource {
    return [&size_settle, cut](const std::function<void(double, double)>& f) {
      size_settle([&](double size, double settle) {
        if (!(size > 0) || std::isnan(settle) || !std::isfinite(settle) || !(settle > 0)) return;
        const double lx = std::log10(size);
        if (lx >= cut) f(lx, std::log10(settle));
      });
    };
  };
  const LineFit all = fit_line(logs(cut_all));
  const LineFit tail = fit_line(logs(cut_tail));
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
  const SweepTable& t = head_;
  col_ = {t.metric_column("margin_e1"),
          t.metric_column("margin_e2"),
          t.metric_column("t_margin_e1"),
          t.metric_column("t_margin_e2"),
          t.metric_column(opt_.settle_metric),
          t.metric_column("min_inter_event_s"),
          t.metric_column("iet_bound_s"),
          t.metric_column("zeno"),
          t.metric_column("zeno_t"),
          {},
          {}};
  const std::vector<std::string> margins = t.margin_metrics();
  for (std::size_t k = 2; k < margins.size(); ++k) col_.margin_hi.push_back(t.metric_column(margins[k]));
  con_.w_hi.resize(col_.margin_hi.size());
  for (int i = 1; t.metric_column("zeno_x" + std::to_string(i)) >= 0; ++i)
    col_.zeno_x.push_back(t.metric_column("zeno_x" + std::to_string(i)));
  set_.st = Spill<1>(opt_.spill_dir, opt_.spill_buffer);
  set_.size_settle = Spill<2>(opt_.spill_dir, opt_.spill_buffer);
  iet_.miet = Spill<1>(opt_.spill_dir, opt_.spill_buffer);
  iet_.ratio = Spill<1>(opt_.spill_dir, opt_.spill_buffer);
}

void SummaryAccumulator::add(const SampleRecord& r) {
  const auto at = [&r](int c) { return c < 0 ? std::nan("") : r.metrics[static_cast<std::size_t>(c)]; };
  ++n_;
  ++status_[r.status];
  // 1. Constraints.
  const double m1 = at(col_.margin_e1), m2 = at(col_.margin_e2);
  if (!std::isnan(m1) && m1 < con_.w1.v) con_.w1 = {m1, r.index, at(col_.t_margin_e1), true};
  if (!std::isnan(m2) && m2 < con_.w2.v) con_.w2 = {m2, r.index, at(col_.t_margin_e2), true};
  bool violated = (!std::isnan(m1) && m1 <= 0) || (!std::isnan(m2) && m2 <= 0);
  for (std::size_t k = 0; k < col_.margin_hi.size(); ++k) {
    const double mk = at(col_.margin_hi[k]);
    if (!std::isnan(mk) && mk < con_.w_hi[k].v) con_.w_hi[k] = {mk, r.index, std::nan(""), true};
    violated = violated || (!std::isnan(mk) && mk <= 0);
  }
  if (violated) {
    ++con_.violations;
    if (con_.first_violators.size() < 5) con_.first_violators.push_back(r.index);
  }
  // Settling time.
  const double v = at(col_.settle);
  if (std::isnan(v)) {
    if (r.status == "ok") ++set_.undefined;
  } else if (!std::isfinite(v)) {
    ++set_.unsettled;
  } else {
    set_.st.push({v});
    set_.min = std::min(set_.min, v);
    if (v > set_.max) set_.max = v, set_.max_idx = r.index;
  }
  // 2. Controller independence: (size, settling time) of the runs that ended ok.
  if ((c1_ >= 0 || c2_ >= 0) && r.status == "ok") {
    const double a = c1_ >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c1_)]) : 0.0;
    const double b = c2_ >= 0 ? std::abs(r.coords[static_cast<std::size_t>(c2_)]) : 0.0;
    set_.size_settle.push({std::hypot(a, b), v});
  }
  // 3. Inter-event times.
  const double m = at(col_.min_iet);
  if (!std::isnan(m)) {
    iet_.miet.push({m});
    if (m < iet_.best) iet_.best = m, iet_.best_idx = r.index, iet_.best_coords = r.coords;
    const double bnd = at(col_.iet_bound);
    if (!std::isnan(bnd) && bnd > 0) {
      iet_.ratio.push({m / bnd});
      if (m < bnd * (1 - 1e-9)) {
        ++iet_.below;
        if (iet_.below_idx.size() < 5) iet_.below_idx.push_back(r.index);
      }
    }
  }
  // 4. Zeno.
  const double z = at(col_.zeno);
  if ((!std::isnan(z) && z > 0) || r.status == "zeno_guard") {
    if (zeno_.flagged == 0) {
      zeno_.first = {{"index", r.index}, {"t", json_number(at(col_.zeno_t))}};
      for (std::size_t i = 0; i < col_.zeno_x.size(); ++i)
        zeno_.first["x" + std::to_string(i + 1)] = json_number(at(col_.zeno_x[i]));
      zeno_.first["status"] = r.status;
      zeno_.first["replay"] = replay(r.index);
    }
    ++zeno_.flagged;
  }
}

std::string SummaryAccumulator::replay(std::uint64_t idx) const {
  return shell_command({"ftaudit", "simulate", "--replay",
                        (opt_.replay_dir.empty() ? std::string("DIR") : opt_.replay_dir) + ":" + std::to_string(idx)});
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
  for (std::size_t k = 0; k < con_.w_hi.size(); ++k)
    s["worst_margin_e" + std::to_string(k + 3)] =
        con_.w_hi[k].any ? json_number(con_.w_hi[k].v) : nlohmann::json(nullptr);
  {
    nlohmann::json c;
    c["claim"] = con_.w_hi.empty()
                     ? "Theorem 2 (1): -k_a1 < e1 < k_b1 and -k_a2 < e2 < k_b2 for all t, for every "
                       "admissible initial state"
                     : "Theorem 2 (1): -k_ai < e_i < k_bi, i = 1.." + std::to_string(con_.w_hi.size() + 2) +
                           ", for all t, for every admissible initial state";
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
    for (std::size_t k = 0; k < con_.w_hi.size(); ++k)
      if (con_.w_hi[k].any)
        c["worst_e" + std::to_string(k + 3)] = {
            {"margin", json_number(con_.w_hi[k].v)}, {"index", con_.w_hi[k].idx}, {"replay", replay(con_.w_hi[k].idx)}};
    s["checks"]["constraints"] = c;
  }

  // Settling time statistics.
  {
    const bool none = set_.st.size() == 0;
    nlohmann::json j;
    j["metric"] = opt.settle_metric;
    j["min"] = none ? nlohmann::json(nullptr) : json_number(set_.min);
    j["median"] = json_number(set_.st.percentile(0.5));
    j["max"] = none ? nlohmann::json(nullptr) : json_number(set_.max);
    j["max_index"] = none ? nlohmann::json(nullptr) : nlohmann::json(set_.max_idx);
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
      const Spill<2>& pairs = set_.size_settle;
      auto ind = judge_independence(
          [&pairs](const std::function<void(double, double)>& f) {
            pairs.for_each([&f](const double* p) { f(p[0], p[1]); });
          },
          io);
      ind["claim"] = "Theorem 2 (1): the tracking error converges within T (eq. 68) independent of the initial state";
      ind["size"] = "s = |(e1(0), e2(0))|_2 over the sampled admissible set";
      ind["note"] =
          "the admissible set is bounded, so the supremum is finite for any convergent law; compare the "
          "trend with the finite-time baseline (--baseline) and the supremum with the corrected T (--t-bound)";
      if (n == 0) {
        ind["verdict"] = "no_samples";
        ind["reason"] = no_samples_reason;
      } else if (set_.undefined > 0 && none && set_.unsettled == 0) {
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
    const bool no_miet = miet.size() == 0;
    s["min_inter_event_s"] = no_miet ? nlohmann::json(nullptr) : json_number(iet_.best);
    nlohmann::json c;
    c["claim"] = "eq. 70: t_{k+1} - t_k >= (rho|u| + h) / varpi_bar >= h / varpi_bar > 0";
    c["monitoring"] = opt.continuous_monitoring ? "continuous" : "sampled";
    c["distribution"] = {{"min", no_miet ? nlohmann::json(nullptr) : json_number(iet_.best)},
                         {"p05", json_number(miet.percentile(0.05))},
                         {"median", json_number(miet.percentile(0.5))},
                         {"runs", miet.size()}};
    if (!no_miet) {
      c["worst"] = {{"index", iet_.best_idx}, {"replay", replay(iet_.best_idx)}};
      for (std::size_t k = 0; k < t.coord_names.size() && k < iet_.best_coords.size(); ++k)
        c["worst"]["coords"][t.coord_names[k]] = json_number(iet_.best_coords[k]);
    }
    c["ratio_to_bound"] = {{"min", json_number(ratio.percentile(0.0))},
                           {"median", json_number(ratio.percentile(0.5))},
                           {"runs", ratio.size()}};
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
    } else if (no_miet || ratio.size() == 0) {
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
    c["uniform_lower_bound_s"] = no_miet ? nlohmann::json(nullptr) : json_number(iet_.best);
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
