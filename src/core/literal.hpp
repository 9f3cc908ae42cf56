#pragma once
// Decimal constants of generic formulas. A formula templated on its number type T writes a
// non-double constant such as 0.1 as FTAUDIT_DECIMAL(T, 0.1), which is
//   Literal<T>::make(0.1, "0.1"):
// the double nearest the decimal (exactly what T(0.1) gives) for every type that does not
// specialise Literal — double, Dual, Jet: bit for bit the numbers of T(0.1) — and, for the
// rigorous types of lemmas/ (intervals and interval Taylor series, lemmas/reach/literal.hpp),
// an enclosure of the decimal itself, which the nearest double is not.
namespace ftaudit {

template <class T>
struct Literal {
  static T make(double nearest, const char* /*decimal*/) { return T(nearest); }
};

}  // namespace ftaudit

/// The decimal literal x as a T (the same token gives the double and the text).
#define FTAUDIT_DECIMAL(T, x) (::ftaudit::Literal<T>::make(x, #x))
