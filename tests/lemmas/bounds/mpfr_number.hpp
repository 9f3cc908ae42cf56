#pragma once
// Test-only 256-bit MPFR number with the operations of ScalarOps (lemmas/bounds/
// scalar_ops.hpp), so that the very templates that produce the enclosures also
// produce the reference value: each operation is correctly rounded to nearest at
// 256 bits (relative error <= 2^-256 per operation, ~1e-75 over a formula), far
// below the 1e-16 resolution of the double enclosures it is compared with.
#include <mpfr.h>

#include <string>

#include "lemmas/bounds/scalar_ops.hpp"
#include "lemmas/interval/interval.hpp"
#include "lemmas/interval/mpfr_ref.hpp"

namespace ftaudit::lemmas::bounds::testing {

class Mp {
 public:
  Mp() {
    init();
    mpfr_set_zero(v_, 1);
  }
  Mp(int x) {
    init();
    mpfr_set_si(v_, x, MPFR_RNDN);
  }  // NOLINT: implicit by design
  Mp(double x) {
    init();
    mpfr_set_d(v_, x, MPFR_RNDN);
  }  // NOLINT
  static Mp dec(const std::string& s) {
    Mp r;
    mpfr_set_str(r.v_, s.c_str(), 10, MPFR_RNDN);
    return r;
  }
  static Mp pi() {
    Mp r;
    mpfr_const_pi(r.v_, MPFR_RNDN);
    return r;
  }
  Mp(const Mp& o) {
    init();
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Mp& operator=(const Mp& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }

  friend Mp operator+(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_add(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator-(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_sub(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator*(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_mul(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator/(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_div(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator-(const Mp& a) {
    Mp r;
    mpfr_neg(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend bool operator<(const Mp& a, const Mp& b) { return mpfr_less_p(a.v_, b.v_) != 0; }

 private:
  void init() { mpfr_init2(v_, ref::kPrecision); }
  mpfr_t v_;
};

/// lower(X) <= r <= upper(X), exactly.
inline bool contains(const ia::Interval& x, const Mp& r) {
  ref::Real rr;
  mpfr_set(rr.get(), r.get(), MPFR_RNDN);
  return ref::contains(x, rr);
}

}  // namespace ftaudit::lemmas::bounds::testing

namespace ftaudit::lemmas::bounds {
template <>
struct ScalarOps<testing::Mp> {
  using M = testing::Mp;
  static M pow(const M& x, const M& y) {
    M r;
    mpfr_pow(r.get(), x.get(), y.get(), MPFR_RNDN);
    return r;
  }
  static M exp(const M& x) {
    M r;
    mpfr_exp(r.get(), x.get(), MPFR_RNDN);
    return r;
  }
  static M log(const M& x) {
    M r;
    mpfr_log(r.get(), x.get(), MPFR_RNDN);
    return r;
  }
  static M sqrt(const M& x) {
    M r;
    mpfr_sqrt(r.get(), x.get(), MPFR_RNDN);
    return r;
  }
  static M min(const M& a, const M& b) { return b < a ? b : a; }
  static M max(const M& a, const M& b) { return a < b ? b : a; }
  static M ratio(long p, long q) { return M(static_cast<int>(p)) / M(static_cast<int>(q)); }
  static M decimal(const std::string& s) { return M::dec(s); }
};
}  // namespace ftaudit::lemmas::bounds
