#pragma once
// An append-only sequence of fixed-width tuples of doubles in bounded memory: the values a
// sweep's summary needs after the last row (percentiles, the settling-time trend fit) without
// keeping a vector proportional to n. Up to `buffer_tuples` tuples stay in memory; beyond that
// they are written, in order, to an anonymous file (O_TMPFILE in `dir`, unlinked from the
// start, so nothing is left behind by a kill) and read back sequentially.
//
// What it computes, exactly:
//  - for_each(f): f(const double* tuple) for every tuple in insertion order; a caller that sums
//    in this order gets the same bits as a loop over a vector.
//  - order_statistic(k, col): the k-th smallest (0-based) non-NaN value of column col, by
//    radix selection on the order-preserving 64-bit key of a double (4 passes of 16 bits,
//    O(2^16) memory); -0 sorts before +0, +-inf at the ends.
//  - percentile(q, col): Hyndman-Fan type 7 over the non-NaN values, the formula of
//    ftaudit::percentile_sorted (src/core/stats.hpp), so both give the same double.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace ftaudit::montecarlo {

namespace detail {
/// The anonymous spill file of one sequence (move-only; closed, and so freed, on destruction).
class SpillFile {
 public:
  SpillFile() = default;
  explicit SpillFile(const std::string& dir);
  SpillFile(SpillFile&& o) noexcept;
  SpillFile& operator=(SpillFile&& o) noexcept;
  SpillFile(const SpillFile&) = delete;
  SpillFile& operator=(const SpillFile&) = delete;
  ~SpillFile();
  bool open() const { return fd_ >= 0; }
  void append(const double* v, std::size_t count);
  /// Reads count doubles from byte offset; throws CommandFailed on a short read.
  void read(std::uint64_t offset, double* v, std::size_t count) const;

 private:
  int fd_ = -1;
  std::uint64_t end_ = 0;
};

std::uint64_t order_key(double v);
double from_order_key(std::uint64_t k);
}  // namespace detail

template <std::size_t W>
class Spill {
 public:
  using Tuple = std::array<double, W>;
  /// dir: where the spill file goes ("" = the system's temporary directory).
  explicit Spill(std::string dir = "", std::size_t buffer_tuples = std::size_t{1} << 16)
      : dir_(std::move(dir)), cap_(buffer_tuples == 0 ? 1 : buffer_tuples) {}

  void push(const Tuple& t) {
    buf_.push_back(t);
    ++size_;
    if (buf_.size() >= cap_) flush();
  }
  std::uint64_t size() const { return size_; }
  bool spilled() const { return file_.open(); }

  template <class F>
  void for_each(F&& f) const {
    const std::uint64_t on_file = size_ - buf_.size();
    std::vector<Tuple> chunk(static_cast<std::size_t>(std::min<std::uint64_t>(on_file, cap_)));
    for (std::uint64_t done = 0; done < on_file;) {
      const auto c = static_cast<std::size_t>(std::min<std::uint64_t>(on_file - done, chunk.size()));
      file_.read(done * sizeof(Tuple), chunk.front().data(), c * W);
      for (std::size_t k = 0; k < c; ++k) f(chunk[k].data());
      done += c;
    }
    for (const auto& t : buf_) f(t.data());
  }

  /// Number of non-NaN values of column col.
  std::uint64_t count(std::size_t col = 0) const {
    std::uint64_t m = 0;
    for_each([&](const double* t) { m += t[col] == t[col]; });
    return m;
  }

  /// k-th smallest non-NaN value of column col (k < count(col)).
  double order_statistic(std::uint64_t k, std::size_t col = 0) const {
    std::uint64_t prefix = 0;
    std::vector<std::uint64_t> hist(std::size_t{1} << 16);
    for (int shift = 48; shift >= 0; shift -= 16) {
      std::fill(hist.begin(), hist.end(), 0);
      const std::uint64_t high = shift == 48 ? 0 : ~std::uint64_t{0} << (shift + 16);
      for_each([&](const double* t) {
        if (t[col] != t[col]) return;
        const std::uint64_t key = detail::order_key(t[col]);
        if ((key & high) == prefix) ++hist[(key >> shift) & 0xffff];
      });
      std::size_t b = 0;
      while (k >= hist[b]) k -= hist[b++];
      prefix |= static_cast<std::uint64_t>(b) << shift;
    }
    return detail::from_order_key(prefix);
  }

  /// Type-7 percentile of the non-NaN values of column col (NaN when there is none).
  double percentile(double q, std::size_t col = 0) const {
    const std::uint64_t m = count(col);
    if (m == 0) return std::nan("");
    const double pos = q * static_cast<double>(m - 1);
    const auto k = static_cast<std::uint64_t>(std::floor(pos));
    if (k + 1 >= m) return order_statistic(m - 1, col);
    const double lo = order_statistic(k, col);
    const double w = pos - static_cast<double>(k);
    if (w == 0.0) return lo;
    const double hi = order_statistic(k + 1, col);
    if (!std::isfinite(hi)) return lo;
    return lo + w * (hi - lo);
  }

 private:
  void flush() {
    if (!file_.open()) file_ = detail::SpillFile(dir_);
    file_.append(buf_.front().data(), buf_.size() * W);
    buf_.clear();
  }
  std::string dir_;
  std::size_t cap_;
  std::vector<Tuple> buf_;
  std::uint64_t size_ = 0;
  detail::SpillFile file_;
};

}  // namespace ftaudit::montecarlo
