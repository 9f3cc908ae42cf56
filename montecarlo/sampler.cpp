#include "montecarlo/sampler.hpp"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "src/core/enum_names.hpp"
#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

namespace {
constexpr EnumName<SamplerKind> kSamplerNames[] = {
    {"uniform", SamplerKind::uniform}, {"lhs", SamplerKind::lhs}, {"sobol", SamplerKind::sobol}};
}  // namespace

SamplerKind parse_sampler(std::string_view name) {
  if (const auto k = parse_name(kSamplerNames, name)) return *k;
  throw InvalidParameter("sampler", std::string(name), "uniform|lhs|sobol");
}

std::string to_string(SamplerKind kind) {
  return name_of(kSamplerNames, kind);
}

void SampleSpace::validate() const {
  std::set<std::string> seen;
  for (const auto& c : coords) {
    FTAUDIT_THROW_UNLESS(!c.name.empty(), "range.name", c.name, "non-empty");
    FTAUDIT_THROW_UNLESS(seen.insert(c.name).second, "range." + c.name, c.name, "each coordinate once");
    FTAUDIT_THROW_UNLESS(std::isfinite(c.lo) && std::isfinite(c.hi) && c.lo <= c.hi, "range." + c.name,
                         std::to_string(c.lo) + ":" + std::to_string(c.hi), "finite lo <= hi");
  }
}

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double unit_double(std::uint64_t x) noexcept {
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

double stream_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t j) noexcept {
  const std::uint64_t key = splitmix64(splitmix64(seed) ^ splitmix64(index + 0x632BE59BD9B4E019ULL));
  return unit_double(splitmix64(key + 0x9E3779B97F4A7C15ULL * (j + 1)));
}

Sampler::Sampler(SamplerKind kind, std::size_t dimension, std::uint64_t n, std::uint64_t seed)
    : kind_(kind), dim_(dimension), n_(n), seed_(seed) {
  FTAUDIT_THROW_UNLESS(n >= 1, "n", n, ">= 1");
  if (kind == SamplerKind::lhs) {
    // The permutations take 4 n d bytes; shards recompute them, so keep them small.
    FTAUDIT_THROW_UNLESS(n <= 20000000ULL && n * dimension <= 100000000ULL, "n", n,
                         "<= 2e7 and n * dimension <= 1e8 for lhs (use sobol for larger sweeps)");
    std::mt19937_64 rng(splitmix64(seed ^ 0x4C48534C48534C48ULL));
    perm_.resize(dim_);
    for (auto& p : perm_) {
      p.resize(n);
      std::iota(p.begin(), p.end(), 0U);
      for (std::uint64_t i = n - 1; i > 0; --i) {
        // Unbiased integer in [0, i] by rejection (std distributions are not
        // specified bit-for-bit across standard libraries).
        const std::uint64_t range = i + 1;
        const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
        std::uint64_t r;
        do {
          r = rng();
        } while (r >= limit);
        std::swap(p[i], p[r % range]);
      }
    }
  } else if (kind == SamplerKind::sobol) {
    FTAUDIT_THROW_UNLESS(dimension >= 1 && dimension <= 3667, "sampler.dimension", dimension, "1..3667 for sobol");
    shift_.assign(dim_, 0.0);
    if (seed != 0) {
      for (std::size_t j = 0; j < dim_; ++j) shift_[j] = stream_uniform(seed, ~std::uint64_t{0}, j);
    }
  }
}

std::vector<double> Sampler::unit_point(std::uint64_t index) const {
  FTAUDIT_THROW_UNLESS(index < n_, "index", index, "< n = " + std::to_string(n_));
  std::vector<double> u(dim_);
  switch (kind_) {
    case SamplerKind::uniform:
      for (std::size_t j = 0; j < dim_; ++j) u[j] = stream_uniform(seed_, index, j);
      break;
    case SamplerKind::lhs:
      for (std::size_t j = 0; j < dim_; ++j) {
        const double v = stream_uniform(seed_, index, j);
        u[j] = (static_cast<double>(perm_[j][index]) + v) / static_cast<double>(n_);
        if (u[j] >= 1.0) u[j] = std::nextafter(1.0, 0.0);
      }
      break;
    case SamplerKind::sobol: {
      boost::random::sobol gen(dim_);
      gen.seed(index);  // point `index` of the sequence (Boost starts after the origin)
      for (std::size_t j = 0; j < dim_; ++j) {
        const double x = static_cast<double>(gen() >> 11) * 0x1.0p-53;
        double s = x + shift_[j];
        if (s >= 1.0) s -= 1.0;
        u[j] = s;
      }
      break;
    }
  }
  return u;
}

std::vector<double> Sampler::point(const SampleSpace& space, std::uint64_t index) const {
  FTAUDIT_THROW_UNLESS(space.dimension() == dim_, "sampler.dimension", space.dimension(), std::to_string(dim_));
  auto u = unit_point(index);
  for (std::size_t j = 0; j < dim_; ++j) {
    const auto& c = space.coords[j];
    double x = c.lo + u[j] * (c.hi - c.lo);
    u[j] = std::clamp(x, c.lo, c.hi);
  }
  return u;
}

}  // namespace ftaudit::montecarlo
