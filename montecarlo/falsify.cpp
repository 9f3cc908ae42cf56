#include "montecarlo/falsify.hpp"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "src/core/enum_names.hpp"
#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

namespace {
constexpr EnumName<Objective> kObjectiveNames[] = {{"margin", Objective::margin},
                                                   {"inter-event", Objective::inter_event, "inter_event"},
                                                   {"settling", Objective::settling},
                                                   {"target", Objective::target}};
}  // namespace

Objective parse_objective(const std::string& n) {
  if (const auto o = parse_name(kObjectiveNames, n)) return *o;
  throw InvalidParameter("objective", n, names_of(kObjectiveNames));
}

std::string to_string(Objective o) {
  return name_of(kObjectiveNames, o);
}

namespace {
constexpr double kPenalty = 1e300;

nlopt_algorithm parse_algorithm(const std::string& a) {
  if (a == "GN_DIRECT_L") return NLOPT_GN_DIRECT_L;
  if (a == "GN_CRS2_LM") return NLOPT_GN_CRS2_LM;
  if (a == "GN_ISRES") return NLOPT_GN_ISRES;
  throw InvalidParameter("algorithm", a, "GN_DIRECT_L | GN_CRS2_LM | GN_ISRES");
}

const char* result_name(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval_reached";
    case NLOPT_FTOL_REACHED:
      return "ftol_reached";
    case NLOPT_XTOL_REACHED:
      return "xtol_reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maxeval_reached";
    case NLOPT_MAXTIME_REACHED:
      return "maxtime_reached";
    case NLOPT_FAILURE:
      return "failure";
    case NLOPT_INVALID_ARGS:
      return "invalid_args";
    case NLOPT_OUT_OF_MEMORY:
      return "out_of_memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case NLOPT_FORCED_STOP:
      return "forced_stop";
    default:
      return "unknown";
  }
}

struct Ctx {
  const FalsifyConfig* cfg;
  const Model* model;
  SweepTable* table;
  nlopt_opt opt;
  std::exception_ptr err;
};

double objective_cb(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* c = static_cast<Ctx*>(data);
  if (c->table->rows.size() >= c->cfg->budget) {
    nlopt_force_stop(c->opt);
    return kPenalty;
  }
  try {
    SampleRecord r;
    r.index = c->table->rows.size();
    r.coords = box_point(c->cfg->space, std::vector<double>(u, u + n));
    r.set = c->model->map(r.coords);
    auto res = c->model->evaluate(r.set);
    r.metrics = std::move(res.metrics);
    r.status = std::move(res.status);
    c->table->rows.push_back(std::move(r));
    const double f = objective_value(*c->cfg, *c->table, c->table->rows.back());
    if (c->table->rows.size() >= c->cfg->budget) nlopt_force_stop(c->opt);
    return f;
  } catch (...) {
    c->err = std::current_exception();
    nlopt_force_stop(c->opt);
    return kPenalty;
  }
}
}  // namespace

double shifted_centre(double u) {
  return u <= 0.5 ? u * (2.0 * kCentre) : kCentre + (u - 0.5) * (2.0 * (1.0 - kCentre));
}

std::vector<double> box_point(const SampleSpace& space, const std::vector<double>& u) {
  std::vector<double> x(space.coords.size());
  for (std::size_t j = 0; j < x.size() && j < u.size(); ++j) {
    const auto& co = space.coords[j];
    const double uj = shifted_centre(std::fmin(1.0, std::fmax(0.0, u[j])));
    x[j] = std::fmin(co.hi, std::fmax(co.lo, co.lo + uj * (co.hi - co.lo)));
  }
  return x;
}

double objective_value(const FalsifyConfig& cfg, const SweepTable& t, const SampleRecord& r) {
  switch (cfg.objective) {
    case Objective::margin: {
      // The smallest margin over e1, e2 (and e3.. of the order-n model); NaN ones are left out.
      double worst = kPenalty;
      for (const std::string& name : t.margin_metrics()) {
        const double m = t.metric(r, name);
        if (!std::isnan(m)) worst = std::fmin(worst, m);
      }
      return worst;
    }
    case Objective::inter_event: {
      const double v = t.metric(r, "min_inter_event_s");
      return std::isnan(v) ? kPenalty : v;
    }
    case Objective::settling: {
      const double v = t.metric(r, cfg.settle_metric);
      if (std::isnan(v)) return kPenalty;
      return std::isinf(v) ? kNeverSettledF : -v;
    }
    case Objective::target: {
      const double v = t.metric(r, cfg.target_metric);
      return std::isfinite(v) ? std::fabs(v - cfg.target) : kPenalty;
    }
  }
  return kPenalty;
}

std::pair<std::uint64_t, double> best_of(const FalsifyConfig& cfg, const SweepTable& t) {
  std::pair<std::uint64_t, double> best{0, std::nan("")};
  for (const auto& r : t.rows) {
    const double f = objective_value(cfg, t, r);
    if (std::isnan(best.second) || f < best.second) best = {r.index, f};
  }
  return best;
}

void check_falsify_config(const FalsifyConfig& cfg) {
  cfg.space.validate();
  FTAUDIT_THROW_UNLESS(cfg.space.dimension() >= 1, "space", 0, ">= 1 coordinate");
  FTAUDIT_THROW_UNLESS(cfg.budget >= 2 && cfg.budget <= 10000000, "budget", cfg.budget, "2..1e7");
  (void)parse_algorithm(cfg.algorithm);
  if (cfg.objective == Objective::target)
    FTAUDIT_THROW_UNLESS(std::isfinite(cfg.target), "target", cfg.target, "a finite number (the printed value)");
}

FalsifyResult falsify(const FalsifyConfig& cfg, const Model& model) {
  check_falsify_config(cfg);
  const nlopt_algorithm alg = parse_algorithm(cfg.algorithm);
  FalsifyResult out;
  out.evaluations.set_keys = model.set_keys;
  out.evaluations.metric_names = model.metric_names;
  for (const auto& c : cfg.space.coords) out.evaluations.coord_names.push_back(c.name);
  const auto dim = static_cast<unsigned>(cfg.space.dimension());
  nlopt_srand(cfg.seed);
  nlopt_opt opt = nlopt_create(alg, dim);
  if (!opt) throw CommandFailed("nlopt_create failed for " + cfg.algorithm);
  Ctx ctx{&cfg, &model, &out.evaluations, opt, nullptr};
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_min_objective(opt, objective_cb, &ctx);
  nlopt_set_maxeval(opt, static_cast<int>(cfg.budget));
  std::vector<double> x(dim, 0.5);
  double fmin = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const nlopt_result res = nlopt_optimize(opt, x.data(), &fmin);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlopt_destroy(opt);
  if (ctx.err) std::rethrow_exception(ctx.err);
  // Our budget cap stops NLopt through nlopt_force_stop: report it as maxeval.
  out.nlopt_result =
      (res == NLOPT_FORCED_STOP && out.evaluations.rows.size() >= cfg.budget) ? "maxeval_reached" : result_name(res);
  const auto b = best_of(cfg, out.evaluations);
  out.best = b.first;
  out.best_f = b.second;
  return out;
}

}  // namespace ftaudit::montecarlo
