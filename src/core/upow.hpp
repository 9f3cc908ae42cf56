#pragma once
// a^p for a >= 0: the one power of every double-valued law (src/control/sigpow.hpp for the
// laws of order 2, the FTDO, the baselines; src/core/jet.hpp for the value of a series' power in
// the laws of order n), so that the same power gives the same bits in both.
#include <cmath>

namespace ftaudit {

/// a^p for a >= 0, with the exponents the paper's examples use (1/2, -1/2, 3/2, 1, 2, 3)
/// by sqrt and products (2-10x cheaper than pow; within 1.5 ulp of the exact value).
[[gnu::always_inline]] inline double upow(double a, double p) {
  if (p == 0.5) return std::sqrt(a);
  if (p == 1.5) return a * std::sqrt(a);
  if (p == -0.5) return 1.0 / std::sqrt(a);
  if (p == 1.0) return a;
  if (p == 2.0) return a * a;
  if (p == 3.0) return a * a * a;
  return std::pow(a, p);
}

}  // namespace ftaudit
