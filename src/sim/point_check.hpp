#pragma once
// When a Point cannot be used and the run must stop there: a non-finite state, a state on or
// beyond a barrier (-ka_i < e_i < kb_i fails: Omega_i and V_i of eqs. 28-31 are undefined) or
// a non-finite control (alpha_1', u_bar, varpi). A mutated twin derives from PointCheck.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "src/sim/point.hpp"
#include "src/sim/run_failure.hpp"

namespace ftaudit::sim {

struct Unusable {
  std::string message;
  bool barrier;  // the state reached the barrier (constraints violated)
};

class PointCheck {
 public:
  explicit PointCheck(const VirtualLaw& law) {
    for (std::size_t k = 0; k < Point::kN; ++k) barriers_[k] = law.barrier(k);
  }
  virtual ~PointCheck() = default;
  /// Why p (at the full state y of n values; grid: an output-grid point) cannot be used.
  virtual std::optional<Unusable> unusable(const double* y, int n, const Point& p, bool grid) const;

 private:
  std::array<Barrier, Point::kN> barriers_{};  // of steps 1..n
};

}  // namespace ftaudit::sim

namespace ftaudit::sim {

/// check.unusable() as the loop acts on it: false, the run failed at t (a barrier hit noted).
inline bool accept_point(const PointCheck& check, RunFailure& failure, double t, const double* y, int n, const Point& p,
                         bool grid = false) {
  const auto bad = check.unusable(y, n, p, grid);
  if (!bad) return true;
  if (bad->barrier) failure.barrier_hit();
  failure.fail(RunStatus::non_finite, bad->message, t, y, n);
  return false;
}

}  // namespace ftaudit::sim
