// 256-bit MPFR reference evaluator; see lemmas/interval/mpfr_ref.hpp.
#include "lemmas/interval/mpfr_ref.hpp"

#include <vector>

namespace ftaudit::lemmas::ref {

std::string Real::str() const {
  std::vector<char> buf(128);
  mpfr_snprintf(buf.data(), buf.size(), "%.40Rg", v_);
  return std::string(buf.data());
}

Real exp(double x) {
  Real r(x);
  mpfr_exp(r.get(), r.get(), MPFR_RNDN);
  return r;
}
Real log(double x) {
  Real r(x);
  mpfr_log(r.get(), r.get(), MPFR_RNDN);
  return r;
}
Real tanh(double x) {
  Real r(x);
  mpfr_tanh(r.get(), r.get(), MPFR_RNDN);
  return r;
}
Real sin(double x) {
  Real r(x);
  mpfr_sin(r.get(), r.get(), MPFR_RNDN);
  return r;
}
Real cos(double x) {
  Real r(x);
  mpfr_cos(r.get(), r.get(), MPFR_RNDN);
  return r;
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
