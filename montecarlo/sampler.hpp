#pragma once
// Samplers over a box-shaped sample space (Theorem 2's admissible initial set).
//
// A SampleSpace is a list of coordinates c_j in [lo_j, hi_j]. A sampler maps a
// sample index i (0 <= i < n) and a seed S to a point u(i) in the unit cube
// [0,1)^d, and the sample is c_j = lo_j + u_j (hi_j - lo_j). Every point is a
// pure function of (kind, seed, n, i): no state is shared between samples, so a
// sweep gives the same points whatever the thread count or the shard.
//   uniform: u_j = SplitMix64 stream seeded from (S, i), 53-bit mantissas.
//   lhs:     Latin hypercube, u_j = (pi_j(i) + v_j) / n with pi_j a permutation
//            of {0..n-1} drawn from S (Fisher-Yates, mt19937_64), v_j uniform
//            from (S, i): every one of the n strata of every coordinate holds
//            exactly one sample.
//   sobol:   Boost.Random's Sobol sequence, point i (Boost's sequence starts
//            after the origin: (1/2,...,1/2)), Cranley-Patterson rotated by a shift drawn from
//            S (u_j = frac(s_j + x_j)); seed 0 gives the unrotated sequence.
// The admissible set of Theorem 2 (e1(0) in (-k_a1, k_b1), e2(0) in (-k_a2, k_b2),
// with e2(0) = x2(0) - alpha1(0)) is open; callers shrink it by a margin.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ftaudit::montecarlo {

enum class SamplerKind { uniform, lhs, sobol };

/// "uniform" | "lhs" | "sobol"; throws InvalidParameter otherwise.
SamplerKind parse_sampler(std::string_view name);
std::string to_string(SamplerKind kind);

/// One coordinate of the sample space.
struct Coordinate {
  std::string name;  ///< e.g. "e1", "e2", "init.dhat", "disturbance.a1"
  double lo = 0.0;
  double hi = 0.0;
};

struct SampleSpace {
  std::vector<Coordinate> coords;
  std::size_t dimension() const noexcept { return coords.size(); }
  /// Throws InvalidParameter unless every range is finite with lo <= hi and
  /// the names are unique and non-empty.
  void validate() const;
};

/// SplitMix64 (Steele, Lea, Flood 2014): a counter-based, stateless mixer.
std::uint64_t splitmix64(std::uint64_t x) noexcept;
/// Uniform double in [0,1) from a 64-bit word (top 53 bits).
double unit_double(std::uint64_t x) noexcept;
/// The j-th uniform variate of the stream of (seed, index).
double stream_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t j) noexcept;

/// Generates unit-cube points for indices of a sweep of n samples. Thread-safe
/// (const) after construction.
class Sampler {
 public:
  Sampler(SamplerKind kind, std::size_t dimension, std::uint64_t n, std::uint64_t seed);
  /// u(i) in [0,1)^d; i < n.
  std::vector<double> unit_point(std::uint64_t index) const;
  /// lo + u (hi - lo), clamped into [lo, hi].
  std::vector<double> point(const SampleSpace& space, std::uint64_t index) const;
  SamplerKind kind() const noexcept { return kind_; }
  std::uint64_t n() const noexcept { return n_; }
  std::uint64_t seed() const noexcept { return seed_; }

 private:
  SamplerKind kind_;
  std::size_t dim_;
  std::uint64_t n_;
  std::uint64_t seed_;
  std::vector<std::vector<std::uint32_t>> perm_;  // lhs
  std::vector<double> shift_;                     // sobol
};

}  // namespace ftaudit::montecarlo
