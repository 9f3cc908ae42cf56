// Lemma 2 (Zhang et al., Actuators 2025, 14, 231, Section 2, citing [39]),
// Young's inequality with a weight: for x, y in R, q > 0, a > 1, b > 1 with
// 1/a + 1/b = 1,
//     x y <= (q^a / a) |x|^a + |y|^b / (b q^b).
// Equality iff x y >= 0 and |y| = q^a |x|^(a-1) (then both sides equal
// q^a |x|^a); there the enclosures overlap and nothing is claimed.
//
// The property evaluates b = a/(a-1) as an enclosure (b is not a double in
// general). Generators: the equality manifold y = sign(x) q^a |x|^(a-1), the
// same perturbed by a relative 10^-1 ... 10^-15, and generic x, y of both
// signs and zero; x, y over up to 13 decades, q over up to 7, a = 1 + m 10^e
// in (1.001, 11) (so b in (1.1, 1001)). Decade ranges shrink with the exponent
// so that every power stays below 1e150 (no overflow to infinity).
//
// Mutated twins:
//   lemma2_twin_half_weight:        q^a/(2a) instead of q^a/a;
//   lemma2_twin_exponent_a:         |y|^a/(a q^a) instead of |y|^b/(b q^b)
//                                   (true only for a = b = 2).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "properties/support/generators.hpp"
#include "properties/support/property.hpp"

namespace ftaudit::props::lemma2 {
namespace {

struct Case {
  double x;
  double y;
  double q;
  double a;
  std::string region;
};

void showValue(const Case& c, std::ostream& os) {
  os.precision(17);
  os << "x = " << c.x << ", y = " << c.y << ", q = " << c.q << ", a = " << c.a << " (region: " << c.region << ")";
}

enum class Form { stated, half_weight, swapped_exponents };

struct Claim {
  const char* id;
  Form form;
};

constexpr Claim kStated{"lemma2", Form::stated};
constexpr Claim kTwinHalfWeight{"lemma2_twin_half_weight", Form::half_weight};
constexpr Claim kTwinSwapped{"lemma2_twin_exponent_a", Form::swapped_exponents};

/// Largest decade exponent E such that (10^(E+1))^p <= 1e150, capped to `want`
/// and at least 0.
int decade_cap(double p, int want) {
  return std::clamp(static_cast<int>(150.0 / p) - 1, 0, want);
}

struct Lemma {
  using Case = lemma2::Case;
  using Claim = lemma2::Claim;

  static rc::Gen<Case> cases() {
    return rc::gen::exec([] {
      const double a = 1.0 + *gen::decades(-3, 0);
      const double b = a / (a - 1.0);  // for the ranges only
      const int mode = *gen::mode({3, 2, 3});
      if (mode == 2) {  // generic
        const int ex = decade_cap(a, 6), ey = decade_cap(b, 6), eq = decade_cap(std::max(a, b), 3);
        const double x = *gen::one_in(16) ? 0.0 : *gen::sign() * *gen::decades(-ex, ex);
        const double y = *gen::one_in(16) ? 0.0 : *gen::sign() * *gen::decades(-ey, ey);
        return Case{x, y, *gen::decades(-eq, eq), a, "generic"};
      }
      // Equality manifold: |y| = q^a |x|^(a-1) with y of the sign of x, so
      // |y|^b = q^(ab) |x|^a: bound q^(ab) and |x|^a.
      const int ex = decade_cap(a, 3), eq = decade_cap(a * b, 2);
      const double x = *gen::sign() * *gen::decades(-ex, ex);
      const double q = *gen::decades(-eq, eq);
      double y = std::copysign(std::pow(q, a) * std::pow(std::abs(x), a - 1.0), x);
      if (mode == 1) y *= 1.0 + *gen::offset(1, 15);
      return Case{x, y, q, a, mode == 1 ? "near the equality manifold" : "on the equality manifold"};
    });
  }

  static std::vector<Comparison> compare(const Claim& claim, const Case& c) {
    const Interval x(c.x), y(c.y), q(c.q), a(c.a);
    const Interval b = a / (a - Interval(1.0));
    const Interval ax = boost::numeric::abs(x), ay = boost::numeric::abs(y);
    const Interval lhs = x * y;
    switch (claim.form) {
      case Form::stated:
        return {{"x y <= (q^a/a)|x|^a + |y|^b/(b q^b)", lhs,
                 ia::pow(q, a) / a * ia::pow(ax, a) + ia::pow(ay, b) / (b * ia::pow(q, b))}};
      case Form::half_weight:
        return {{"x y <= (q^a/(2a))|x|^a + |y|^b/(b q^b)", lhs,
                 ia::pow(q, a) / (Interval(2.0) * a) * ia::pow(ax, a) + ia::pow(ay, b) / (b * ia::pow(q, b))}};
      case Form::swapped_exponents:
        return {{"x y <= (q^a/a)|x|^a + |y|^a/(a q^a)", lhs,
                 ia::pow(q, a) / a * ia::pow(ax, a) + ia::pow(ay, a) / (a * ia::pow(q, a))}};
    }
    return {};
  }
};

}  // namespace

TEST(Lemma2, TheProductXYIsAtMostTheWeightedYoungBoundForAllRealXYWeightsAndExponents) {
  expect_holds<Lemma>(kStated, 0.3, {"generic", "near the equality", "on the equality"});
}

TEST(Lemma2Twins, HalvingTheWeightOfTheXTermIsRefutedOnTheEqualityManifold) {
  expect_twin_refuted<Lemma>(
      kTwinHalfWeight, kStated,
      [](const Case& c) { return std::abs(c.x) <= 10.0 && std::abs(c.y) <= 100.0 && c.q >= 0.1 && c.q <= 10.0; },
      "|x| <= 10, |y| <= 100, 0.1 <= q <= 10");
}

TEST(Lemma2Twins, SwappingTheExponentsOfTheYTermIsRefutedAwayFromAEqualsTwo) {
  expect_twin_refuted<Lemma>(
      kTwinSwapped, kStated,
      [](const Case& c) {
        return std::abs(c.x) <= 1000.0 && std::abs(c.y) <= 1e4 && c.q >= 0.01 && c.q <= 100.0 && c.a != 2.0;
      },
      "|x| <= 1000, |y| <= 1e4, 0.01 <= q <= 100, a != 2 (near a = 2 the twin is nearly true, "
      "so the shrinker stops at a = 1.1 where it needs |x| or q away from 1)");
}

}  // namespace ftaudit::props::lemma2
