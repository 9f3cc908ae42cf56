// Lemma 3 (Zhang et al., Actuators 2025, 14, 231, Section 2, citing [40]):
// for xi_1, ..., xi_n >= 0,
//   (i)  sum xi_i^s1 >= (sum xi_i)^s1                  when 0 < s1 < 1,
//   (ii) sum xi_i^s2 >= n^(1 - s2) (sum xi_i)^s2       when s2 > 1.
// (The extraction reads (sum xi^s1)^(1/s1) >= sum xi and
// (sum xi^s2)^(1/s2) >= n^((1-s2)/s2) sum xi: the same statements raised to the
// power 1/s.) Equality: (i) when at most one xi is non-zero, (ii) when all xi
// are equal -- where the enclosures overlap and nothing is claimed.
//
// Generators: n from 1 to 96 (half of the cases n <= 8); xi generic over 13
// decades with zeros, exactly one non-zero, all equal, all equal but one
// perturbed by 10^-1 ... 10^-15, all zero, or all in one decade; s1 = k/1000,
// s1 -> 0 and s1 -> 1 over 9 decades; s2 -> 1 over 9 decades up to 11, and
// s2 = k/100 in (1, 10].
//
// Mutated twins:
//   lemma3_twin_concave_reversed:       sum xi^s1 <= (sum xi)^s1;
//   lemma3_twin_n_pow_sigma_minus_1:    n^(s2 - 1) instead of n^(1 - s2);
//   lemma3_twin_sigma1_bound_above_one: (i) claimed for 1 < s < 11.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "properties/support/generators.hpp"
#include "properties/support/property.hpp"

namespace ftaudit::props::lemma3 {
namespace {

struct Case {
  double sigma;
  std::vector<double> xi;
  std::string region;
};

void showValue(const Case& c, std::ostream& os) {
  os.precision(17);
  os << "sigma = " << c.sigma << ", n = " << c.xi.size() << ", xi = [";
  for (std::size_t i = 0; i < c.xi.size(); ++i) os << (i ? ", " : "") << c.xi[i];
  os << "] (region: " << c.region << ")";
}

enum class Form {
  sub_stated,       // sum xi^s >= (sum xi)^s
  sub_reversed,     // sum xi^s <= (sum xi)^s
  super_stated,     // sum xi^s >= n^(1-s) (sum xi)^s
  super_n_flipped,  // sum xi^s >= n^(s-1) (sum xi)^s
};

enum class Range { below_one, above_one };

struct Claim {
  const char* id;
  Form form;
  Range sigma_range;
};

constexpr Claim kStatedSub{"lemma3_sigma1", Form::sub_stated, Range::below_one};
constexpr Claim kStatedSuper{"lemma3_sigma2", Form::super_stated, Range::above_one};
constexpr Claim kTwinSubReversed{"lemma3_twin_concave_reversed", Form::sub_reversed, Range::below_one};
constexpr Claim kTwinNFlipped{"lemma3_twin_n_pow_sigma_minus_1", Form::super_n_flipped, Range::above_one};
constexpr Claim kTwinSubAboveOne{"lemma3_twin_sigma1_bound_above_one", Form::sub_stated, Range::above_one};

/// The xi vectors of every sigma range.
struct Xi {
  std::vector<double> xi;
  std::string region;
};

rc::Gen<Xi> xi_vectors() {
  return rc::gen::exec([] {
    const long n = *gen::one_in(2) ? *gen::uniform_toward(1, 96, 1) : *gen::uniform_toward(1, 8, 1);
    const auto size = static_cast<std::size_t>(n);
    std::vector<double> xi(size, 0.0);
    std::string region;
    switch (*gen::mode({4, 2, 2, 2, 1, 2})) {
      case 0:
        for (double& x : xi) x = *gen::one_in(8) ? 0.0 : *gen::decades(-6, 6);
        region = "xi generic";
        break;
      case 1:  // the equality of (i)
        xi[static_cast<std::size_t>(*gen::uniform_toward(0, n - 1, 0))] = *gen::decades(-6, 6);
        region = "xi one non-zero";
        break;
      case 2: {  // the equality of (ii)
        const double c = *gen::decades(-6, 6);
        for (double& x : xi) x = c;
        region = "xi all equal";
        break;
      }
      case 3: {
        const double c = *gen::decades(-6, 6);
        for (double& x : xi) x = c;
        const auto p = static_cast<std::size_t>(*gen::uniform_toward(0, n - 1, 0));
        xi[p] = c * (1.0 + *gen::offset(1, 15));
        region = "xi all equal but one perturbed";
        break;
      }
      case 4:
        region = "xi all zero";
        break;
      default: {
        const int e = static_cast<int>(*gen::uniform_toward(-6, 6, 0));
        for (double& x : xi) x = *gen::decades(e, e);
        region = "xi in one decade";
        break;
      }
    }
    region += n > 64 ? ", n > 64" : n == 1 ? ", n = 1" : ", 1 < n <= 64";
    return Xi{xi, region};
  });
}

struct Sigma {
  double value;
  const char* region;
};

rc::Gen<Sigma> sigmas(Range range) {
  if (range == Range::below_one) {
    return rc::gen::exec([] {
      switch (*gen::mode({2, 1, 1})) {
        case 0:
          return Sigma{static_cast<double>(*gen::uniform_toward(1, 999, 500)) / 1000.0, "sigma = k/1000"};
        case 1:
          return Sigma{*gen::decades(-9, -1), "sigma -> 0"};
        default:
          return Sigma{1.0 - *gen::decades(-9, -1), "sigma -> 1"};
      }
    });
  }
  return rc::gen::exec([] {
    switch (*gen::mode({1, 1})) {
      case 0:
        return Sigma{static_cast<double>(*gen::uniform_toward(101, 1000, 200)) / 100.0, "sigma = k/100"};
      default:
        return Sigma{1.0 + *gen::decades(-9, 0), "sigma -> 1"};  // up to 11
    }
  });
}

/// Shared by both ranges: the sigma range is part of the claim.
template <Range R>
struct LemmaIn {
  using Case = lemma3::Case;
  using Claim = lemma3::Claim;

  static rc::Gen<Case> cases() {
    return rc::gen::exec([] {
      const Sigma sigma = *sigmas(R);
      Xi xi = *xi_vectors();
      return Case{sigma.value, std::move(xi.xi), std::string(sigma.region) + "; " + xi.region};
    });
  }

  static std::vector<Comparison> compare(const Claim& claim, const Case& c) {
    if (claim.sigma_range != R) throw std::logic_error("claim evaluated on the wrong sigma range");
    const Interval sigma(c.sigma);
    Interval power_sum(0.0);
    Interval sum(0.0);
    for (const double x : c.xi) {
      if (x == 0.0) continue;  // 0^sigma = 0 for sigma > 0
      power_sum += ia::pow(Interval(x), sigma);
      sum += Interval(x);
    }
    const Interval sum_power = ia::pow(sum, sigma);
    const Interval n(static_cast<double>(c.xi.size()));
    switch (claim.form) {
      case Form::sub_stated:
        return {{"(sum xi)^s <= sum xi^s", sum_power, power_sum}};
      case Form::sub_reversed:
        return {{"sum xi^s <= (sum xi)^s", power_sum, sum_power}};
      case Form::super_stated:
        return {{"n^(1-s) (sum xi)^s <= sum xi^s", ia::pow(n, Interval(1.0) - sigma) * sum_power, power_sum}};
      case Form::super_n_flipped:
        return {{"n^(s-1) (sum xi)^s <= sum xi^s", ia::pow(n, sigma - Interval(1.0)) * sum_power, power_sum}};
    }
    return {};
  }
};

using SigmaBelowOne = LemmaIn<Range::below_one>;
using SigmaAboveOne = LemmaIn<Range::above_one>;

/// RapidCheck's greedy shrinker ends at n = 2 for most seeds and at n = 3..5
/// with every xi = 1 for a few (measured over 300 seeds).
bool is_small(const Case& c) {
  if (c.xi.size() > 5) return false;
  for (const double x : c.xi) {
    if (x < 0.0 || x > 10.0) return false;
  }
  return true;
}
constexpr const char* kSmall = "n <= 5 and every xi in [0, 10]";

}  // namespace

TEST(Lemma3, TheSumOfPowersBelowOneIsAtLeastThePowerOfTheSum) {
  expect_holds<SigmaBelowOne>(kStatedSub, 0.3,
                              {"sigma = k/1000", "sigma -> 0", "sigma -> 1", "xi generic", "xi one non-zero",
                               "xi all equal,", "perturbed", "xi all zero", "one decade", "n = 1", "n > 64"});
}

TEST(Lemma3, TheSumOfPowersAboveOneIsAtLeastNToTheOneMinusSigmaTimesThePowerOfTheSum) {
  expect_holds<SigmaAboveOne>(kStatedSuper, 0.3,
                              {"sigma = k/100", "sigma -> 1", "xi generic", "xi one non-zero", "xi all equal,",
                               "perturbed", "xi all zero", "one decade", "n = 1", "n > 64"});
}

TEST(Lemma3Twins, TheReversedInequalityForSigmaBelowOneIsRefutedWithAFewTerms) {
  expect_twin_refuted<SigmaBelowOne>(kTwinSubReversed, kStatedSub, is_small, kSmall);
}

TEST(Lemma3Twins, TheFlippedExponentOfNIsRefutedWithAFewTerms) {
  expect_twin_refuted<SigmaAboveOne>(kTwinNFlipped, kStatedSuper, is_small, kSmall);
}

TEST(Lemma3Twins, ThePartOneBoundClaimedForSigmaAboveOneIsRefutedWithAFewTerms) {
  expect_twin_refuted<SigmaAboveOne>(kTwinSubAboveOne, kStatedSuper, is_small, kSmall);
}

}  // namespace ftaudit::props::lemma3
