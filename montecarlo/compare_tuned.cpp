#include "montecarlo/compare_tuned.hpp"

#include <nlopt.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/sim/simulate_baseline.hpp"

namespace ftaudit::montecarlo {
namespace {

constexpr double kFailed = 1e6;   // objective of a run that failed
constexpr double kPenalty = 1e3;  // per unit of relative effort above the proposed method's

nlopt_algorithm tune_algorithm(const std::string& a) {
  if (a == "LN_SBPLX") return NLOPT_LN_SBPLX;
  if (a == "LN_COBYLA") return NLOPT_LN_COBYLA;
  if (a == "GN_CRS2_LM") return NLOPT_GN_CRS2_LM;
  if (a == "GN_ISRES") return NLOPT_GN_ISRES;
  throw InvalidParameter("algorithm", a, "LN_SBPLX | LN_COBYLA | GN_CRS2_LM | GN_ISRES");
}

double to_unit(const TuneParam& p, double x) {
  x = std::clamp(x, p.lo, p.hi);
  return p.log ? std::log(x / p.lo) / std::log(p.hi / p.lo) : (x - p.lo) / (p.hi - p.lo);
}
double from_unit(const TuneParam& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return p.log ? p.lo * std::pow(p.hi / p.lo, u) : p.lo + u * (p.hi - p.lo);
}

/// The objective's value of a record (null: the band never entered).
std::optional<double> metric_of(const sim::CompareRecord& r, const std::string& objective) {
  if (objective == "iae_e1") return r.iae_e1;
  return r.band_1pct_s;
}
/// What the search minimises: the metric, or for a band never entered 2 t_end plus max|e1|
/// after 1 s in units of the band (a slope towards entering it).
double search_value(const sim::CompareRecord& r, const std::string& objective, const sim::Scenario& s) {
  if (const auto v = metric_of(r, objective)) return *v;
  return 2.0 * s.sim.t_end + r.max_abs_e1_after_1s / (0.01 * s.reference.amplitude);
}

/// Relative effort above the proposed method's (0: feasible).
double violation(const sim::CompareRecord& b, const sim::CompareRecord& p) {
  return std::max(0.0, b.max_abs_u / p.max_abs_u - 1.0) + std::max(0.0, b.int_u2 / p.int_u2 - 1.0);
}

struct Eval {
  std::vector<std::pair<std::string, double>> gains;
  sim::CompareRecord rec;
  double f, viol;
  bool ok;
};

struct Ctx {
  const std::string* method;
  sim::Example ex;
  sim::Monitor m;
  const sim::CompareRecord* proposed;
  const TuneConfig* cfg;
  const std::vector<TuneParam>* space;
  std::vector<Eval>* evals;
  std::exception_ptr err;
};

double objective_cb(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Ctx*>(data);
  try {
    Eval e;
    for (unsigned i = 0; i < n; ++i) e.gains.emplace_back((*c->space)[i].key, from_unit((*c->space)[i], x[i]));
    sim::Scenario s;
    try {
      s = tuned_scenario(*c->method, c->ex, c->m, e.gains);
    } catch (const InvalidParameter& bad) {  // e.g. e2(0) outside its barrier at these gains
      e.rec.method = *c->method;
      e.rec.status = sim::RunStatus::non_finite;
      e.rec.message = std::string("refused: ") + bad.what();
      e.ok = false;
      e.viol = HUGE_VAL;
      e.f = kFailed;
      c->evals->push_back(e);
      return e.f;
    }
    sim::BaselineResult r = sim::simulate_baseline(s, true);
    e.rec = sim::compare_record(*c->method, s, r.run);
    e.ok = e.rec.status == sim::RunStatus::ok;
    e.viol = e.ok ? violation(e.rec, *c->proposed) : HUGE_VAL;
    e.f = e.ok ? search_value(e.rec, c->cfg->objective, s) + kPenalty * e.viol : kFailed;
    c->evals->push_back(e);
    return e.f;
  } catch (...) {
    c->err = std::current_exception();
    return kFailed;
  }
}

}  // namespace

std::vector<TuneParam> tune_space(const std::string& method) {
  if (method == "rbfnn")
    return {{"rbfnn.c1", 0.5, 50.0, true},
            {"rbfnn.c2", 0.5, 50.0, true},
            {"rbfnn.gamma", 1.0, 1000.0, true},
            {"rbfnn.sigma", 1e-3, 1.0, true}};
  if (method == "fts")
    return {{"control.k11", 0.5, 50.0, true}, {"control.k21", 0.5, 50.0, true}, {"control.v", 0.55, 0.95, false}};
  if (method == "fteso")
    return {
        {"fteso.omega", 5.0, 100.0, true}, {"fteso.alpha", 0.7, 0.95, false}, {"fteso.gamma", 1.0, 4.0 / 3.0, false}};
  throw InvalidParameter("--methods", method, "rbfnn | fts | fteso (the tuned protocol tunes baselines)");
}

void check_tune_config(const TuneConfig& c) {
  FTAUDIT_THROW_UNLESS(c.objective == "iae_e1" || c.objective == "band_1pct_s", "objective", c.objective,
                       "iae_e1 | band_1pct_s");
  FTAUDIT_THROW_UNLESS(c.budget >= 2 && c.budget <= 10000, "--budget", c.budget, "2..10000");
  (void)tune_algorithm(c.algorithm);
}

sim::Scenario tuned_scenario(const std::string& method, sim::Example ex, sim::Monitor m,
                             const std::vector<std::pair<std::string, double>>& gains) {
  sim::Scenario s = sim::documented_scenario(method, ex, m);
  for (const auto& [k, v] : gains) sim::set_value(s, k, format_lossless(v));
  sim::validate(s);
  return s;
}

TuneResult tune_baseline(const std::string& method, sim::Example ex, sim::Monitor m, const sim::CompareRecord& proposed,
                         const TuneConfig& c) {
  check_tune_config(c);
  const std::vector<TuneParam> space = tune_space(method);
  const sim::Scenario s0 = sim::documented_scenario(method, ex, m);
  const auto defaults = sim::key_values(s0);
  std::vector<double> x;
  for (const auto& p : space) {
    const auto it = std::find_if(defaults.begin(), defaults.end(), [&](const auto& kv) { return kv.first == p.key; });
    double v = 0.0;
    if (it == defaults.end() || !parse_double(it->second, v)) throw CommandFailed("no default for " + p.key);
    x.push_back(to_unit(p, v));
  }
  std::vector<Eval> evals;
  Ctx ctx{&method, ex, m, &proposed, &c, &space, &evals, nullptr};
  nlopt_srand(c.seed);
  const auto n = static_cast<unsigned>(space.size());
  nlopt_opt opt = nlopt_create(tune_algorithm(c.algorithm), n);
  if (!opt) throw CommandFailed("nlopt_create failed for " + c.algorithm);
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_min_objective(opt, objective_cb, &ctx);
  nlopt_set_maxeval(opt, static_cast<int>(c.budget));
  nlopt_set_initial_step1(opt, 0.1);
  double fmin = 0.0;
  const nlopt_result res = nlopt_optimize(opt, x.data(), &fmin);
  nlopt_destroy(opt);
  if (ctx.err) std::rethrow_exception(ctx.err);
  TuneResult out;
  out.method = method;
  out.objective = c.objective;
  out.evaluations = static_cast<long>(evals.size());
  out.nlopt_result = res > 0 ? (res == NLOPT_MAXEVAL_REACHED ? "maxeval_reached" : "success") : "failure";
  const Eval* best = nullptr;
  for (const auto& e : evals) {
    const bool feas = e.ok && e.viol == 0.0;
    const bool best_feas = best && best->ok && best->viol == 0.0;
    if (!best || (feas && (!best_feas || e.f < best->f)) || (!feas && !best_feas && e.viol < best->viol)) best = &e;
  }
  for (const auto& e : evals) {
    TuneEvaluation t;
    t.gains = e.gains;
    t.ok = e.ok;
    t.feasible = e.ok && e.viol == 0.0;
    t.iae_e1 = e.rec.iae_e1;
    t.band_1pct_s = e.rec.band_1pct_s;
    out.evaluated.push_back(std::move(t));
  }
  if (best) {
    out.gains = best->gains;
    out.best = best->rec;
    out.feasible = best->ok && best->viol == 0.0;
  }
  return out;
}

namespace {
/// The objective's value of one evaluation (null: the band never entered).
std::optional<double> evaluated_metric(const TuneEvaluation& e, const std::string& objective) {
  if (objective == "iae_e1") return e.iae_e1;
  return e.band_1pct_s;
}
/// baseline / proposed on the objective (null: a value missing or the proposed one 0).
nlohmann::json ratio_json(std::optional<double> vb, std::optional<double> vp) {
  return vp && vb && *vp > 0.0 ? nlohmann::json(*vb / *vp) : nlohmann::json(nullptr);
}
/// A band never entered loses to one entered; neither entered: no winner.
bool proposed_beats(std::optional<double> vp, std::optional<double> vb) {
  return vp && (!vb || *vp < *vb);
}
}  // namespace

nlohmann::json evaluated_summary(const TuneResult& r, const sim::CompareRecord& proposed) {
  const auto vp = metric_of(proposed, r.objective);
  long feasible = 0, wins = 0;
  std::optional<double> lo, hi;
  for (const auto& e : r.evaluated) {
    if (!e.feasible) continue;
    ++feasible;
    const auto vb = evaluated_metric(e, r.objective);
    wins += proposed_beats(vp, vb);
    if (vp && vb && *vp > 0.0) {
      const double q = *vb / *vp;
      lo = lo ? std::min(*lo, q) : q;
      hi = hi ? std::max(*hi, q) : q;
    }
  }
  return {{"feasible", feasible},
          {"proposed_wins", wins},
          {"ratio_min", lo ? nlohmann::json(*lo) : nlohmann::json(nullptr)},
          {"ratio_max", hi ? nlohmann::json(*hi) : nlohmann::json(nullptr)}};
}

nlohmann::json to_json(const TuneResult& r, const sim::CompareRecord& proposed, sim::Example ex, sim::Monitor m) {
  nlohmann::json j;
  j["method"] = r.method;
  j["example"] = sim::to_string(ex);
  j["objective"] = r.objective;
  nlohmann::json g = nlohmann::json::object();
  for (const auto& [k, v] : r.gains) g[k] = v;
  j["gains"] = g;
  j["record"] = sim::to_json(r.best);
  j["feasible"] = r.feasible;
  j["evaluations"] = r.evaluations;
  j["nlopt_result"] = r.nlopt_result;
  const auto vp = metric_of(proposed, r.objective), vb = metric_of(r.best, r.objective);
  j["proposed"] = vp ? nlohmann::json(*vp) : nlohmann::json(nullptr);
  j["baseline"] = vb ? nlohmann::json(*vb) : nlohmann::json(nullptr);
  j["ratio"] = ratio_json(vb, vp);
  j["proposed_wins"] = proposed_beats(vp, vb);
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.evaluated) {
    nlohmann::json eg = nlohmann::json::object();
    for (const auto& [k, v] : e.gains) eg[k] = v;
    const auto eb = evaluated_metric(e, r.objective);
    ev.push_back({{"gains", eg},
                  {"ok", e.ok},
                  {"feasible", e.feasible},
                  {"iae_e1", e.ok ? nlohmann::json(e.iae_e1) : nlohmann::json(nullptr)},
                  {"band_1pct_s", e.ok && e.band_1pct_s ? nlohmann::json(*e.band_1pct_s) : nlohmann::json(nullptr)},
                  {"ratio", e.ok ? ratio_json(eb, vp) : nlohmann::json(nullptr)},
                  {"proposed_wins", e.ok ? nlohmann::json(proposed_beats(vp, eb)) : nlohmann::json(nullptr)}});
  }
  j["evaluated"] = ev;
  j["evaluated_summary"] = evaluated_summary(r, proposed);
  std::vector<std::string> argv = sim::replay_argv(r.method, ex, m);
  std::erase(argv, std::string("--json"));
  for (const auto& [k, v] : r.gains) argv.insert(argv.end(), {"--set", k + "=" + format_lossless(v)});
  argv.push_back("--json");
  j["replay"] = shell_command(argv);
  return j;
}

}  // namespace ftaudit::montecarlo
