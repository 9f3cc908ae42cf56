#include "montecarlo/compare_sweep.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "montecarlo/compare_tuned.hpp"
#include "montecarlo/sampler.hpp"
#include "montecarlo/sim_model.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/simulate_baseline.hpp"

namespace ftaudit::montecarlo {
namespace {

/// The ranked metrics the sweep counts (lower is better; a band never entered loses).
constexpr const char* kSweepMetrics[] = {"band_1pct_s", "iae_e1", "rms_e1_5_20s", "max_abs_e1_after_1s"};

std::optional<double> value_of(const sim::CompareRecord& r, const std::string& m) {
  if (m == "band_1pct_s") return r.band_1pct_s;
  if (m == "iae_e1") return r.iae_e1;
  if (m == "rms_e1_5_20s") return r.rms_e1_5_20s;
  return r.max_abs_e1_after_1s;
}

sim::CompareRecord run_method(const std::string& method, const sim::Scenario& s) {
  if (sim::is_baseline(s.control.design)) return sim::compare_record(method, s, sim::simulate_baseline(s, true).run);
  sim::RunOptions o;
  o.record_trajectory = true;
  o.record_events = true;
  return sim::compare_record(method, s, sim::simulate(s, o));
}

}  // namespace

void check_sweep_compare_config(const SweepCompareConfig& c) {
  FTAUDIT_THROW_UNLESS(c.n >= 1 && c.n <= 100000, "--n", c.n, "1..100000");
  FTAUDIT_THROW_UNLESS(c.margin >= 0.0 && c.margin < 1.0, "margin", c.margin, "[0, 1)");
}

std::pair<double, double> wilson95(long wins, long n) {
  const double z = 1.959963984540054, nn = static_cast<double>(n), p = static_cast<double>(wins) / nn;
  const double d = 1.0 + z * z / nn, c = (p + z * z / (2.0 * nn)) / d;
  const double h = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / d;
  // The interval's ends at 0 and n wins are 0 and 1 exactly (the formula leaves rounding there).
  return {wins == 0 ? 0.0 : std::max(0.0, c - h), wins == n ? 1.0 : std::min(1.0, c + h)};
}

nlohmann::json sweep_compare(
    sim::Example ex, sim::Monitor m,
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& tuned,
    const SweepCompareConfig& c) {
  check_sweep_compare_config(c);
  const sim::Scenario prop0 = sim::documented_scenario("proposed", ex, m);
  const SampleSpace space = admissible_space(prop0, c.margin, 0.0, 0.0);
  const Sampler sampler(SamplerKind::sobol, space.dimension(), c.n, c.seed);
  const sim::VirtualLaw law = sim::make_law(prop0);
  struct Tally {
    std::map<std::string, long> wins, compared;
    long refused = 0, failed = 0;
  };
  std::vector<Tally> tally(tuned.size());
  long proposed_failed = 0;
  for (std::uint64_t i = 0; i < c.n; ++i) {
    // e1(0), e2(0) -> x1(0) = x_d(0) + e1(0), x2(0) = alpha_1(x1(0), 0) + e2(0) (the proposed alpha_1)
    const std::vector<double> e = sampler.point(space, i);
    sim::Scenario sp = prop0;
    sim::set_value(sp, "init.x1", format_lossless(law.ref.xd(0.0) + e[0]));
    sim::set_value(sp, "init.x2", format_lossless(law.alpha1(sp.init.x1, 0.0) + e[1]));
    const sim::CompareRecord rp = run_method("proposed", sp);
    if (rp.status != sim::RunStatus::ok) {
      ++proposed_failed;
      continue;
    }
    for (std::size_t b = 0; b < tuned.size(); ++b) {
      sim::Scenario sb;
      try {
        sb = tuned_scenario(tuned[b].first, ex, m, tuned[b].second);
        sim::set_value(sb, "init.x1", format_lossless(sp.init.x1));
        sim::set_value(sb, "init.x2", format_lossless(sp.init.x2));
        sim::validate(sb);
      } catch (const InvalidParameter&) {
        ++tally[b].refused;
        continue;
      }
      const sim::CompareRecord rb = run_method(tuned[b].first, sb);
      if (rb.status != sim::RunStatus::ok) {
        ++tally[b].failed;
        continue;
      }
      for (const char* metric : kSweepMetrics) {
        const auto vp = value_of(rp, metric), vb = value_of(rb, metric);
        if (!vp && !vb) continue;  // neither entered the band: no comparison
        ++tally[b].compared[metric];
        if (vp && (!vb || *vp < *vb)) ++tally[b].wins[metric];
      }
    }
  }
  nlohmann::json j;
  j["example"] = sim::to_string(ex);
  j["n"] = c.n;
  j["seed"] = c.seed;
  j["sampler"] = "sobol";
  j["margin"] = c.margin;
  j["proposed_failed"] = proposed_failed;
  nlohmann::json res = nlohmann::json::object();
  for (std::size_t b = 0; b < tuned.size(); ++b) {
    nlohmann::json e;
    e["refused_states"] = tally[b].refused;
    e["failed_runs"] = tally[b].failed;
    nlohmann::json gains = nlohmann::json::object();
    for (const auto& [k, v] : tuned[b].second) gains[k] = v;
    e["gains"] = gains;
    for (const char* metric : kSweepMetrics) {
      const long n = tally[b].compared[metric], w = tally[b].wins[metric];
      nlohmann::json r{{"proposed_wins", w}, {"compared", n}};
      if (n > 0) {
        const auto [lo, hi] = wilson95(w, n);
        r["win_rate"] = static_cast<double>(w) / static_cast<double>(n);
        r["ci95"] = {lo, hi};
      } else {
        r["win_rate"] = nullptr;
        r["ci95"] = nullptr;
      }
      e[metric] = r;
    }
    res[tuned[b].first] = e;
  }
  j["baselines"] = res;
  return j;
}

}  // namespace ftaudit::montecarlo
