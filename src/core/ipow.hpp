#pragma once
// Integer powers, generic over the number type (double, Dual, intervals).

namespace ftaudit {

/// x^n for a non-negative integer n by n products (the same rounding for every number type).
template <class T>
inline T ipow(const T& x, int n) {
  T y(1.0);
  for (int i = 0; i < n; ++i) y = y * x;
  return y;
}

}  // namespace ftaudit
