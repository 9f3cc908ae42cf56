#pragma once
// Decimal constants of the shared formulas (src/core/literal.hpp) on the rigorous types: an
// FTAUDIT_DECIMAL(T, 0.1) in src/model/example_formulas.hpp becomes ia::enclose_decimal("0.1"),
// the tightest double enclosure of the decimal 0.1 (a point iff the decimal is a double), not
// the double nearest it. Include this header before instantiating a formula on these types.
#include <string>
#include <unordered_map>

#include "lemmas/reach/taylor.hpp"
#include "src/core/literal.hpp"

namespace ftaudit {

namespace lemmas::reach {
/// enclose_decimal(decimal), memoised per thread (the formulas pass string literals).
inline const ia::Interval& enclosed_decimal(const char* decimal) {
  thread_local std::unordered_map<std::string, ia::Interval> cache;
  auto it = cache.find(decimal);
  if (it == cache.end()) it = cache.emplace(decimal, ia::enclose_decimal(decimal)).first;
  return it->second;
}
}  // namespace lemmas::reach

template <>
struct Literal<lemmas::ia::Interval> {
  static lemmas::ia::Interval make(double, const char* decimal) { return lemmas::reach::enclosed_decimal(decimal); }
};
template <int N>
struct Literal<lemmas::reach::Grad<N>> {
  static lemmas::reach::Grad<N> make(double, const char* decimal) { return lemmas::reach::enclosed_decimal(decimal); }
};
template <class C>
struct Literal<lemmas::reach::Taylor<C>> {
  static lemmas::reach::Taylor<C> make(double, const char* decimal) {
    return lemmas::reach::Taylor<C>(C(lemmas::reach::enclosed_decimal(decimal)));
  }
};

}  // namespace ftaudit
