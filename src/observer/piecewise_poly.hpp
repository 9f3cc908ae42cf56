#pragma once
// A function of time stored as one polynomial per accepted integration step:
//   step n >= 1:  p(t) = sum_k c_k^{(n)} (t - t_n)^k   on [t_{n-1}, t_n],
//   step 0:       the constant c_0^{(0)} at t = t_0,
// evaluated by Horner's rule at the step that holds t, found from a caller-owned cursor
// (queries mostly move forward by one step; otherwise a binary search of the step ends).
// ObserverTrack stores the FTDO's d~ (or s = sig^iota(d~)) this way.
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace ftaudit::sim {

class PiecewisePoly {
 public:
  /// Step 0: the constant c0 at t = t0 (discards any stored step).
  void start(double t0, double c0) {
    t_.assign(1, t0);
    off_.assign(1, 0);
    c_.assign(1, c0);
  }
  /// A step ending at t1 with the coefficients [first, last) (powers of t - t1).
  template <class It>
  void append(double t1, It first, It last) {
    off_.push_back(c_.size());
    c_.insert(c_.end(), first, last);
    t_.push_back(t1);
  }
  /// The same, one coefficient at a time: begin_step(), push_coefficient() per power,
  /// end_step(t1).
  void begin_step() { off_.push_back(c_.size()); }
  void push_coefficient(double c) { c_.push_back(c); }
  void end_step(double t1) { t_.push_back(t1); }

  bool empty() const { return t_.empty(); }
  /// The end of the last step.
  double back() const { return t_.back(); }
  /// Steps after step 0.
  long steps() const { return static_cast<long>(t_.size()) - 1; }
  /// The last step's coefficients.
  std::span<const double> last_coefficients() const {
    const std::size_t a = off_.back();
    return std::span<const double>(c_).subspan(a);
  }

  /// p(t) at the step n with t_{n-1} <= t <= t_n (n >= 1), or step 0 at t = t_0; cursor: the
  /// step of the previous query, updated.
  double eval(double t, std::size_t& cursor) const {
    const std::size_t N = t_.size();
    std::size_t n = std::min(cursor, N - 1);
    if (n + 1 < N && t > t_[n] && t <= t_[n + 1]) ++n;  // queries mostly move forward by one step
    if (!(n >= 1 && t_[n - 1] <= t && t <= t_[n])) {
      const auto it = std::lower_bound(t_.begin(), t_.end(), t);
      n = it == t_.end() ? N - 1 : static_cast<std::size_t>(it - t_.begin());
    }
    cursor = n;
    const std::size_t a = off_[n], b = n + 1 < N ? off_[n + 1] : c_.size();
    const double s = t - t_[n];
    double v = 0.0;
    for (std::size_t k = b; k-- > a;) v = v * s + c_[k];
    return v;
  }

 private:
  // step n: polynomial sum_k c_[off_[n] + k] (t - t_[n])^k, valid on [t_[n-1], t_[n]].
  std::vector<double> t_, c_;
  std::vector<std::size_t> off_;
};

}  // namespace ftaudit::sim
