#pragma once
// 256-bit MPFR reference evaluator, the yardstick of the enclosure tests
// (tests/lemmas/interval) and of the property tests (properties/lemmas).
//
// Mathematics: Real holds a 256-bit binary floating-point number; each function
// returns the correctly rounded (to nearest, 256 bits) value of exp, log, tanh, sin, cos,
// x^y, sign(x)|x|^p at double arguments, i.e. within 2^-255 relative error of
// the exact value, far below the 2^-53 resolution of the enclosures it checks.
// contains(X, r) is the exact comparison lower(X) <= r <= upper(X). For a
// 256-bit value r whose exact counterpart v is not a double, r and v lie on the
// same side of every double, except in the (astronomically rare) case that
// they straddle a double: contains() is then conservative in the direction of
// reporting a failure only if the enclosure misses r by more than 2^-255|r|;
// tests treat that as a failure (never a silent pass).
#include <mpfr.h>

#include <string>

#include "lemmas/interval/interval.hpp"

namespace ftaudit::lemmas::ref {

inline constexpr mpfr_prec_t kPrecision = 256;

/// RAII 256-bit MPFR number.
class Real {
 public:
  Real() {
    mpfr_init2(v_, kPrecision);
    mpfr_set_zero(v_, 1);
  }
  explicit Real(double d) {
    mpfr_init2(v_, kPrecision);
    mpfr_set_d(v_, d, MPFR_RNDN);
  }
  Real(const Real& o) {
    mpfr_init2(v_, kPrecision);
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Real& operator=(const Real& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Real() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  std::string str() const;  // 40 significant digits

 private:
  mpfr_t v_;
};

Real exp(double x);
Real log(double x);  // x > 0
Real tanh(double x);
Real sin(double x);
Real cos(double x);
Real pow(double x, double y);      // x >= 0
Real sig_pow(double x, double p);  // sign(x)|x|^p
Real decimal(const std::string& s);
Real ratio(long p, long q);

/// lower(X) <= r <= upper(X), compared exactly.
bool contains(const ia::Interval& x, const Real& r);

}  // namespace ftaudit::lemmas::ref
