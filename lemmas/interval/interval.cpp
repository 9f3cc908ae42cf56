// MPFR-backed rigorous enclosures; see lemmas/interval/interval.hpp for the
// mathematics and the domain policies.
#include "lemmas/interval/interval.hpp"

#include <mpfr.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "src/core/error.hpp"

namespace ftaudit::lemmas::ia {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Per-thread MPFR scratch variables (53-bit results, 64-bit exact integers).
struct Scratch {
  mpfr_t in1, in2, out, i64a, i64b;
  Scratch() {
    mpfr_inits2(53, in1, in2, out, static_cast<mpfr_ptr>(nullptr));
    mpfr_inits2(64, i64a, i64b, static_cast<mpfr_ptr>(nullptr));
  }
  ~Scratch() { mpfr_clears(in1, in2, out, i64a, i64b, static_cast<mpfr_ptr>(nullptr)); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

/// MPFR's conversions may use the FPU: run them in round-to-nearest whatever
/// the caller's mode, and restore the caller's mode afterwards.
class NearestMode {
 public:
  NearestMode() : old_(std::fegetround()) {
    if (old_ != FE_TONEAREST) std::fesetround(FE_TONEAREST);
  }
  ~NearestMode() {
    if (old_ != FE_TONEAREST) std::fesetround(old_);
  }
  NearestMode(const NearestMode&) = delete;
  NearestMode& operator=(const NearestMode&) = delete;

 private:
  int old_;
};

/// True when the 53-bit MPFR value v converts to a normal double exactly, so
/// that its double neighbours are its 53-bit neighbours.
bool exact_normal_double(mpfr_srcptr v) {
  if (!mpfr_regular_p(v)) return mpfr_zero_p(v) != 0;
  const mpfr_exp_t e = mpfr_get_exp(v);  // v = m * 2^e, 0.5 <= |m| < 1
  return e > -1020 && e < 1024;
}

/// Enclosure of a correctly rounded MPFR computation `f(out, rnd) -> ternary`.
/// Fast path: one call in RNDN; the ternary value says on which side of the
/// rounded result the exact value lies, so the other bound is the neighbour.
/// Otherwise (zero/inf/subnormal/overflow range) two directed calls.
template <class F>
Interval enclose(F&& f) {
  Scratch& s = scratch();
  const int t = f(s.out, MPFR_RNDN);
  if (mpfr_nan_p(s.out)) throw std::domain_error("ia: MPFR produced NaN");
  if (exact_normal_double(s.out) && !mpfr_zero_p(s.out)) {
    const double r = mpfr_get_d(s.out, MPFR_RNDN);
    if (t == 0) return Interval(r, r);
    if (t > 0) return Interval(std::nextafter(r, -kInf), r);
    return Interval(r, std::nextafter(r, kInf));
  }
  if (mpfr_zero_p(s.out) && t == 0) return Interval(0.0, 0.0);
  f(s.out, MPFR_RNDD);
  const double lo = mpfr_get_d(s.out, MPFR_RNDD);
  f(s.out, MPFR_RNDU);
  const double hi = mpfr_get_d(s.out, MPFR_RNDU);
  return Interval(lo, hi);
}

/// Lower (RNDD) or upper (RNDU) bound of a correctly rounded f at one point.
template <class F>
double bound(F&& f, mpfr_rnd_t rnd) {
  Scratch& s = scratch();
  f(s.out, rnd);
  if (mpfr_nan_p(s.out)) throw std::domain_error("ia: MPFR produced NaN");
  return mpfr_get_d(s.out, rnd);
}

using Fn1 = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

/// Enclosure of an increasing function over X: [f_down(lo), f_up(hi)].
Interval increasing(Fn1 fn, const Interval& x) {
  NearestMode nm;
  Scratch& s = scratch();
  auto at = [&](double v) {
    return [&s, fn, v](mpfr_ptr out, mpfr_rnd_t r) {
      mpfr_set_d(s.in1, v, MPFR_RNDN);  // exact: 53 bits
      return fn(out, s.in1, r);
    };
  };
  if (x.lower() == x.upper()) return enclose(at(x.lower()));
  const double lo = bound(at(x.lower()), MPFR_RNDD);
  const double hi = bound(at(x.upper()), MPFR_RNDU);
  return Interval(lo, hi);
}

/// Enclosure of x^y at one point (x >= 0).
Interval pow_point(double x, double y) {
  Scratch& s = scratch();
  return enclose([&s, x, y](mpfr_ptr out, mpfr_rnd_t r) {
    mpfr_set_d(s.in1, x, MPFR_RNDN);
    mpfr_set_d(s.in2, y, MPFR_RNDN);
    return mpfr_pow(out, s.in1, s.in2, r);
  });
}

/// Map a double to an integer that is monotone in the double's order.
std::int64_t ordered(double d) {
  std::int64_t i;
  std::memcpy(&i, &d, sizeof i);
  return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
}

/// Lower (RNDD) or upper (RNDU) bound of fn at the double v.
double point_bound(Fn1 fn, double v, mpfr_rnd_t rnd) {
  Scratch& s = scratch();
  return bound(
      [&s, fn, v](mpfr_ptr out, mpfr_rnd_t r) {
        mpfr_set_d(s.in1, v, MPFR_RNDN);  // exact: 53 bits
        return fn(out, s.in1, r);
      },
      rnd);
}

/// May X contain a point 2 pi (k + c) for an integer k? Decided on an outward enclosure
/// of X / (2 pi) - c, so "no" is certain and "yes" may be spurious (never the reverse).
bool may_contain_phase(const Interval& x, const Interval& c) {
  const Interval two_pi = Interval(2.0) * pi();
  const Interval q = x / two_pi - c;
  return std::floor(q.upper()) >= q.lower();
}

/// Range of sin (cos_shift = false) or cos (true) over a finite X of width < 2 pi.
/// sin has its maxima at 2 pi (k + 1/4), its minima at 2 pi (k + 3/4); cos at 2 pi k and
/// 2 pi (k + 1/2). Elsewhere the extrema over X are at its end points.
Interval trig(const Interval& x, bool cosine) {
  if (!std::isfinite(x.lower()) || !std::isfinite(x.upper())) return Interval(-1.0, 1.0);
  const Interval span = Interval(x.upper()) - Interval(x.lower());
  if (span.upper() >= (Interval(2.0) * pi()).lower()) return Interval(-1.0, 1.0);  // a full period, maybe
  NearestMode nm;
  const Fn1 fn = cosine ? &mpfr_cos : &mpfr_sin;
  Scratch& s = scratch();
  if (x.lower() == x.upper()) {
    const double v = x.lower();
    return enclose([&s, fn, v](mpfr_ptr out, mpfr_rnd_t r) {
      mpfr_set_d(s.in1, v, MPFR_RNDN);
      return fn(out, s.in1, r);
    });
  }
  double lo = std::min(point_bound(fn, x.lower(), MPFR_RNDD), point_bound(fn, x.upper(), MPFR_RNDD));
  double hi = std::max(point_bound(fn, x.lower(), MPFR_RNDU), point_bound(fn, x.upper(), MPFR_RNDU));
  const Interval max_phase = cosine ? Interval(0.0) : enclose_ratio(1, 4);
  const Interval min_phase = cosine ? Interval(0.5) : enclose_ratio(3, 4);
  if (may_contain_phase(x, max_phase)) hi = 1.0;
  if (may_contain_phase(x, min_phase)) lo = -1.0;
  return Interval(std::max(lo, -1.0), std::min(hi, 1.0));
}

}  // namespace

Interval sin(const Interval& x) {
  return trig(x, false);
}

Interval cos(const Interval& x) {
  return trig(x, true);
}

Interval exp(const Interval& x) {
  return increasing(&mpfr_exp, x);
}

Interval tanh(const Interval& x) {
  return increasing(&mpfr_tanh, x);
}

Interval log(const Interval& x) {
  if (!(x.upper() > 0.0)) throw std::domain_error("ia::log: interval entirely <= 0: " + to_string(x));
  if (x.lower() <= 0.0) {
    const Interval up = increasing(&mpfr_log, Interval(x.upper()));
    return Interval(-kInf, up.upper());
  }
  return increasing(&mpfr_log, x);
}

Interval pow(const Interval& x, const Interval& y) {
  if (x.lower() < 0.0) throw std::domain_error("ia::pow: base must be >= 0, got " + to_string(x));
  NearestMode nm;
  const double xs[2] = {x.lower(), x.upper()};
  const double ys[2] = {y.lower(), y.upper()};
  const int nx = x.lower() == x.upper() ? 1 : 2;
  const int ny = y.lower() == y.upper() ? 1 : 2;
  double lo = kInf, hi = -kInf;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Interval c = pow_point(xs[i], ys[j]);
      lo = std::min(lo, c.lower());
      hi = std::max(hi, c.upper());
    }
  }
  return Interval(lo, hi);
}

Interval sig_pow(const Interval& x, const Interval& p) {
  const bool has_zero = x.lower() <= 0.0 && x.upper() >= 0.0;
  if (has_zero && p.lower() < 0.0) {
    throw std::domain_error("ia::sig_pow: exponent must be >= 0 when 0 is in x, got " + to_string(p));
  }
  double lo = kInf, hi = -kInf;
  if (x.upper() > 0.0) {  // positive part
    const Interval r = pow(Interval(std::max(x.lower(), 0.0), x.upper()), p);
    lo = std::min(lo, r.lower());
    hi = std::max(hi, r.upper());
  }
  if (x.lower() < 0.0) {  // negative part, by oddness
    const Interval r = pow(Interval(std::max(-x.upper(), 0.0), -x.lower()), p);
    lo = std::min(lo, -r.upper());
    hi = std::max(hi, -r.lower());
  }
  if (has_zero) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  return Interval(lo, hi);
}

Interval powi(const Interval& x, int n) {
  return boost::numeric::pow(x, n);
}

Interval sqrt(const Interval& x) {
  if (x.upper() < 0.0) throw std::domain_error("ia::sqrt: interval entirely < 0: " + to_string(x));
  return boost::numeric::sqrt(x);
}

Interval enclose_decimal(std::string_view decimal) {
  const std::string str(decimal);
  const bool starts_ok = !str.empty() && (std::isdigit(static_cast<unsigned char>(str[0])) || str[0] == '-' ||
                                          str[0] == '+' || str[0] == '.');
  if (!starts_ok) throw InvalidParameter("decimal", "\"" + str + "\"", "a finite decimal number");
  NearestMode nm;
  Scratch& s = scratch();
  char* end = nullptr;
  mpfr_strtofr(s.out, str.c_str(), &end, 10, MPFR_RNDD);
  if (end != str.c_str() + str.size() || !mpfr_number_p(s.out)) {
    throw InvalidParameter("decimal", "\"" + str + "\"", "a finite decimal number");
  }
  const double lo = mpfr_get_d(s.out, MPFR_RNDD);
  mpfr_strtofr(s.out, str.c_str(), &end, 10, MPFR_RNDU);
  const double hi = mpfr_get_d(s.out, MPFR_RNDU);
  return Interval(lo, hi);
}

Interval enclose_ratio(long p, long q) {
  if (q == 0) throw InvalidParameter("q", "0", "a non-zero integer");
  NearestMode nm;
  Scratch& s = scratch();
  mpfr_set_si(s.i64a, p, MPFR_RNDN);  // exact: 64 bits
  mpfr_set_si(s.i64b, q, MPFR_RNDN);
  mpfr_div(s.out, s.i64a, s.i64b, MPFR_RNDD);
  const double lo = mpfr_get_d(s.out, MPFR_RNDD);
  mpfr_div(s.out, s.i64a, s.i64b, MPFR_RNDU);
  const double hi = mpfr_get_d(s.out, MPFR_RNDU);
  return Interval(lo, hi);
}

Interval pi() {
  NearestMode nm;
  Scratch& s = scratch();
  mpfr_const_pi(s.out, MPFR_RNDD);
  const double lo = mpfr_get_d(s.out, MPFR_RNDD);
  mpfr_const_pi(s.out, MPFR_RNDU);
  const double hi = mpfr_get_d(s.out, MPFR_RNDU);
  return Interval(lo, hi);
}

const Interval& checked(const Interval& x) {
  if (std::isnan(x.lower()) || std::isnan(x.upper())) {
    throw std::domain_error("ia: NaN bound in an interval result");
  }
  return x;
}

unsigned long long width_ulps(const Interval& x) {
  if (!std::isfinite(x.lower()) || !std::isfinite(x.upper())) {
    return std::numeric_limits<unsigned long long>::max();
  }
  const double lo = x.lower() == 0.0 ? 0.0 : x.lower();  // -0 and +0 are one point
  const double hi = x.upper() == 0.0 ? 0.0 : x.upper();
  return static_cast<unsigned long long>(ordered(hi)) - static_cast<unsigned long long>(ordered(lo));
}

std::string to_string(const Interval& x) {
  std::ostringstream os;
  os.precision(17);
  os << '[' << x.lower() << ", " << x.upper() << ']';
  return os.str();
}

namespace {

/// lower < exact < upper, with exact a 256-bit MPFR value.
bool strictly_encloses(const Interval& x, mpfr_srcptr exact) {
  return mpfr_cmp_d(exact, x.lower()) > 0 && mpfr_cmp_d(exact, x.upper()) < 0 && width_ulps(x) == 1;
}

}  // namespace

bool outward_rounding_self_test() {
  if (std::fegetround() != FE_TONEAREST) return false;
  // volatile: the compiler must not see the operands (no constant folding).
  volatile double v_one = 1.0, v_two = 2.0, v_three = 3.0, v_01 = 0.1, v_02 = 0.2;
  const double one = v_one, two = v_two, three = v_three, d01 = v_01, d02 = v_02;
  bool ok = true;
  mpfr_t e, a, b;
  mpfr_inits2(256, e, a, b, static_cast<mpfr_ptr>(nullptr));
  {
    NearestMode nm;
    // 1/3 and 2/3 (division), 0.1 + 0.2 (addition), 0.1 * 0.2 (multiplication),
    // 1 - 0.1 (subtraction), sqrt(2).
    mpfr_set_d(a, one, MPFR_RNDN);
    mpfr_set_d(b, three, MPFR_RNDN);
    mpfr_div(e, a, b, MPFR_RNDN);
    const Interval third = Interval(one) / Interval(three);
    ok = ok && strictly_encloses(third, e);
    ok = ok && strictly_encloses(Interval(-one) / Interval(three), (mpfr_neg(e, e, MPFR_RNDN), e));
    mpfr_set_d(a, two, MPFR_RNDN);
    mpfr_div(e, a, b, MPFR_RNDN);
    ok = ok && strictly_encloses(Interval(two) / Interval(three), e);
    mpfr_set_d(a, d01, MPFR_RNDN);
    mpfr_set_d(b, d02, MPFR_RNDN);
    mpfr_add(e, a, b, MPFR_RNDN);
    ok = ok && strictly_encloses(Interval(d01) + Interval(d02), e);
    mpfr_mul(e, a, b, MPFR_RNDN);
    ok = ok && strictly_encloses(Interval(d01) * Interval(d02), e);
    ok = ok && strictly_encloses(Interval(-d01) * Interval(d02), (mpfr_neg(e, e, MPFR_RNDN), e));
    mpfr_set_d(b, one, MPFR_RNDN);
    mpfr_sub(e, b, a, MPFR_RNDN);
    ok = ok && (mpfr_cmp_d(e, (Interval(one) - Interval(d01)).lower()) >= 0 &&
                mpfr_cmp_d(e, (Interval(one) - Interval(d01)).upper()) <= 0);
    mpfr_set_d(a, two, MPFR_RNDN);
    mpfr_sqrt(e, a, MPFR_RNDN);
    ok = ok && strictly_encloses(sqrt(Interval(two)), e);
    // Transcendentals against 256-bit values.
    mpfr_set_d(a, one, MPFR_RNDN);
    mpfr_exp(e, a, MPFR_RNDN);
    ok = ok && strictly_encloses(exp(Interval(one)), e);
    mpfr_tanh(e, a, MPFR_RNDN);
    ok = ok && strictly_encloses(tanh(Interval(one)), e);
    mpfr_set_d(a, two, MPFR_RNDN);
    mpfr_log(e, a, MPFR_RNDN);
    ok = ok && strictly_encloses(log(Interval(two)), e);
    mpfr_const_pi(e, MPFR_RNDN);
    ok = ok && strictly_encloses(pi(), e);
  }
  mpfr_clears(e, a, b, static_cast<mpfr_ptr>(nullptr));
  // The caller's mode is restored after interval operations.
  return ok && std::fegetround() == FE_TONEAREST;
}

}  // namespace ftaudit::lemmas::ia
