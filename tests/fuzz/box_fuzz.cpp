// libFuzzer: the search box of `ftaudit falsify`. falsify has no option of its own for the
// box: it is the sweep's admissible space changed by `--range NAME=LO:HI|off` specs, checked
// by check_falsify_config, and the optimiser's points u in [0, 1]^d reach it through
// montecarlo::box_point (the shifted centre of falsify.hpp). Input: line 1 the optimiser's
// point (whitespace-separated numbers as strtod reads them; missing entries 0.5), then one
// --range spec per line, applied to falsify's default space (margin 0.01) of the numerical
// and robot-arm examples. For an accepted box: every sample of u and of DIRECT's first points
// (the centre and the centre +- 1/3 along each axis) is finite and inside [lo, hi]; the centre
// is not the middle of any range with lo < hi (the singular e1 = 0 of the symmetric e1 range);
// shifted_centre is monotone and onto [0, 1]; the scenario keys at the samples go through
// set_value and the scenario checks of tests/fuzz/fuzz_common.hpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "montecarlo/falsify.hpp"
#include "montecarlo/sim_model.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 4096) return 0;
  std::istringstream in{std::string(fuzz::as_text(data, size))};
  std::string first;
  std::getline(in, first);
  std::vector<double> u;
  {
    const char* p = first.c_str();
    for (char* end = nullptr; u.size() < 8; p = end) {
      const double v = std::strtod(p, &end);
      if (end == p) break;
      u.push_back(v);
    }
  }
  std::vector<std::string> specs;
  for (std::string line; std::getline(in, line) && specs.size() < 8;) specs.push_back(line);
  if (!(montecarlo::shifted_centre(0.0) == 0.0 && montecarlo::shifted_centre(1.0) == 1.0))
    fuzz::fail("shifted_centre is not onto [0, 1]");
  for (double a : u)
    if (std::isfinite(a) && a >= 0 && a <= 1) {
      const double g = montecarlo::shifted_centre(a);
      if (!(g >= 0 && g <= 1) || montecarlo::shifted_centre(std::fmin(1.0, a + 1e-3)) < g)
        fuzz::fail("shifted_centre not monotone in [0, 1] at " + std::to_string(a));
    }
  for (auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    fuzz::run_guarded([&] {
      sim::Scenario base = sim::default_scenario(ex);
      montecarlo::apply_sweep_defaults(base);
      montecarlo::FalsifyConfig fc;
      fc.space = montecarlo::admissible_space(base, 0.01);
      montecarlo::apply_ranges(fc.space, specs, base);
      montecarlo::check_falsify_config(fc);
      const std::size_t d = fc.space.dimension();
      std::vector<std::vector<double>> points;
      std::vector<double> mine(d, 0.5);
      for (std::size_t j = 0; j < d && j < u.size(); ++j) mine[j] = u[j];
      points.push_back(mine);
      points.emplace_back(d, 0.5);  // DIRECT's centre
      for (std::size_t j = 0; j < d; ++j)
        for (double step : {-1.0 / 3.0, 1.0 / 3.0}) {
          std::vector<double> p(d, 0.5);
          p[j] += step;
          points.push_back(p);
        }
      const auto keys = montecarlo::set_keys_for(fc.space);
      for (std::size_t k = 0; k < points.size(); ++k) {
        const auto x = montecarlo::box_point(fc.space, points[k]);
        if (x.size() != d) fuzz::fail("box_point returned the wrong dimension");
        for (std::size_t j = 0; j < d; ++j) {
          const auto& c = fc.space.coords[j];
          if (!std::isfinite(x[j]) || x[j] < c.lo || x[j] > c.hi)
            fuzz::fail("sample outside the box for " + c.name + ": " + std::to_string(x[j]));
          if (k == 1 && c.lo < c.hi && x[j] == c.lo + 0.5 * (c.hi - c.lo))
            fuzz::fail("DIRECT's centre is the middle of the range of " + c.name);
        }
        std::vector<std::string> names;
        std::vector<double> values;
        for (std::size_t j = 0; j < d; ++j)
          if (fc.space.coords[j].name != "e1" && fc.space.coords[j].name != "e2") {
            names.push_back(fc.space.coords[j].name);
            values.push_back(x[j]);
          }
        if (k < 2 && !names.empty()) fuzz::check_scenario(montecarlo::apply_overrides(base, names, values));
      }
      (void)keys;
    });
  }
  return 0;
}
