#pragma once
// ScalarOps<ia::Interval>: the rigorous instance of the settling-time formulas
// (Lemma 1, Theorems 1-2 of Zhang et al., Actuators 2025, 14, 231). Every
// operation has the inclusion property: + - * / sqrt by Boost.Interval with
// outward hardware rounding, pow/exp/log MPFR-backed with directed rounding, and
// decimal constants enclosed (lemmas/interval/interval.hpp). min/max of intervals
// are the exact interval extensions [min(lo), min(hi)] and [max(lo), max(hi)].
#include <string>

#include "lemmas/bounds/scalar_ops.hpp"
#include "lemmas/interval/interval.hpp"

namespace ftaudit::lemmas::bounds {

template <>
struct ScalarOps<ia::Interval> {
  using I = ia::Interval;
  static I pow(const I& x, const I& y) { return ia::pow(x, y); }
  static I exp(const I& x) { return ia::exp(x); }
  static I log(const I& x) { return ia::log(x); }
  static I sqrt(const I& x) { return ia::sqrt(x); }
  static I min(const I& a, const I& b) { return boost::numeric::min(a, b); }
  static I max(const I& a, const I& b) { return boost::numeric::max(a, b); }
  static I ratio(long p, long q) { return ia::enclose_ratio(p, q); }
  static I decimal(const std::string& s) { return ia::enclose_decimal(s); }
};

}  // namespace ftaudit::lemmas::bounds
