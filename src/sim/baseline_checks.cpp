#include "src/sim/baseline_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <boost/numeric/odeint.hpp>

#include "src/core/stats.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/simulate_baseline.hpp"

namespace ftaudit::sim {
namespace {

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

}  // namespace

PromiseVerdict check_rbfnn_promise(const Scenario& s, const BaselineController* controller, double rel_slack) {
  PromiseVerdict v;
  const BaselineResult r = simulate_baseline(s, false, controller);
  const Summary& S = r.run.summary;
  const BaselineTrace& T = r.trace;
  double max_w[2] = {0.0, 0.0}, sup_b[2] = {0.0, 0.0};
  bool bounded = true;
  std::string where;
  for (std::size_t k = 0; k < T.t.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      const double w = i == 0 ? T.norm_W1[k] : T.norm_W2[k];
      sup_b[i] = std::max(sup_b[i], i == 0 ? T.bound_W1[k] : T.bound_W2[k]);
      max_w[i] = std::max(max_w[i], w);
      if (bounded && w > sup_b[i] * (1.0 + rel_slack) + 1e-12) {
        bounded = false;
        where = "|W" + std::to_string(i + 1) + "| = " + fmt(w) + " above its sigma-modification bound " +
                fmt(sup_b[i]) + " at t = " + fmt(T.t[k]) + " s";
      }
    }
  v.figures = {{"max_norm_W1", max_w[0]},
               {"max_norm_W2", max_w[1]},
               {"sigma_bound_W1", sup_b[0]},
               {"sigma_bound_W2", sup_b[1]},
               {"band_5pct_s", S.band_5pct_s.value_or(std::nan(""))}};
  if (S.status != RunStatus::ok) {
    v.why = "the run stopped at t = " + fmt(S.fail_t) + " s: " + S.message;
  } else if (!bounded) {
    v.why = where;
  } else if (!S.band_5pct_s) {
    v.why = "e1 never enters and stays in its residual set (5 % of max|x_d|)";
  } else {
    v.holds = true;
    v.why =
        "weights within the sigma-modification bound; e1 in its residual set from t = " + fmt(*S.band_5pct_s) + " s";
  }
  return v;
}

PromiseVerdict check_fts_promise(const Scenario& s, const FtsPromiseOptions& o, const ControlParams* control) {
  PromiseVerdict v;
  const FtsPromise P = FtsPromise::of(s.control);
  std::vector<double> T;
  for (const double e0 : o.initial_errors) {
    Scenario q = s;
    q.control.design = Design::fts;
    q.disturbance.a1 = q.disturbance.a2 = 0.0;
    q.sim.monitor = Monitor::fixed_step;
    q.sim.integrator = FixedStepMethod::rk4;
    q.trigger.mode = TriggerMode::ttm;
    q.sim.Ts = o.Ts;
    q.sim.output_dt = o.Ts;
    q.sim.t_end = o.t_end;
    q.init.x1 = Reference{s.reference.amplitude, s.reference.omega}.xd(0.0) + e0;
    q.init.x2 = make_fts_law(model_plant(q), q.reference, q.barrier, q.control).alpha1(q.init.x1, 0.0) + e0;
    Scenario run = q;
    if (control) run.control = *control;
    const BaselineController c = make_baseline_controller(run);
    const BaselineResult r = simulate_baseline(q, false, &c);
    const BaselineTrace& tr = r.trace;
    const std::string tag = "e(0) = " + fmt(e0);
    if (r.run.summary.status != RunStatus::ok || tr.V.empty()) {
      v.why = tag + ": the run stopped: " + r.run.summary.message;
      return v;
    }
    const double V0 = tr.V.front(), room = o.slack * std::pow(V0, 1.0 - P.a);
    double settle = std::nan("");
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      if (tr.V[k] <= o.v_floor) {
        settle = tr.t[k];
        break;
      }
      if (std::pow(tr.V[k], 1.0 - P.a) > P.bound(V0, tr.t[k]) + room) {
        v.why = tag + ": V^(1-a) = " + fmt(std::pow(tr.V[k], 1.0 - P.a)) + " above the finite-time bound " +
                fmt(P.bound(V0, tr.t[k])) + " at t = " + fmt(tr.t[k]) + " s (a = " + fmt(P.a) + ")";
        return v;
      }
    }
    if (!std::isfinite(settle)) {
      v.why = tag + ": V never reached " + fmt(o.v_floor) + " by t = " + fmt(o.t_end) + " s";
      return v;
    }
    v.figures.emplace_back("settle_s at " + tag, settle);
    v.figures.emplace_back("bound_s at " + tag, P.settling_bound(V0));
    T.push_back(settle);
  }
  for (std::size_t j = 1; j < T.size(); ++j) {
    const double el = std::log(T[j] / T[j - 1]) / std::log(o.initial_errors[j] / o.initial_errors[j - 1]);
    v.figures.emplace_back("elasticity " + std::to_string(j), el);
    if (!(el > 0.0)) {
      v.why = "the settling time does not grow with the initial error between e(0) = " + fmt(o.initial_errors[j - 1]) +
              " and " + fmt(o.initial_errors[j]) + " (elasticity " + fmt(el) + ")";
      return v;
    }
  }
  v.holds = true;
  v.why = "finite-time bound held and the settling time grows with the initial error";
  return v;
}

PromiseVerdict check_fteso_promise(const Scenario& s, const EsoPromiseOptions& o, const FixedTimeEso* eso_in) {
  namespace odeint = boost::numeric::odeint;
  PromiseVerdict v;
  const FixedTimeEso eso = eso_in ? *eso_in : FixedTimeEso::from(s.baseline);
  const Plant truth = true_plant(s), model = model_plant(s);
  using State = std::array<double, 5>;  // x1, x2, z1, z2, z3
  auto rhs = [&](const State& y, State& dy, double t) {
    dy[0] = truth.f1(y[0]) + truth.g1(y[0]) * y[1];
    dy[1] = truth.f2(y[0], y[1]) + truth.d(t);  // u = 0
    eso.rhs(y.data() + 2, y[1], model.f2(y[0], y[1]), model.g2(y[0], y[1]), 0.0, dy.data() + 2);
  };
  std::vector<double> T;
  const double dt = 1e-3;
  for (const double e0 : o.initial_errors) {
    State y{s.init.x1, s.init.x2, s.init.x2, truth.d(0.0) + e0, 0.0};
    std::vector<double> ts, err;
    auto stepper = odeint::make_dense_output(1e-12, 1e-10, odeint::runge_kutta_dopri5<State>());
    const long N = std::lround(o.t_end / dt);
    std::vector<double> grid(static_cast<std::size_t>(N + 1));
    for (long k = 0; k <= N; ++k) grid[static_cast<std::size_t>(k)] = static_cast<double>(k) * dt;
    odeint::integrate_times(stepper, rhs, y, grid.begin(), grid.end(), dt, [&](const State& x, double t) {
      ts.push_back(t);
      err.push_back(std::fabs(truth.d(t) - x[3]));
    });
    const auto settle = enter_and_stay(ts, err, o.band);
    if (!settle || *settle >= o.t_end) {
      v.why = "initial error " + fmt(e0) + ": |d - z2| never enters and stays in " + fmt(o.band);
      return v;
    }
    v.figures.emplace_back("settle_s at e0 = " + fmt(e0), *settle);
    T.push_back(*settle);
  }
  if (T.size() >= 3) {
    const double last = T[T.size() - 1] - T[T.size() - 2], prev = T[T.size() - 2] - T[T.size() - 3];
    v.figures.emplace_back("last_decade_s", last);
    v.figures.emplace_back("previous_decade_s", prev);
    if (last > o.shrink * prev && last > 2.0 * dt) {
      v.why = "a decade more of initial error costs " + fmt(last) + " s against " + fmt(prev) +
              " s for the decade before: the settling time keeps growing with the initial error";
      return v;
    }
  }
  v.holds = true;
  v.why = "every run settles, and the cost of a decade more of initial error shrinks";
  return v;
}

}  // namespace ftaudit::sim
