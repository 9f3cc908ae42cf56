// montecarlo/sampler.cpp: the unit-cube points of every sampler.
#include "montecarlo/sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "src/core/error.hpp"

namespace mc = ftaudit::montecarlo;

TEST(Sampler, EveryPointLiesInTheUnitCubeAndDependsOnlyOnSeedAndIndex) {
  for (auto kind : {mc::SamplerKind::uniform, mc::SamplerKind::lhs, mc::SamplerKind::sobol}) {
    const mc::Sampler a(kind, 3, 500, 7), b(kind, 3, 500, 7), c(kind, 3, 500, 8);
    bool differs = false;
    for (std::uint64_t i = 0; i < 500; ++i) {
      const auto u = a.unit_point(i);
      EXPECT_EQ(u, b.unit_point(i));
      for (double x : u) {
        EXPECT_GE(x, 0.0);
        EXPECT_LT(x, 1.0);
      }
      differs |= (u != c.unit_point(i));
    }
    EXPECT_TRUE(differs) << mc::to_string(kind) << ": another seed must give other points";
  }
}

TEST(Sampler, LatinHypercubePutsExactlyOneSampleInEveryStratumOfEveryCoordinate) {
  const std::uint64_t n = 257;
  const mc::Sampler s(mc::SamplerKind::lhs, 4, n, 3);
  for (std::size_t j = 0; j < 4; ++j) {
    std::set<std::uint64_t> strata;
    for (std::uint64_t i = 0; i < n; ++i)
      strata.insert(static_cast<std::uint64_t>(std::floor(s.unit_point(i)[j] * static_cast<double>(n))));
    EXPECT_EQ(strata.size(), n);
  }
}

TEST(Sampler, SobolWithSeedZeroIsBoostsUnrotatedSequence) {
  const mc::Sampler s(mc::SamplerKind::sobol, 2, 4, 0);
  EXPECT_EQ(s.unit_point(0), (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(s.unit_point(1), (std::vector<double>{0.75, 0.25}));
  EXPECT_EQ(s.unit_point(2), (std::vector<double>{0.25, 0.75}));
}

TEST(Sampler, SobolFillsTheSquareMoreEvenlyThanUniform) {
  // Star discrepancy proxy: max deviation of the empirical CDF on a 16x16 grid.
  auto disc = [](mc::SamplerKind kind) {
    const std::uint64_t n = 1024;
    const mc::Sampler s(kind, 2, n, 11);
    std::vector<std::vector<double>> pts;
    for (std::uint64_t i = 0; i < n; ++i) pts.push_back(s.unit_point(i));
    double worst = 0;
    for (int a = 1; a <= 16; ++a)
      for (int b = 1; b <= 16; ++b) {
        const double x = a / 16.0, y = b / 16.0;
        const auto c = std::count_if(pts.begin(), pts.end(), [&](auto& p) { return p[0] < x && p[1] < y; });
        worst = std::max(worst, std::abs(static_cast<double>(c) / static_cast<double>(n) - x * y));
      }
    return worst;
  };
  EXPECT_LT(disc(mc::SamplerKind::sobol), disc(mc::SamplerKind::uniform));
}

TEST(Sampler, RejectsUnknownNamesAndBadRanges) {
  EXPECT_THROW(mc::parse_sampler("halton"), ftaudit::InvalidParameter);
  mc::SampleSpace sp;
  sp.coords = {{"e1", 1.0, -1.0}};
  EXPECT_THROW(sp.validate(), ftaudit::InvalidParameter);
  sp.coords = {{"e1", -1.0, 1.0}, {"e1", 0.0, 1.0}};
  EXPECT_THROW(sp.validate(), ftaudit::InvalidParameter);
}

// Latin hypercube sampling draws an independent permutation of the strata per coordinate: the
// strata of two coordinates are uncorrelated (Spearman's rho of n = 2000 independent
// permutations has standard deviation 1/sqrt(n - 1) = 0.022; |rho| < 0.1 is > 4 sigma), and no
// coordinate's strata follow the sample index. The twin: one permutation shared by every
// coordinate (rho = 1) or strata in index order must fail this.
TEST(Sampler, LatinHypercubeStrataAreIndependentAcrossCoordinatesAndOfTheIndex) {
  const std::uint64_t n = 2000;
  const std::size_t d = 3;
  const mc::Sampler s(mc::SamplerKind::lhs, d, n, 11);
  std::vector<std::vector<double>> strata(d, std::vector<double>(n));
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto u = s.unit_point(i);
    for (std::size_t j = 0; j < d; ++j) strata[j][i] = std::floor(u[j] * static_cast<double>(n));
  }
  auto rho = [&](const std::vector<double>& a, const std::vector<double>& b) {  // ranks are the strata
    const double m = (static_cast<double>(n) - 1.0) / 2.0;
    double sab = 0, saa = 0, sbb = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      sab += (a[i] - m) * (b[i] - m);
      saa += (a[i] - m) * (a[i] - m);
      sbb += (b[i] - m) * (b[i] - m);
    }
    return sab / std::sqrt(saa * sbb);
  };
  std::vector<double> index(n);
  for (std::uint64_t i = 0; i < n; ++i) index[i] = static_cast<double>(i);
  for (std::size_t j = 0; j < d; ++j) {
    EXPECT_LT(std::fabs(rho(strata[j], index)), 0.1) << "coordinate " << j << " follows the index";
    for (std::size_t k = j + 1; k < d; ++k)
      EXPECT_LT(std::fabs(rho(strata[j], strata[k])), 0.1) << "coordinates " << j << ", " << k;
  }
}
