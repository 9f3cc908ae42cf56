// Lemma 4 (Zhang et al., Actuators 2025, 14, 231, Section 2, citing [41]):
// for every |eta| < 1 and every positive integer m,
//     log(1 / (1 - eta^(2m))) <= eta^(2m) / (1 - eta^(2m)).
// With s = eta^(2m) in [0, 1) this is -log(1 - s) <= s/(1 - s), an equality at
// s = 0 (both sides ~ s, gap ~ s^2/2) whose right side blows up as s -> 1.
//
// Generators: eta = +-k/1000 (generic), eta -> 0 over 160 decades (s
// underflows: both sides ~ 0, the enclosures overlap and nothing is claimed),
// eta -> +-1 as 1 - m 10^-e down to the last double below 1, eta = 0 (the
// equality); m from 1 to 64, and m up to 10^6.
//
// Mutated twins:
//   lemma4_twin_reversed:          s/(1 - s) <= log(1/(1 - s));
//   lemma4_twin_no_denominator:      log(1/(1 - s)) <= s.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "properties/support/generators.hpp"
#include "properties/support/property.hpp"

namespace ftaudit::props::lemma4 {
namespace {

struct Case {
  double eta;
  int m;
  std::string region;
};

void showValue(const Case& c, std::ostream& os) {
  os.precision(17);
  os << "eta = " << c.eta << ", m = " << c.m << " (region: " << c.region << ")";
}

enum class Form { stated, reversed, denominator_dropped };

struct Claim {
  const char* id;
  Form form;
};

constexpr Claim kStated{"lemma4", Form::stated};
constexpr Claim kTwinReversed{"lemma4_twin_reversed", Form::reversed};
constexpr Claim kTwinDenominatorDropped{"lemma4_twin_no_denominator", Form::denominator_dropped};

struct Lemma {
  using Case = lemma4::Case;
  using Claim = lemma4::Claim;

  static rc::Gen<Case> cases() {
    return rc::gen::exec([] {
      double magnitude = 0.0;
      std::string region;
      switch (*gen::mode({4, 3, 2, 1})) {
        case 0:
          magnitude = static_cast<double>(*gen::uniform_toward(1, 999, 500)) / 1000.0;
          region = "eta generic";
          break;
        case 1:  // down to the last double below 1
          magnitude = std::min(1.0 - *gen::decades(-16, -1), std::nextafter(1.0, 0.0));
          region = "eta -> 1";
          break;
        case 2:
          magnitude = *gen::decades(-160, -1);
          region = "eta -> 0";
          break;
        default:
          magnitude = 0.0;
          region = "eta = 0";
          break;
      }
      const bool large_m = *gen::one_in(8);
      const long m = large_m ? std::lround(*gen::decades(0, 5)) : *gen::uniform_toward(1, 64, 1);
      region += large_m ? ", m up to 1e6" : ", m <= 64";
      return Case{*gen::sign() * magnitude, static_cast<int>(m), region};
    });
  }

  static std::vector<Comparison> compare(const Claim& claim, const Case& c) {
    const Interval s = ia::powi(Interval(c.eta), 2 * c.m);
    const Interval one_minus_s = Interval(1.0) - s;
    if (!(one_minus_s.lower() > 0.0)) {
      // 1 - s is not separated from 0 by its enclosure: nothing can be decided.
      return {{"1 - eta^(2m) > 0 (not separated)", Interval::whole(), Interval::whole()}};
    }
    const Interval log_side = -ia::log(one_minus_s);  // log(1/(1-s))
    const Interval ratio = s / one_minus_s;
    switch (claim.form) {
      case Form::stated:
        return {{"log(1/(1-s)) <= s/(1-s)", log_side, ratio}};
      case Form::reversed:
        return {{"s/(1-s) <= log(1/(1-s))", ratio, log_side}};
      case Form::denominator_dropped:
        return {{"log(1/(1-s)) <= s", log_side, s}};
    }
    return {};
  }
};

}  // namespace

TEST(Lemma4, TheLogOfOneOverOneMinusEtaToTheTwoMIsAtMostTheRatioForAllEtaInsideTheUnitInterval) {
  // ~50% proved: where s = eta^(2m) < ~1e-15 (eta -> 0, large m) the gap
  // s^2/2 is below the enclosure width and the case is undecided.
  expect_holds<Lemma>(kStated, 0.3, {"eta generic", "eta -> 1", "eta -> 0", "eta = 0", "m up to 1e6"});
}

TEST(Lemma4Twins, TheReversedInequalityIsRefutedWithMEqualToOne) {
  expect_twin_refuted<Lemma>(
      kTwinReversed, kStated, [](const Case& c) { return c.m == 1; }, "m = 1");
}

TEST(Lemma4Twins, DroppingTheDenominatorIsRefutedWithMEqualToOne) {
  expect_twin_refuted<Lemma>(
      kTwinDenominatorDropped, kStated, [](const Case& c) { return c.m == 1; }, "m = 1");
}

}  // namespace ftaudit::props::lemma4
