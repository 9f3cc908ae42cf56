// Lemma 5 (Zhang et al., Actuators 2025, 14, 231, Section 2, citing [42]):
// for every v in R and tau > 0,
//     v tanh(v/tau) >= 0   and   0 <= |v| - v tanh(v/tau) <= 0.2785 tau.
// With x = v/tau the middle quantity is tau * |x| (1 - tanh|x|); its supremum
// over x is tau * c*, c* = max_{x>=0} x(1 - tanh x) ~ 0.278464 at x* ~ 0.6392,
// so 0.2785 is valid with a margin of only ~3.6e-5 and a constant of 0.2784
// is FALSE, but only in a window |x - x*| < ~0.012.
//
// Generators: tau over 13 decades; x = v/tau near the maximiser x* (steps of
// 10^-1 ... 10^-14), over 17 decades, and x = 0 (equality of the lower bound);
// v of both signs.
//
// Mutated twins (each must be refuted by the same property, see the tests):
//   lemma5_twin_0.2784:      0.2784 tau instead of 0.2785 tau (below c*);
//   lemma5_twin_tau_dropped: 0.2785 instead of 0.2785 tau;
//   lemma5_twin_lower_0.001: 0.001 tau <= |v| - v tanh(v/tau) (the gap
//                            vanishes as |v|/tau -> 0 and -> infinity).
// (Ids as in lemmas/proofs, where the same twin exists there.)
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>
#include <ostream>
#include <string>

#include "properties/support/generators.hpp"
#include "properties/support/property.hpp"

namespace ftaudit::props::lemma5 {
namespace {

struct Case {
  double upsilon;
  double tau;
  std::string region;
};

void showValue(const Case& c, std::ostream& os) {
  os.precision(17);
  os << "v = " << c.upsilon << ", tau = " << c.tau << " (v/tau = " << c.upsilon / c.tau << "; region: " << c.region
     << ")";
}

struct Claim {
  const char* id;
  const char* upper_constant;  // decimal c in  gap <= c * tau  (enclosed, never rounded)
  bool upper_scales_with_tau;  // false: gap <= c
  const char* lower_constant;  // decimal l in  l * tau <= gap
};

constexpr Claim kStated{"lemma5", "0.2785", true, "0"};
constexpr Claim kTwinConstant{"lemma5_twin_0.2784", "0.2784", true, "0"};
constexpr Claim kTwinTauDropped{"lemma5_twin_tau_dropped", "0.2785", false, "0"};
constexpr Claim kTwinLowerRaised{"lemma5_twin_lower_0.001", "0.2785", true, "0.001"};

/// Maximiser of x(1 - tanh x) on x >= 0 by Newton's method on the derivative
/// 1 - t - x(1 - t^2), t = tanh x (plain doubles: only the generators' centre,
/// never a result; the rigorous enclosure of c* is the prover's job).
double maximiser() {
  double x = 0.6;
  for (int i = 0; i < 30; ++i) {
    const double t = std::tanh(x);
    const double d1 = 1.0 - t - x * (1.0 - t * t);
    const double d2 = (1.0 - t * t) * (2.0 * x * t - 2.0);
    x -= d1 / d2;
  }
  return x;
}

struct Lemma {
  using Case = lemma5::Case;
  using Claim = lemma5::Claim;

  static rc::Gen<Case> cases() {
    static const double x_star = maximiser();
    return rc::gen::exec([] {
      double x = 0.0;
      const char* region = "";
      switch (*gen::mode({5, 4, 1})) {
        case 0:
          x = x_star + *gen::offset(1, 14);
          region = "v/tau near the maximiser";
          break;
        case 1:
          x = *gen::decades(-8, 8);
          region = "v/tau over 17 decades";
          break;
        default:
          x = 0.0;
          region = "v = 0";
          break;
      }
      const double tau = *gen::decades(-6, 6);
      const double s = *gen::sign();
      return Case{s * tau * x, tau, region};
    });
  }

  static std::vector<Comparison> compare(const Claim& claim, const Case& c) {
    const Interval v(c.upsilon);
    const Interval tau(c.tau);
    const Interval v_tanh = v * ia::tanh(v / tau);
    const Interval gap = boost::numeric::abs(v) - v_tanh;
    const Interval upper =
        ia::enclose_decimal(claim.upper_constant) * (claim.upper_scales_with_tau ? tau : Interval(1.0));
    const Interval lower = ia::enclose_decimal(claim.lower_constant) * tau;
    return {
        {"0 <= v tanh(v/tau)", Interval(0.0), v_tanh},
        {std::string(claim.lower_constant) + " tau <= |v| - v tanh(v/tau)", lower, gap},
        {"|v| - v tanh(v/tau) <= " + std::string(claim.upper_constant) + (claim.upper_scales_with_tau ? " tau" : ""),
         gap, upper},
    };
  }
};

/// The true-lemma runner applied to a false claim (reporting to a silent
/// listener so that the expected failure leaves no trace at exit).
void run_the_0_2784_twin_as_if_it_were_the_lemma() {
  SilentListener silent;
  expect_holds_reporting_to<Lemma>(kTwinConstant, 0.0, silent);
}

}  // namespace

TEST(PropertyMachinery, AFailingPropertyPrintsTheRcParamsLineThatReplaysIt) {
  EXPECT_NONFATAL_FAILURE(run_the_0_2784_twin_as_if_it_were_the_lemma(), "RC_PARAMS=\"");
  EXPECT_NONFATAL_FAILURE(run_the_0_2784_twin_as_if_it_were_the_lemma(), "reproduce=");
  EXPECT_NONFATAL_FAILURE(run_the_0_2784_twin_as_if_it_were_the_lemma(), "lemma5_twin_0.2784 is PROVED violated");
}

TEST(Lemma5, TheGapBetweenAbsVAndVTanhVOverTauLiesBetweenZeroAndPoint2785Tau) {
  expect_holds<Lemma>(kStated, 0.5, {"near the maximiser", "decades", "v = 0"});
}

TEST(Lemma5Twins, TheConstantPoint2784BelowTheSharpConstantIsRefutedNearTheMaximiser) {
  const double x_star = maximiser();
  expect_twin_refuted<Lemma>(
      kTwinConstant, kStated,
      [&](const Case& c) { return c.tau == 1.0 && std::abs(c.upsilon / c.tau - x_star) < 0.02; },
      "tau = 1 and v/tau within 0.02 of the maximiser");
}

TEST(Lemma5Twins, DroppingTauFromTheUpperBoundIsRefutedWithTauBelowTen) {
  expect_twin_refuted<Lemma>(
      kTwinTauDropped, kStated,
      [](const Case& c) { return c.tau > 1.0 && c.tau <= 10.0 && std::abs(c.upsilon) <= 10.0; },
      "1 < tau <= 10 and |v| <= 10");
}

TEST(Lemma5Twins, APositiveLowerBoundIsRefutedWhereVOverTauIsSmallOrLarge) {
  expect_twin_refuted<Lemma>(
      kTwinLowerRaised, kStated, [](const Case& c) { return c.tau == 1.0 && std::abs(c.upsilon) <= 10.0; },
      "tau = 1 and |v| <= 10");
}

}  // namespace ftaudit::props::lemma5
