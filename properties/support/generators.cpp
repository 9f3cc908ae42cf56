// Generators of properties/support/generators.hpp.
#include "properties/support/generators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ftaudit::props::gen {

rc::Gen<long> uniform_toward(long lo, long hi, long target) {
  if (hi < lo || target < lo || target > hi) {
    throw std::invalid_argument("uniform_toward: need lo <= target <= hi");
  }
  return rc::Gen<long>([=](const rc::Random& random, int /*size*/) {
    rc::Random r(random);
    const auto span = static_cast<rc::Random::Number>(hi - lo) + 1;
    const long value = lo + static_cast<long>(r.next() % span);
    return rc::shrinkable::shrinkRecur(value, [=](long x) { return rc::shrink::towards<long>(x, target); });
  });
}

rc::Gen<double> sign() {
  return rc::gen::map(uniform_toward(0, 1, 0), [](long s) { return s == 0 ? 1.0 : -1.0; });
}

rc::Gen<bool> one_in(long den) {
  return rc::gen::map(uniform_toward(0, den - 1, 1 % den == 0 ? 0 : 1), [](long k) { return k == 0; });
}

rc::Gen<double> decades(int e_lo, int e_hi) {
  const long e_target = std::clamp(0, e_lo, e_hi);
  return rc::gen::exec([=] {
    const long k = *uniform_toward(1'000'000, 9'999'999, 1'000'000);
    const long e = *uniform_toward(e_lo, e_hi, e_target);
    return (static_cast<double>(k) * 1e-6) * std::pow(10.0, static_cast<double>(e));
  });
}

rc::Gen<double> offset(int e_lo, int e_hi) {
  return rc::gen::exec([=] {
    const long k = *uniform_toward(0, 9999, 0);
    const long e = *uniform_toward(e_lo, e_hi, e_lo);
    const double s = *sign();
    return s * (static_cast<double>(k) / 1000.0) * std::pow(10.0, -static_cast<double>(e));
  });
}

rc::Gen<int> mode(std::initializer_list<int> weights) {
  std::vector<int> cumulative;
  int total = 0;
  for (int w : weights) {
    total += w;
    cumulative.push_back(total);
  }
  if (total <= 0) throw std::invalid_argument("mode: weights must sum to a positive number");
  return rc::gen::map(uniform_toward(0, total - 1, 0), [cumulative](long k) {
    int i = 0;
    while (k >= cumulative[static_cast<std::size_t>(i)]) ++i;
    return i;
  });
}

}  // namespace ftaudit::props::gen
