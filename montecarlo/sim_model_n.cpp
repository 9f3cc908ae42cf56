#include "montecarlo/sim_model_n.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/scenario/components.hpp"

namespace ftaudit::montecarlo {

namespace {
const char* const kTail[] = {"band_5pct_s",
                             "band_1pct_s",
                             "band_05pct_s",
                             "observer_settling_s",
                             "events",
                             "min_inter_event_s",
                             "max_abs_u",
                             "max_abs_alpha",
                             "min_abs_e1_at_sample",
                             "e1_sign_changes",
                             "worst_step_residual",
                             "worst_eq57_residual",
                             "t_final",
                             "zeno",
                             "zeno_t"};

int order_of(const sim::Scenario& s) {
  return sim::OrderNPlant::order_of(s.example, s.plant);
}

double max_or_nan(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}
}  // namespace

std::vector<std::string> order_n_metric_names(int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) names.push_back("margin_e" + std::to_string(i));
  for (int i = 1; i <= n; ++i) names.push_back("max_abs_e" + std::to_string(i));
  for (const char* t : kTail) names.emplace_back(t);
  for (int i = 1; i <= n; ++i) names.push_back("zeno_x" + std::to_string(i));
  return names;
}

SampleResult metrics_of_n(const sim::Scenario& s, const sim::RunResultN& r, const ZenoOptions& zopt) {
  const sim::SummaryN& m = r.summary;
  const bool ok = m.status == sim::RunStatus::ok;
  const double nan = std::nan(""), never = ok ? std::numeric_limits<double>::infinity() : nan;
  const auto opt = [](const std::optional<double>& v, double none) { return v ? *v : none; };
  std::vector<double> ev;
  ev.reserve(r.events.size());
  for (const auto& e : r.events) ev.push_back(e.t);
  ZenoReport z = detect_zeno(ev, zopt);
  std::vector<double> zx(static_cast<std::size_t>(m.n), nan);  // x_1..x_n at zeno_t
  if (m.status == sim::RunStatus::zeno_guard) {
    z = {true, z.detected ? std::min(z.t, m.fail_t) : m.fail_t, 0, "guard"};
    if (m.fail_state.size() >= zx.size()) std::copy_n(m.fail_state.begin(), zx.size(), zx.begin());
  } else if (z.detected) {
    // The state at the detection time: the run again with its trajectory (flagged runs only),
    // the last output row at or before zeno_t.
    const auto rr = sim::simulate_n(s, true);
    const auto& tr = rr.trajectory;
    if (!tr.t.empty() && tr.x.size() >= zx.size()) {
      const std::size_t k = zeno_row(tr.t, z.t);
      for (std::size_t i = 0; i < zx.size(); ++i) zx[i] = tr.x[i][k];
    }
  }
  SampleResult out;
  out.status = sim::to_string(m.status);
  // A run that stopped before its first sampling instant measured nothing past t = 0.
  for (int i = 0; i < m.n; ++i) out.metrics.push_back(m.margin_e[static_cast<std::size_t>(i)]);
  for (int i = 0; i < m.n; ++i) out.metrics.push_back(m.max_abs_e[static_cast<std::size_t>(i)]);
  const bool bands = ok;  // the bands are fractions of max|x_d| > 0 (x_d = sin t on every order-n example)
  out.metrics.insert(
      out.metrics.end(),
      {bands ? opt(m.band_5pct_s, never) : nan, bands ? opt(m.band_1pct_s, never) : nan,
       bands ? opt(m.band_05pct_s, never) : nan, opt(m.observer_settling_s, never), static_cast<double>(m.events),
       opt(m.min_inter_event_s, nan), m.max_abs_u, max_or_nan(m.max_abs_alpha), opt(m.min_abs_e1_at_sample, nan),
       static_cast<double>(m.e1_sign_changes), max_or_nan(m.worst_step_residual),
       std::isfinite(m.worst_eq57_residual) ? m.worst_eq57_residual : nan, m.t_final, z.detected ? 1.0 : 0.0,
       z.detected ? z.t : nan});
  out.metrics.insert(out.metrics.end(), zx.begin(), zx.end());
  return out;
}

Model make_sim_model_n(const sim::Scenario& base, const SampleSpace& space, const ZenoOptions& zeno) {
  space.validate();
  const int n = order_of(base);
  FTAUDIT_THROW_UNLESS(sim::is_order_n(base.example) && n >= 2, "example", sim::to_string(base.example),
                       "chain | motor-arm (the order-n loop)");
  Model m;
  int ie1 = -1, ie2 = -1;
  std::vector<std::pair<std::string, std::size_t>> higher, others;  // init.e3.. and scenario keys
  for (std::size_t k = 0; k < space.coords.size(); ++k) {
    const auto& name = space.coords[k].name;
    if (name == "e1")
      ie1 = static_cast<int>(k);
    else if (name == "e2")
      ie2 = static_cast<int>(k);
    else if (name.size() == 2 && name[0] == 'e' && name[1] >= '3' && name[1] <= '6')
      higher.emplace_back("init." + name, k);
    else
      others.emplace_back(name, k);
  }
  const bool errors = ie1 >= 0 || ie2 >= 0;
  if (errors) m.set_keys = {"init.x1", "init.x2"};
  for (const auto& h : higher) m.set_keys.push_back(h.first);
  for (const auto& o : others) m.set_keys.push_back(o.first);
  m.metric_names = order_n_metric_names(n);
  const auto law0 = sim::make_laws_n(base);
  const auto xd0 = [](const sim::Scenario& s) {
    return sim::Reference{s.reference.amplitude, s.reference.omega}.xd(0.0);
  };
  const double base_e1 = base.init.x1 - xd0(base);
  // alpha(i, t, x) reads x_1..x_n (only x_1..x_i matter): full-length states, the rest 0
  sim::BacksteppingN::Values x0{};
  x0[0] = base.init.x1, x0[1] = base.init.x2;
  const double base_e2 = base.init.x2 - law0.alpha(1, 0.0, x0.data());
  m.map = [=](const std::vector<double>& c) {
    sim::Scenario s = base;
    for (const auto& [name, k] : others) sim::set_value(s, name, format_number(c[k]));
    std::vector<double> out;
    if (errors) {
      const auto law = sim::make_laws_n(s);
      const double e1 = ie1 >= 0 ? c[static_cast<std::size_t>(ie1)] : base_e1;
      const double e2 = ie2 >= 0 ? c[static_cast<std::size_t>(ie2)] : base_e2;
      sim::BacksteppingN::Values x{};
      x[0] = xd0(s) + e1;
      out.push_back(x[0]);
      out.push_back(law.alpha(1, 0.0, x.data()) + e2);
    }
    for (const auto& h : higher) out.push_back(c[h.second]);
    for (const auto& o : others) out.push_back(c[o.second]);
    return out;
  };
  const auto keys = m.set_keys;
  const std::size_t n_metrics = m.metric_names.size();
  m.evaluate = [base, keys, zeno, n_metrics](const std::vector<double>& values) {
    sim::Scenario s = base;
    try {
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (keys[k] == "init.x2" && std::isnan(values[k]))
          throw InvalidParameter("init.x2", "undefined", "alpha_1(x1(0), 0) defined, i.e. e1(0) inside the barrier");
        sim::set_value(s, keys[k], format_number(values[k]));  // exactly what --replay does
      }
      sim::validate(s);
    } catch (const InvalidParameter& e) {
      SampleResult r;
      r.metrics.assign(n_metrics, std::nan(""));
      r.status = std::string("invalid_scenario:") + e.field();
      return r;
    }
    return metrics_of_n(s, sim::simulate_n(s, false), zeno);
  };
  return m;
}

}  // namespace ftaudit::montecarlo
