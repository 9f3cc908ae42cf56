// 256-bit MPFR reference evaluator; see lemmas/interval/mpfr_ref.hpp.
#include "lemmas/interval/mpfr_ref.hpp"

#include <vector>

namespace ftaudit::lemmas::ref {

std::string Real::str() const {
  std::vector<char> buf(128);
  mpfr_snprintf(buf.data(), buf.size(), "%.40Rg", v_);
  return std::string(buf.data());
}

namespace {
// r = f(x) in round-to-nearest at the working precision, for one of MPFR's unary functions.
Real unary(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), double x) {
  Real r(x);
  f(r.get(), r.get(), MPFR_RNDN);
  return r;
}
}  // namespace

Real exp(double x) {
  return unary(mpfr_exp, x);
}
Real log(double x) {
  return unary(mpfr_log, x);
}
Real tanh(double x) {
  return unary(mpfr_tanh, x);
}
Real sin(double x) {
  return unary(mpfr_sin, x);
}
Real cos(double x) {
  return unary(mpfr_cos, x);
}
Real pow(double x, double y) {
  Real r(x);
  const Real e(y);
  mpfr_pow(r.get(), r.get(), e.get(), MPFR_RNDN);
  return r;
}
Real sig_pow(double x, double p) {
  if (x == 0.0) return Real(0.0);
  Real r = pow(x < 0 ? -x : x, p);
  if (x < 0) mpfr_neg(r.get(), r.get(), MPFR_RNDN);
  return r;
}
Real decimal(const std::string& s) {
  Real r;
  mpfr_set_str(r.get(), s.c_str(), 10, MPFR_RNDN);
  return r;
}
Real ratio(long p, long q) {
  Real r;
  Real d;
  mpfr_set_si(r.get(), p, MPFR_RNDN);
  mpfr_set_si(d.get(), q, MPFR_RNDN);
  mpfr_div(r.get(), r.get(), d.get(), MPFR_RNDN);
  return r;
}

bool contains(const ia::Interval& x, const Real& r) {
  if (mpfr_nan_p(r.get())) return false;
  return mpfr_cmp_d(r.get(), x.lower()) >= 0 && mpfr_cmp_d(r.get(), x.upper()) <= 0;
}

}  // namespace ftaudit::lemmas::ref
