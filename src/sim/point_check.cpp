#include "src/sim/point_check.hpp"

#include <cmath>
#include <cstdio>

namespace ftaudit::sim {

std::optional<Unusable> PointCheck::unusable(const double* y, int n, const Point& p, bool grid) const {
  (void)grid;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) return Unusable{"non-finite state", false};
  char buf[200];
  for (std::size_t k = 0; k < Point::kN; ++k)
    if (!barriers_[k].inside(p.e[k]))
      return Unusable{"state reached the barrier (" + errors_text(p) + "): Omega, V undefined", true};
  const double a_dot = p.alpha_dot[Point::kN - 2];  // alpha_{n-1}', inside u_bar
  if (!std::isfinite(p.varpi) || !std::isfinite(p.ubar) || !std::isfinite(a_dot)) {
    std::snprintf(buf, sizeof buf, "non-finite control (alpha%zu' = %g, u_bar = %g, varpi = %g, e1 = %g)",
                  Point::kN - 1, a_dot, p.ubar, p.varpi, p.e[0]);
    return Unusable{buf, false};
  }
  return std::nullopt;
}

}  // namespace ftaudit::sim
