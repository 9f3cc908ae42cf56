// Grid containment of the settling-time enclosures (Lemma 1, Theorems 1-2 of
// Zhang et al., Actuators 2025, 14, 231; lemmas/bounds): for a random box of
// parameters, the interval enclosure of each formula over the box contains the
// 256-bit MPFR value of the same formula at every point of a grid of the box
// (its corners, its centre and random interior points). The mutated twins (Lemma
// 1's exponents swapped; eq. 65's B = min k_i1) must be refuted: their enclosure,
// compared with the true formula's values, fails the same property.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "lemmas/bounds/interval_ops.hpp"
#include "lemmas/bounds/lemma1.hpp"
#include "lemmas/bounds/theorem1.hpp"
#include "lemmas/bounds/theorem2.hpp"
#include "tests/lemmas/bounds/mpfr_number.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

using ia::Interval;
using testing::Mp;

// One parameter: an interval [lo, hi] of doubles inside its admissible range.
struct Axis {
  double lo, hi;
};

// A box and its grid (corners over the widened axes, centre, interior points).
struct Box {
  std::vector<Axis> axes;
  std::vector<std::vector<double>> grid;
  Interval iv(std::size_t i) const { return Interval(axes[i].lo, axes[i].hi); }
};

// Generates an axis inside [a, b]: centre uniform, width a random fraction (often 0).
rc::Gen<Axis> axis(double a, double b) {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(0, 1000001), rc::gen::inRange(0, 4), rc::gen::inRange(0, 1001)),
                      [a, b](const std::tuple<int, int, int>& t) {
                        const double c = a + (b - a) * std::get<0>(t) / 1e6;
                        const double frac = std::get<1>(t) == 0 ? 0.0 : std::get<2>(t) / 1e4;
                        const double w = (b - a) * frac;
                        return Axis{std::max(a, c - w), std::min(b, c + w)};
                      });
}

rc::Gen<Box> box(const std::vector<std::pair<double, double>>& ranges) {
  std::vector<rc::Gen<Axis>> gens;
  for (const auto& [a, b] : ranges) gens.push_back(axis(a, b));
  return rc::gen::exec([gens] {
    Box bx;
    for (const auto& g : gens) bx.axes.push_back(*g);
    std::vector<std::size_t> wide;
    for (std::size_t i = 0; i < bx.axes.size(); ++i) {
      if (bx.axes[i].hi > bx.axes[i].lo && wide.size() < 6) wide.push_back(i);
    }
    std::vector<double> centre;
    for (const auto& a : bx.axes) centre.push_back(0.5 * a.lo + 0.5 * a.hi);
    bx.grid.push_back(centre);
    for (std::size_t mask = 0; mask < (std::size_t{1} << wide.size()); ++mask) {
      std::vector<double> p = centre;
      for (std::size_t j = 0; j < wide.size(); ++j) {
        const Axis& a = bx.axes[wide[j]];
        p[wide[j]] = (mask >> j) & 1U ? a.hi : a.lo;
      }
      bx.grid.push_back(p);
    }
    for (int k = 0; k < 4; ++k) {
      std::vector<double> p;
      for (const auto& a : bx.axes) {
        const int u = *rc::gen::inRange(0, 1001);
        p.push_back(std::min(a.hi, a.lo + (a.hi - a.lo) * u / 1000.0));
      }
      bx.grid.push_back(p);
    }
    return bx;
  });
}

// ---- Lemma 1: axes gamma1, gamma2, alpha, beta, vartheta, theta ----
const std::vector<std::pair<double, double>> kLemma1 = {{0.1, 50.0}, {0.1, 50.0}, {0.05, 0.95},
                                                        {1.05, 4.0}, {1e-4, 1.0}, {0.05, 0.95}};

template <class T>
std::vector<T> lemma1_values(const std::vector<T>& x, Lemma1Mutation m) {
  const Lemma1Constants<T> c{x[0], x[1], x[2], x[3]};
  return {lemma1_T(c, m), lemma1_practical_T(c, x[5], m), lemma1_residual_level(c, x[4], x[5], m)};
}

// ---- Theorem 1: axes kd, c1, c2, iota, varsigma, D1, eps, theta ----
const std::vector<std::pair<double, double>> kTheorem1 = {{1.0, 40.0}, {0.5, 5.0},  {0.5, 5.0}, {0.1, 0.9},
                                                          {1.1, 3.0},  {0.01, 2.0}, {0.1, 0.9}, {0.05, 0.95}};

template <class T>
std::vector<T> theorem1_values(const std::vector<T>& x) {
  const ObserverParams<T> p{x[0], x[1], x[2], x[3], x[4], x[5], x[6]};
  std::vector<T> out;
  for (Form f : {Form::printed, Form::corrected}) {
    out.push_back(theorem1_T1(p, x[7], f));
    out.push_back(theorem1_residual_level(p, x[7], f));
    out.push_back(theorem1_error_bound(p, x[7], f));
  }
  return out;
}

// ---- Theorem 2 (n = 2, r in {1, 2}): axes k11, k21, k12, k22, v, w, ka, kb, gmax,
// kappa, h, delta, dtilde, theta ----
const std::vector<std::pair<double, double>> kTheorem2 = {
    {0.5, 10.0}, {0.5, 10.0}, {0.5, 10.0}, {0.5, 10.0}, {0.1, 0.9},  {1.1, 3.0},  {0.5, 8.0},
    {0.5, 8.0},  {0.5, 3.0},  {0.1, 1.0},  {0.0, 1.0},  {0.1, 0.95}, {0.0, 0.01}, {0.05, 0.95}};

// Order n >= 3 (`ftaudit bounds --n`): steps 3..n carry step 2's gains, as bound_inputs does by default.
template <class T>
std::vector<T> theorem2_values(const std::vector<T>& x, int r, Theorem2Mutation m, int n = 2) {
  ControllerParams<T> p;
  p.n = n;
  p.r = r;
  p.k1 = {x[0], x[1]};
  p.k2 = {x[2], x[3]};
  for (int i = 3; i <= n; ++i) {
    p.k1.push_back(x[1]);
    p.k2.push_back(x[3]);
  }
  p.v = x[4];
  p.w = x[5];
  p.ka_n = x[6];
  p.kb_n = x[7];
  p.gn_max = x[8];
  p.kappa = x[9];
  p.h = x[10];
  p.barrier_frac = x[11];
  p.dtilde_bound = x[12];
  std::vector<T> out;
  for (Form f : {Form::printed, Form::corrected}) {
    out.push_back(theorem2_rho(p, f));
    out.push_back(theorem2_T(p, x[13], f, m));
    const T lvl = theorem2_residual_level(p, x[13], f, m);
    out.push_back(lvl);
    out.push_back(theorem2_error_bound(p.ka_n, r, lvl));
  }
  return out;
}

using Eval = std::function<std::vector<Interval>(const std::vector<Interval>&)>;
using Ref = std::function<std::vector<Mp>(const std::vector<Mp>&)>;

// max_success of RC_PARAMS (RapidCheck's default 100 when absent).
int expected_cases() {
  const char* p = std::getenv("RC_PARAMS");
  if (p == nullptr) return 100;
  const std::string s(p);
  const auto at = s.find("max_success=");
  return at == std::string::npos ? 100 : std::stoi(s.substr(at + 12));
}

// The property: every grid point's reference value lies in the box enclosure.
// `cases` counts the cases run (so a configuration that does not take effect is seen).
bool grid_contained(const std::vector<std::pair<double, double>>& ranges, const Eval& enclose, const Ref& reference,
                    const char* what, int* cases = nullptr) {
  return rc::check(what, [&] {
    if (cases != nullptr) ++*cases;
    const Box bx = *box(ranges);
    std::vector<Interval> ivs;
    for (std::size_t i = 0; i < bx.axes.size(); ++i) ivs.push_back(bx.iv(i));
    const std::vector<Interval> enc = enclose(ivs);
    for (const auto& p : bx.grid) {
      std::vector<Mp> xs;
      for (double d : p) xs.emplace_back(d);
      const std::vector<Mp> vals = reference(xs);
      RC_ASSERT(vals.size() == enc.size());
      for (std::size_t k = 0; k < vals.size(); ++k) {
        RC_ASSERT(std::isfinite(enc[k].lower()) || std::isinf(enc[k].lower()));
        if (!testing::contains(enc[k], vals[k])) {
          RC_FAIL("formula " + std::to_string(k) + ": " + ia::to_string(enc[k]) + " misses " +
                  std::to_string(vals[k].to_double()));
        }
      }
    }
  });
}

TEST(BoundsProperties, Lemma1EnclosuresOverABoxContainEveryGridPointValue) {
  int cases = 0;
  EXPECT_TRUE(grid_contained(
      kLemma1, [](const auto& x) { return lemma1_values<Interval>(x, Lemma1Mutation::none); },
      [](const auto& x) { return lemma1_values<Mp>(x, Lemma1Mutation::none); },
      "Lemma 1 enclosures contain every grid point value", &cases));
  EXPECT_GE(cases, expected_cases());
}

TEST(BoundsProperties, Theorem1EnclosuresOverABoxContainEveryGridPointValue) {
  int cases = 0;
  EXPECT_TRUE(grid_contained(
      kTheorem1, [](const auto& x) { return theorem1_values<Interval>(x); },
      [](const auto& x) { return theorem1_values<Mp>(x); }, "Theorem 1 enclosures contain every grid point value",
      &cases));
  EXPECT_GE(cases, expected_cases());
}

TEST(BoundsProperties, Theorem2EnclosuresOverABoxContainEveryGridPointValueForREqualOneAndTwo) {
  for (int r : {1, 2}) {
    int cases = 0;
    EXPECT_TRUE(grid_contained(
        kTheorem2, [r](const auto& x) { return theorem2_values<Interval>(x, r, Theorem2Mutation::none); },
        [r](const auto& x) { return theorem2_values<Mp>(x, r, Theorem2Mutation::none); },
        "Theorem 2 enclosures contain every grid point value", &cases))
        << "r = " << r;
    EXPECT_GE(cases, expected_cases());
  }
}

TEST(BoundsProperties, Theorem2EnclosuresAtOrderNContainEveryGridPointValue) {
  for (int n : {3, 8, 16}) {
    for (int r : {1, 2}) {
      EXPECT_TRUE(grid_contained(
          kTheorem2, [r, n](const auto& x) { return theorem2_values<Interval>(x, r, Theorem2Mutation::none, n); },
          [r, n](const auto& x) { return theorem2_values<Mp>(x, r, Theorem2Mutation::none, n); },
          "Theorem 2 at order n: enclosures contain every grid point value"))
          << "n = " << n << ", r = " << r;
    }
  }
}

TEST(BoundsProperties, TheTwinWithoutLemma3sNFactorOfTheorem2IsRefutedAtOrderN) {
  for (int n : {3, 16}) {
    EXPECT_FALSE(grid_contained(
        kTheorem2, [n](const auto& x) { return theorem2_values<Interval>(x, 1, Theorem2Mutation::drop_n_factor, n); },
        [n](const auto& x) { return theorem2_values<Mp>(x, 1, Theorem2Mutation::none, n); },
        "twin: Theorem 2 without n^((1-w)/2)"))
        << "n = " << n;
  }
}

TEST(BoundsProperties, TheSwappedExponentTwinOfLemma1IsRefuted) {
  EXPECT_FALSE(grid_contained(
      kLemma1, [](const auto& x) { return lemma1_values<Interval>(x, Lemma1Mutation::swap_exponents); },
      [](const auto& x) { return lemma1_values<Mp>(x, Lemma1Mutation::none); },
      "twin: Lemma 1 with swapped exponents"));
}

TEST(BoundsProperties, ThePrintedBEqualsMinKi1TwinOfTheorem2IsRefuted) {
  EXPECT_FALSE(grid_contained(
      kTheorem2, [](const auto& x) { return theorem2_values<Interval>(x, 1, Theorem2Mutation::b_from_k1); },
      [](const auto& x) { return theorem2_values<Mp>(x, 1, Theorem2Mutation::none); },
      "twin: Theorem 2 with B = min k_i1"));
}

}  // namespace
}  // namespace ftaudit::lemmas::bounds
