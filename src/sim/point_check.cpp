#include "src/sim/point_check.hpp"

#include <cmath>
#include <cstdio>

namespace ftaudit::sim {

std::optional<Unusable> PointCheck::unusable(const double* y, int n, const Point& p, bool grid) const {
  (void)grid;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) return Unusable{"non-finite state", false};
  char buf[200];
  if (!b1_.inside(p.e1) || !b2_.inside(p.e2)) {
    std::snprintf(buf, sizeof buf, "state reached the barrier (e1 = %.17g, e2 = %.17g): Omega, V undefined", p.e1,
                  p.e2);
    return Unusable{buf, true};
  }
  if (!std::isfinite(p.varpi) || !std::isfinite(p.ubar) || !std::isfinite(p.alpha1_dot)) {
    std::snprintf(buf, sizeof buf, "non-finite control (alpha1' = %g, u_bar = %g, varpi = %g, e1 = %g)", p.alpha1_dot,
                  p.ubar, p.varpi, p.e1);
    return Unusable{buf, false};
  }
  return std::nullopt;
}

}  // namespace ftaudit::sim
