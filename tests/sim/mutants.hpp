#pragma once
// Mutated twins of a run's parts (RunParts, src/sim/simulate.hpp), for tests only: each
// replaces one component, so production code carries no test-only branch.
#include <memory>

#include "src/sim/point_check.hpp"
#include "src/sim/simulate.hpp"

namespace ftaudit::sim::mutants {

/// alpha_1 with +(2r-1)/(2r) g1 e1 instead of -: eq. 33 must fail.
inline RunParts flipped_alpha1_young_sign(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.law.young_sign = +1.0;
  return p;
}

/// u_bar with + (1/2r) Omega2^-1 Omega1 g1 e2: eq. 57 must fail.
inline RunParts flipped_ubar_cross_sign(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.law.cross_sign = +1.0;
  return p;
}

/// Output-grid points after t = 1 s are unusable: the run stops at the first (with
/// threads = 2, the grid worker's failure).
class UnusableGridPointAfter1s final : public PointCheck {
 public:
  using PointCheck::PointCheck;
  std::optional<Unusable> unusable(const double* y, int n, const Point& p, bool grid) const override {
    if (grid && p.t > 1.0) return Unusable{"an output-grid point after t = 1 s (mutant unusable_grid_point)", false};
    return PointCheck::unusable(y, n, p, grid);
  }
};
inline RunParts unusable_grid_point(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.check = std::make_shared<const UnusableGridPointAfter1s>(p.law);
  return p;
}

}  // namespace ftaudit::sim::mutants
