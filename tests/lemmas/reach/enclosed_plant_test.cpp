// Tests of the certified loop's enclosed plant (lemmas/reach/enclosed_plant.hpp): at random
// states and times, for both examples and for the truth's scales, PlantRhs over the point box
// contains the simulator's double right-hand side (src/model/plant.hpp) and is a few ulps wide;
// over a box it contains the simulator's values at points of the box; dist and ddot contain the
// simulator's lumped disturbance and its derivative. The twin: the arm's gravity term mgl moved
// by 1e-6 relative, whose enclosure must miss the simulator's value.
#include "lemmas/reach/enclosed_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "src/scenario/components.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace cl = ftaudit::lemmas::reach::closed_loop;
namespace sim = ftaudit::sim;
using I = ia::Interval;
using T = ftaudit::lemmas::reach::Taylor<I>;  // the type the loop's integrator calls PlantRhs on

namespace {

/// PlantRhs over the box (t, x1, x2, u), as order-0 series.
std::array<I, 3> rhs_over(const cl::PlantRhs& rhs, const I& t, const I& x1, const I& x2, const I& u) {
  const auto f = rhs(T(t), std::array<T, 3>{T(x1), T(x2), T(u)});
  return {f[0][0], f[1][0], f[2][0]};
}

bool in(double x, const I& X) {
  return X.lower() <= x && x <= X.upper();
}
/// The relative width of X against max(1, |x|).
double rel_width(const I& X, double x) {
  return ia::width(X) / std::max(1.0, std::fabs(x));
}

sim::Scenario scenario(sim::Example ex, bool mismatch) {
  sim::Scenario s = sim::default_scenario(ex);
  if (mismatch) {
    s.plant.f1_scale = 0.9;
    s.plant.g1_scale = 1.1;
    s.plant.f2_scale = 1.2;
    s.plant.g2_scale = 0.8;
  }
  return s;
}

/// The simulator's x1', x2' under the held u.
std::array<double, 2> simulator_rhs(const sim::Plant& p, double t, double x1, double x2, double u) {
  return {p.f1(x1) + p.g1(x1) * x2, p.f2(x1, x2) + p.g2(x1, x2) * u + p.d(t)};
}

struct Draw {
  std::mt19937_64 gen{20261224};
  std::uniform_real_distribution<double> x1{-1.5, 1.5}, x2{-8.0, 8.0}, u{-50.0, 50.0}, t{0.0, 20.0};
};

/// PlantRhs (of P) over point boxes at n random states against the simulator's truth: how many
/// miss it, the first miss, whether u' is ever other than 0, and the widest relative width.
struct PointCheck {
  int misses = 0, nonzero_u_rates = 0;
  std::string first_miss;
  double worst = 0.0;
};
PointCheck check_points(const cl::Params& P, const sim::Plant& truth, int n) {
  const cl::PlantRhs rhs{&P};
  Draw d;
  PointCheck c;
  for (int k = 0; k < n; ++k) {
    const double t = d.t(d.gen), x1 = d.x1(d.gen), x2 = d.x2(d.gen), u = d.u(d.gen);
    const auto f = rhs_over(rhs, I(t), I(x1), I(x2), I(u));
    const auto want = simulator_rhs(truth, t, x1, x2, u);
    if (!(in(want[0], f[0]) && in(want[1], f[1])) && c.misses++ == 0) {
      std::ostringstream os;
      os << "at t = " << t << ", x = (" << x1 << ", " << x2 << "), u = " << u << ": [" << f[1].lower() << ", "
         << f[1].upper() << "] vs " << want[1];
      c.first_miss = os.str();
    }
    c.nonzero_u_rates += f[2].lower() == 0.0 && f[2].upper() == 0.0 ? 0 : 1;
    c.worst = std::max({c.worst, rel_width(f[0], want[0]), rel_width(f[1], want[1])});
  }
  return c;
}

}  // namespace

TEST(EnclosedPlant, PointBoxesContainTheSimulatorsRightHandSideAndAreFewUlpsWide) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm})
    for (const bool mismatch : {false, true}) {
      const sim::Scenario s = scenario(ex, mismatch);
      const PointCheck c = check_points(cl::make_params(s), sim::true_plant(s), 2000);
      EXPECT_EQ(c.misses, 0) << sim::to_string(ex) << (mismatch ? " (scaled)" : "") << ", first " << c.first_miss;
      EXPECT_EQ(c.nonzero_u_rates, 0) << sim::to_string(ex);
      // the parameters are hulls of a double and its decimal: a few ulps of each term
      EXPECT_LT(c.worst, 1e-13) << sim::to_string(ex);
    }
}

TEST(EnclosedPlant, ABoxContainsTheSimulatorsValuesAtItsPoints) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    const sim::Scenario s = scenario(ex, true);
    const cl::Params P = cl::make_params(s);
    const sim::Plant truth = sim::true_plant(s);
    const cl::PlantRhs rhs{&P};
    Draw d;
    for (int k = 0; k < 200; ++k) {
      const double t = d.t(d.gen), x1 = d.x1(d.gen), x2 = d.x2(d.gen), u = d.u(d.gen), r = 1e-3;
      const auto f = rhs_over(rhs, I(t, t + r), I(x1, x1 + r), I(x2, x2 + r), I(u, u + r));
      for (int j = 0; j <= 4; ++j) {
        const double q = j / 4.0;
        const auto want = simulator_rhs(truth, t + q * r, x1 + q * r, x2 + (1 - q) * r, u + q * r);
        ASSERT_TRUE(in(want[0], f[0]) && in(want[1], f[1])) << sim::to_string(ex) << " at t = " << t;
      }
    }
  }
}

TEST(EnclosedPlant, TheDisturbanceAndItsDerivativeContainTheSimulators) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    const sim::Scenario s = sim::default_scenario(ex);
    const cl::Params P = cl::make_params(s);
    const sim::Plant truth = sim::true_plant(s);
    Draw d;
    for (int k = 0; k < 2000; ++k) {
      const double t = d.t(d.gen);
      const I D = cl::dist(P, I(t)), Dd = cl::ddot(P, I(t));
      ASSERT_TRUE(in(truth.d(t), D)) << sim::to_string(ex) << " d at t = " << t;
      ASSERT_TRUE(in(truth.ddot(t), Dd)) << sim::to_string(ex) << " d' at t = " << t;
      EXPECT_LT(rel_width(D, truth.d(t)), 1e-13);
      EXPECT_LT(rel_width(Dd, truth.ddot(t)), 1e-13);
    }
  }
}

TEST(EnclosedPlant, TwinAGravityTermMovedBy1e6RelativeMissesTheSimulator) {
  // the check above is sharp: an arm whose mgl is 1e-6 off gives an enclosure that the
  // simulator's value falls outside of at most states
  const sim::Scenario s = sim::default_scenario(sim::Example::robot_arm);
  sim::Scenario moved = s;
  moved.plant.mgl = s.plant.mgl * (1.0 + 1e-6);
  EXPECT_GT(check_points(cl::make_params(moved), sim::true_plant(s), 200).misses, 190);
}
