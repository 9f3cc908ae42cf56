#pragma once
// sin and cos of one argument for any number type T: the type's own sin_cos() where it has one
// (found by argument-dependent lookup; Jet: both series from one recurrence, src/core/jet.hpp),
// sin() and cos() otherwise (std:: for double). The values are those of sin(x) and cos(x).
#include <cmath>
#include <utility>

namespace ftaudit {

template <class T>
std::pair<T, T> sincos_of(const T& x) {
  if constexpr (requires { sin_cos(x); }) {
    return sin_cos(x);
  } else {
    using std::cos;
    using std::sin;
    return {sin(x), cos(x)};
  }
}

}  // namespace ftaudit
