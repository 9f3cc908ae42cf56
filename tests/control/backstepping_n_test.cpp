#include "src/control/backstepping_n.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "src/control/trigger.hpp"
#include "src/scenario/components.hpp"

namespace ftaudit::sim {
namespace {

Scenario chain(int n, double sig_eps = 0.0) {
  Scenario s = default_scenario(Example::chain);
  s.plant.n = n;
  s.control.sig_eps = sig_eps;
  return s;
}

/// A state with errors e_i drawn inside 80 % of every barrier (x_i = alpha_{i-1} + e_i).
std::array<double, 6> random_state(const BacksteppingN& L, double t, std::mt19937_64& rng, double floor = 1e-3) {
  std::array<double, 6> x{};
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 1; i <= L.n(); ++i) {
    const Barrier& b = L.step(i).b;
    double e = u(rng);
    e = e > 0 ? e * b.kb : e * b.ka;
    if (std::fabs(e) < floor) e = e < 0 ? -floor : floor;  // away from the sig-power singularity at e = 0
    const double base = i == 1 ? std::sin(t) : L.alpha(i - 1, t, x.data());
    x[static_cast<std::size_t>(i - 1)] = base + e;
  }
  return x;
}

TEST(BacksteppingN, OrderTwoGivesTheLawsOfTheNumericalExampleToRounding) {
  const Scenario s = default_scenario(Example::numerical);
  const VirtualLaw V = make_law(s);
  const BacksteppingN L = make_laws_n(s);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 * k;
    const auto x = random_state(L, t, rng);
    const auto E = L.eval(t, x.data(), 0.05);
    const auto W = V.eval(t, x[0], x[1], 0.05);
    EXPECT_NEAR(E.alpha[0], W.alpha1, 1e-12 * (1 + std::fabs(W.alpha1)));
    EXPECT_NEAR(E.alpha_dot[0], W.alpha1_dot, 1e-10 * (1 + std::fabs(W.alpha1_dot)));
    EXPECT_NEAR(E.ubar, W.ubar, 1e-10 * (1 + std::fabs(W.ubar)));
  }
}

// alpha_i' along the flow against a 8th-order central difference of alpha_i(x + h x', t + h):
// the directional derivative along the vector field is the flow derivative, and alpha_i needs
// x_1..x_i only, whose derivatives do not involve u. States keep |e_j| >= 0.1 (alpha_i'
// grows like |e_1|^{r(v-1)-(i-1)} near e_1 = 0, where no fixed difference step is accurate);
// the best of the steps h = 1e-3 .. 1e-10 must agree to 1e-7 relative (x_{i+1}', hence the
// difference step that resolves alpha_i, scales with alpha_i, which reaches 1e7 at n = 4).
void expect_alpha_dot_matches_differences(const Scenario& s) {
  const BacksteppingN L = make_laws_n(s);
  const OrderNPlant& P = L.model();
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.2 * k;
    const auto x = random_state(L, t, rng, 0.1);
    const auto E = L.eval(t, x.data(), 0.0);
    std::array<double, 6> xdot{};
    for (int j = 1; j < L.n(); ++j)
      xdot[static_cast<std::size_t>(j - 1)] = P.f(j, x.data()) + P.g(j, x.data()) * x[static_cast<std::size_t>(j)];
    for (int i = 1; i < L.n(); ++i) {
      auto g = [&](double h) {
        std::array<double, 6> y = x;
        for (int j = 0; j < i; ++j) y[static_cast<std::size_t>(j)] += h * xdot[static_cast<std::size_t>(j)];
        return L.alpha(i, t + h, y.data());
      };
      const double a = E.alpha_dot[static_cast<std::size_t>(i - 1)];
      double rel = HUGE_VAL, fd = 0.0;
      for (double h : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
        const double q = (4.0 / 5.0 * (g(h) - g(-h)) - 1.0 / 5.0 * (g(2 * h) - g(-2 * h)) +
                          4.0 / 105.0 * (g(3 * h) - g(-3 * h)) - 1.0 / 280.0 * (g(4 * h) - g(-4 * h))) /
                         h;
        if (std::fabs(a - q) / (1.0 + std::fabs(a)) < rel) rel = std::fabs(a - q) / (1.0 + std::fabs(a)), fd = q;
      }
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-7) << "i = " << i << " t = " << t << " exact " << a << " fd " << fd;
    }
  }
  std::printf("alpha' vs central differences (n = %d): worst relative difference %.2g\n", L.n(), worst);
}

TEST(BacksteppingN, AlphaDotIsTheFlowDerivativeForNEqualsThreeAndFour) {
  expect_alpha_dot_matches_differences(chain(3));
  expect_alpha_dot_matches_differences(chain(4));
  expect_alpha_dot_matches_differences(default_scenario(Example::motor_arm));
}

// errors() reads series one order shorter than eval() (max(1, n - 2) against n - 1): its e_i
// must be eval()'s bit for bit, for every order, the motor-arm, the regularised laws and states
// near e_1 = 0 (where the higher coefficients, unused by e_n, are largest).
TEST(BacksteppingN, TheErrorsAloneAreTheErrorsOfTheFullEvaluationBitForBit) {
  std::vector<Scenario> cases;
  for (int n = 2; n <= 6; ++n) cases.push_back(chain(n)), cases.push_back(chain(n, 0.01));
  cases.push_back(default_scenario(Example::motor_arm));
  for (const Scenario& s : cases) {
    const BacksteppingN L = make_laws_n(s);
    std::mt19937_64 rng(5);
    for (int k = 0; k < 200; ++k) {
      const double t = 0.1 * k;
      const auto x = random_state(L, t, rng, k % 2 == 0 ? 1e-3 : 1e-9);
      const auto full = L.eval(t, x.data(), 0.05).e;
      const auto alone = L.errors(t, x.data());
      for (int i = 1; i <= L.n(); ++i) {
        const auto ki = static_cast<std::size_t>(i - 1);
        EXPECT_EQ(std::memcmp(&full[ki], &alone[ki], sizeof(double)), 0)
            << "n = " << L.n() << " i = " << i << " t = " << t << ": " << full[ki] << " against " << alone[ki];
      }
    }
  }
}

double worst_step(const BacksteppingN& L, const Scenario& s, int step) {
  std::mt19937_64 rng(3);
  const Trigger trig{s.trigger, s.control.r};
  double worst = -HUGE_VAL;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.05 * k;
    const auto x = random_state(L, t, rng);
    const double dhat = 0.3 * std::sin(0.1 * k), d = 0.1 * std::cos(0.3 * k);
    const auto E = L.eval(t, x.data(), dhat);
    if (step < L.n()) {
      worst = std::max(worst, L.step_residuals(E)[static_cast<std::size_t>(step - 1)]);
    } else {
      const auto kn = static_cast<std::size_t>(L.n() - 1);
      const Thresholds th = trig.thresholds(E.e[kn], 0.0);
      const double u = trig.varpi(E.e[kn], E.ubar, th.rho);  // eq. 50 holds with xi = 0
      worst = std::max(worst, L.last_step_residual(E, u, d, dhat, s.trigger.kappa, th.h));
    }
  }
  return worst;
}

TEST(BacksteppingN, EveryStepInequalityHoldsAtRandomStatesForNEqualsTwoToFour) {
  for (int n = 2; n <= 4; ++n) {
    const Scenario s = chain(n);
    const BacksteppingN L = make_laws_n(s);
    for (int i = 1; i <= n; ++i) EXPECT_LE(worst_step(L, s, i), 1e-9) << "n = " << n << ", step " << i;
  }
}

TEST(BacksteppingN, AFlippedCrossTermAtStepTwoViolatesItsInequality) {
  for (int n = 2; n <= 4; ++n) {
    const Scenario s = chain(n);
    BacksteppingN L = make_laws_n(s);
    L.set_cross_sign(2, +1.0);
    EXPECT_GT(worst_step(L, s, 2), 1e-3) << "n = " << n;
  }
}

// The opt-in regularisation (control.sig_eps, a departure from the paper).

TEST(BacksteppingN, AlphaDotIsTheFlowDerivativeUnderTheRegularisation) {
  expect_alpha_dot_matches_differences(chain(3, 0.01));
  expect_alpha_dot_matches_differences(chain(4, 0.01));
}

TEST(BacksteppingN, EveryStepInequalityHoldsUnderTheRegularisationForNEqualsTwoToFour) {
  for (int n = 2; n <= 4; ++n) {
    const Scenario s = chain(n, 0.05);
    const BacksteppingN L = make_laws_n(s);
    for (int i = 1; i <= n; ++i) EXPECT_LE(worst_step(L, s, i), 1e-9) << "n = " << n << ", step " << i;
  }
}

/// The order-2 chain at e1 = e2 = e (x1 = x_d + e, x2 = alpha_1 + e), where Young's inequality
/// of step 1 is tight and its residual is the decay term's alone.
double tight_step_one(const BacksteppingN& laws, const BacksteppingN& judge, double e) {
  const double t = 0.7;
  std::array<double, 6> x{std::sin(t) + e, 0.0, 0.0, 0.0, 0.0, 0.0};
  x[1] = laws.alpha(1, t, x.data()) + e;
  return judge.step_residuals(laws.eval(t, x.data(), 0.0))[0];
}

TEST(BacksteppingN, TheRegularisedLawsMeetTheirOwnDecayButNotThePapersNearZero) {
  const BacksteppingN reg = make_laws_n(chain(2, 0.05)), paper = make_laws_n(chain(2));
  for (double e : {1e-3, -1e-3, 1e-2}) {
    // The regularised decay k Omega^{(v+1)/2} e^{2r} (e^2 + eps^2)^{r(v-1)/2} is what the
    // regularised law delivers (to rounding) ...
    EXPECT_LE(tight_step_one(reg, reg, e), 1e-12) << "e = " << e;
    // ... and it is less than the paper's k Omega^{(v+1)/2} |e|^{r(v+1)}: judged by the
    // paper's inequality, the regularised law violates it (the departure is real).
    EXPECT_GT(tight_step_one(reg, paper, e), 1e-7) << "e = " << e;
    EXPECT_LE(tight_step_one(paper, paper, e), 1e-12) << "e = " << e;
  }
}

TEST(BacksteppingN, TheRegularisationBoundsTheHigherLawsWhereE1CrossesZero) {
  // At e1 = 1e-9 (n = 3) the paper's alpha_2' is of order |e1|^{r(v-1)-1} ~ 1e9; regularised
  // it stays of the order of the plant's scales.
  const double t = 0.3;
  auto at = [&](double eps) {
    const BacksteppingN L = make_laws_n(chain(3, eps));
    std::array<double, 6> x{std::sin(t) + 1e-9, 0.0, 0.0, 0.0, 0.0, 0.0};
    x[1] = L.alpha(1, t, x.data()) + 0.05;
    x[2] = L.alpha(2, t, x.data()) + 0.05;
    return L.eval(t, x.data(), 0.0);
  };
  const auto paper = at(0.0), reg = at(0.01);
  EXPECT_GT(std::fabs(paper.alpha_dot[1]), 1e8);
  EXPECT_LT(std::fabs(reg.alpha_dot[1]), 1e3);
  EXPECT_LT(std::fabs(reg.ubar), 1e3);
}

TEST(BacksteppingN, TheRegularisedLawsAreContinuousWhereE1ChangesSign) {
  // From a state with e1 = 0 and e_i = 0.05 above it, e1 moved to +-delta with x_2..x_n fixed
  // (what the flow carries through a crossing): across a continuous law the difference falls
  // with delta (by about 1000 from delta = 1e-6 to 1e-9; asserted: by more than 100). A jump,
  // such as the w-term's sig^2(e1) = e1 |e1| leaves in u of order 3 and in alpha_3 of order 4
  // when only the v-term is smoothed, keeps it.
  const double t = 0.3;
  for (int n : {3, 4}) {
    const BacksteppingN L = make_laws_n(chain(n, 0.01));
    std::array<double, 6> x0{std::sin(t), 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int i = 1; i < n; ++i) x0[static_cast<std::size_t>(i)] = L.alpha(i, t, x0.data()) + 0.05;
    auto across = [&](double delta, auto value) {
      auto side = [&](double e1) {
        std::array<double, 6> x = x0;
        x[0] = std::sin(t) + e1;
        return value(L.eval(t, x.data(), 0.0));
      };
      return std::fabs(side(delta) - side(-delta));
    };
    auto expect_continuous = [&](const char* what, auto value) {
      const double near = across(1e-9, value), far = across(1e-6, value);
      ASSERT_TRUE(std::isfinite(near) && std::isfinite(far)) << what << ", n = " << n;
      EXPECT_LT(near, far / 100.0) << what << ", n = " << n << ": " << near << " at 1e-9, " << far << " at 1e-6";
    };
    expect_continuous("u_bar", [](const BacksteppingN::Eval& E) { return E.ubar; });
    if (n >= 4) expect_continuous("alpha_3", [](const BacksteppingN::Eval& E) { return E.alpha[2]; });
  }
}

TEST(BacksteppingN, TheRegularisedLawsTendToThePapersAsEpsilonSquared) {
  // Away from e = 0 the regularisation changes |e|^{r(v-1)} by a relative
  // (1 + eps^2/e^2)^{r(v-1)/2} - 1 = O(eps^2): from eps = 1e-3 down, each decade of eps
  // divides u_bar's difference by about 100 (asserted: by more than 50).
  for (int n = 2; n <= 4; ++n) {
    const BacksteppingN paper = make_laws_n(chain(n));
    double prev = HUGE_VAL;
    for (double eps : {1e-3, 1e-4, 1e-5}) {
      const BacksteppingN reg = make_laws_n(chain(n, eps));
      std::mt19937_64 rng(5);
      double worst = 0.0;
      for (int k = 0; k < 50; ++k) {
        const double t = 0.3 * k;
        const auto x = random_state(paper, t, rng, 0.1);
        const auto P = paper.eval(t, x.data(), 0.0), R = reg.eval(t, x.data(), 0.0);
        worst = std::max(worst, std::fabs(P.ubar - R.ubar) / (1.0 + std::fabs(P.ubar)));
      }
      EXPECT_LT(worst, prev / 50.0) << "n = " << n << ", eps = " << eps;
      prev = worst;
    }
    EXPECT_LT(prev, 1e-5) << "n = " << n;
  }
}

}  // namespace
}  // namespace ftaudit::sim
