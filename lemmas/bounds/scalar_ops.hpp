#pragma once
// Scalar operations the settling-time formulas are written against, so that one
// template serves three number types:
//   ia::Interval  rigorous enclosure (outward rounding, MPFR-backed pow/exp/log;
//                 lemmas/bounds/interval_ops.hpp),
//   double        quick, non-rigorous evaluation (never reported as proved),
//   an MPFR 256-bit reference (tests/lemmas/bounds/mpfr_number.hpp).
// A specialisation provides: pow(x, y) for x > 0, exp, log, sqrt, min, max,
// ratio(p, q) = p/q, and decimal("0.2785") = the decimal number (enclosed for an
// interval type).
#include <algorithm>
#include <cmath>
#include <string>

namespace ftaudit::lemmas::bounds {

template <class T>
struct ScalarOps;

template <>
struct ScalarOps<double> {
  static double pow(double x, double y) { return std::pow(x, y); }
  static double exp(double x) { return std::exp(x); }
  static double log(double x) { return std::log(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double min(double a, double b) { return std::min(a, b); }
  static double max(double a, double b) { return std::max(a, b); }
  static double ratio(long p, long q) { return static_cast<double>(p) / static_cast<double>(q); }
  static double decimal(const std::string& s) { return std::stod(s); }
};

}  // namespace ftaudit::lemmas::bounds
