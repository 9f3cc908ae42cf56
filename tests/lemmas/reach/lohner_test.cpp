// Soundness suite of the validated integrator (lemmas/reach/lohner.hpp), in the manner of CAPD's
// and VNODE-LP's own tests: enclosures contain closed-form solutions, evaluated in 256-bit MPFR,
// at every step end (the new set) and at random instants inside each step (the whole-step
// range), from many seeded random initial boxes and step sizes; their widths are bounded on
// both sides (containment gives the lower side: the exact images of the box's corners are
// inside; the upper side is a stated multiple of the exact hull's width); and the mutated twins
// (remainder dropped, a-priori box not inflated, centre summed in round-to-nearest) each
// produce a containment failure on a case where the sound integrator has none.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <functional>
#include <random>

#include "lemmas/reach/lohner.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace reach = ftaudit::lemmas::reach;
using ia::Interval;

namespace {

/// 256-bit MPFR scalar, enough for closed forms evaluated at double inputs.
struct R {
  mpfr_t v;
  R(double d = 0.0) {
    mpfr_init2(v, 256);
    mpfr_set_d(v, d, MPFR_RNDN);
  }
  R(const R& o) {
    mpfr_init2(v, 256);
    mpfr_set(v, o.v, MPFR_RNDN);
  }
  R& operator=(const R& o) {
    mpfr_set(v, o.v, MPFR_RNDN);
    return *this;
  }
  ~R() { mpfr_clear(v); }
};
R op(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t), const R& a, const R& b) {
  R r;
  f(r.v, a.v, b.v, MPFR_RNDN);
  return r;
}
R operator+(const R& a, const R& b) {
  return op(&mpfr_add, a, b);
}
R operator-(const R& a, const R& b) {
  return op(&mpfr_sub, a, b);
}
R operator*(const R& a, const R& b) {
  return op(&mpfr_mul, a, b);
}
R operator/(const R& a, const R& b) {
  return op(&mpfr_div, a, b);
}
R fn(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), const R& a) {
  R r;
  f(r.v, a.v, MPFR_RNDN);
  return r;
}
bool contains(const Interval& x, const R& r) {
  return mpfr_cmp_d(r.v, x.lower()) >= 0 && mpfr_cmp_d(r.v, x.upper()) <= 0;
}

// ---- the systems: right-hand side (templated, as the closed loop's) and closed form ----

/// x1' = -x1 + x2, x2' = -2 x2 (non-normal linear system).
struct Linear {
  static constexpr int N = 2;
  template <class T>
  std::array<T, 2> operator()(const T&, const std::array<T, 2>& x) const {
    return {-x[0] + x[1], T(-2.0) * x[1]};
  }
  static std::array<R, 2> exact(double t, std::array<double, 2> x0) {
    const R e1 = fn(&mpfr_exp, R(-t)), e2 = fn(&mpfr_exp, R(-2.0 * t));  // -t, -2t exact doubles here
    const R a(x0[0]), b(x0[1]);
    return {e1 * (a + b) - b * e2, b * e2};
  }
};
/// Harmonic oscillator x1' = x2, x2' = -x1: a rotation (worst case for wrapping).
struct Oscillator {
  static constexpr int N = 2;
  template <class T>
  std::array<T, 2> operator()(const T&, const std::array<T, 2>& x) const {
    return {x[1], -x[0]};
  }
  static std::array<R, 2> exact(double t, std::array<double, 2> x0) {
    const R c = fn(&mpfr_cos, R(t)), s = fn(&mpfr_sin, R(t)), a(x0[0]), b(x0[1]);
    return {a * c + b * s, b * c - a * s};
  }
};
/// Logistic x' = x (1 - x): x(t) = x0 e^t / (1 - x0 + x0 e^t).
struct Logistic {
  static constexpr int N = 1;
  template <class T>
  std::array<T, 1> operator()(const T&, const std::array<T, 1>& x) const {
    return {x[0] * (T(1.0) - x[0])};
  }
  static std::array<R, 1> exact(double t, std::array<double, 1> x0) {
    const R e = fn(&mpfr_exp, R(t)), a(x0[0]);
    return {a * e / (R(1.0) - a + a * e)};
  }
};
/// Non-autonomous x' = -x + sin t: x(t) = (x0 + 1/2) e^-t + (sin t - cos t) / 2.
struct Forced {
  static constexpr int N = 1;
  template <class T>
  std::array<T, 1> operator()(const T& t, const std::array<T, 1>& x) const {
    using std::sin;
    return {-x[0] + sin(t)};
  }
  static std::array<R, 1> exact(double t, std::array<double, 1> x0) {
    const R half(0.5), e = fn(&mpfr_exp, R(-t));
    return {(R(x0[0]) + half) * e + (fn(&mpfr_sin, R(t)) - fn(&mpfr_cos, R(t))) * half};
  }
};

struct Outcome {
  int misses = 0;         // exact values outside an enclosure
  double max_excess = 0;  // max over steps j of width / ((1 + delta) exact hull width + j (h^p + 1e-15))
  int steps = 0;
};

/// Integrates Sys from the box c +- rho with n steps of size h; checks the end set against the
/// exact solutions from the box's corners, its centre and random points, and the whole-step range
/// against them at random instants of the step.
template <class Sys, class Policy = reach::Sound>
Outcome run(std::array<double, Sys::N> c, double rho, double h, int n, reach::LohnerOptions o, std::mt19937_64& g,
            double delta = 0.0) {
  constexpr int N = Sys::N;
  reach::Lohner<N, Policy> lohner(o);
  reach::IVec<N> box;
  for (int i = 0; i < N; ++i) box[i] = Interval(c[i] - rho, c[i] + rho);
  auto set = reach::LohnerSet<N>::box(box);
  // the sample points: corners, centre, two random points (exactly representable doubles)
  std::vector<std::array<double, N>> pts;
  for (int m = 0; m < (1 << N); ++m) {
    std::array<double, N> p;
    for (int i = 0; i < N; ++i) p[i] = (m >> i & 1) ? box[i].upper() : box[i].lower();
    pts.push_back(p);
  }
  pts.push_back(c);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    std::array<double, N> p;
    for (int i = 0; i < N; ++i) p[i] = box[i].lower() + unit(g) * (box[i].upper() - box[i].lower());
    pts.push_back(p);
  }
  Outcome out;
  for (int j = 0; j < n; ++j) {
    const double t = j * h;  // exact: h is a dyadic number in the tests
    const auto st = lohner.step(Sys{}, set, Interval(t), Interval(h));
    if (!st.ok) break;
    ++out.steps;
    const double s = unit(g) * h, t_end = (j + 1) * h;
    std::array<double, N> lo, hi;
    lo.fill(HUGE_VAL);
    hi.fill(-HUGE_VAL);
    for (const auto& p : pts) {
      const auto xe = Sys::exact(t_end, p);
      const auto xs = Sys::exact(t + s, p);
      for (int i = 0; i < N; ++i) {
        if (!contains(st.end[i], xe[i])) ++out.misses;
        if (!contains(st.whole[i], xs[i])) ++out.misses;
        const double v = mpfr_get_d(xe[i].v, MPFR_RNDN);
        lo[i] = std::min(lo[i], v);
        hi[i] = std::max(hi[i], v);
      }
    }
    // per step: the Lagrange remainder (|x_p| <= 1 for these systems) and 1e-15 of rounding
    const double per_step = (j + 1) * (std::pow(h, o.order) + 1e-15);
    for (int i = 0; i < N; ++i) {
      const double bound = (1.0 + delta) * (hi[i] - lo[i]) + per_step;
      out.max_excess = std::max(out.max_excess, ia::width(st.end[i]) / bound);
    }
  }
  return out;
}

const double kRadii[] = {0.0, 1e-9, 1e-5, 1e-2};
const double kSteps[] = {1.0 / 64, 1.0 / 32, 1.0 / 16, 1.0 / 8};

/// Width tolerance (the upper side; containment of the corners' images is the lower side): after
/// j steps each component is at most (1 + delta) times the exact hull's width plus j (h^p + 1e-15)
/// (the accumulated Lagrange remainders, |x_p| <= 1 on these systems, and rounding). delta is
/// the wrapping and mean-value overestimation: ~0 for linear systems under Lohner's QR, O(rho)
/// for nonlinear ones.
template <class Sys>
void soundness(double lo, double hi, double horizon, double delta) {
  std::mt19937_64 g(20250231 + Sys::N);
  std::uniform_real_distribution<double> centre(lo, hi);
  reach::LohnerOptions o;
  for (int trial = 0; trial < 24; ++trial) {
    std::array<double, Sys::N> c;
    for (double& v : c) v = centre(g);
    const double rho = kRadii[trial % 4], h = kSteps[(trial / 4) % 4];
    o.order = 6 + trial % 3 * 4;  // 6, 10, 14
    const int n = static_cast<int>(horizon / h);
    const Outcome r = run<Sys>(c, rho, h, n, o, g, delta);
    EXPECT_EQ(r.steps, n) << "trial " << trial << ": a-priori enclosure failed";
    EXPECT_EQ(r.misses, 0) << "trial " << trial;
    EXPECT_LE(r.max_excess, 1.0) << "trial " << trial << " rho " << rho << " h " << h << " p " << o.order;
  }
}

}  // namespace

TEST(LohnerSoundness, LinearSystemIsEnclosedWithoutWrapping) {
  soundness<Linear>(-2.0, 2.0, 4.0, 1e-3);
}
TEST(LohnerSoundness, HarmonicOscillatorIsEnclosedOverThreeTurns) {
  soundness<Oscillator>(-2.0, 2.0, 20.0, 1e-3);
}
TEST(LohnerSoundness, LogisticEquationIsEnclosed) {
  soundness<Logistic>(0.05, 0.95, 6.0, 0.2);
}
TEST(LohnerSoundness, NonAutonomousForcedEquationIsEnclosed) {
  soundness<Forced>(-1.0, 1.0, 6.0, 0.2);
}

// ---- mutated twins: each misses the exact solution where the sound integrator does not ----

TEST(LohnerTwins, DroppedRemainderMissesTheSolution) {
  reach::LohnerOptions o;
  o.order = 4;
  std::mt19937_64 g(1), g2(1);
  const Outcome sound = run<Logistic>({0.1}, 0.0, 1.0 / 8, 40, o, g);
  const Outcome twin = run<Logistic, reach::DropRemainder>({0.1}, 0.0, 1.0 / 8, 40, o, g2);
  EXPECT_EQ(sound.misses, 0);
  EXPECT_GT(twin.misses, 0);
}

TEST(LohnerTwins, UninflatedAprioriBoxMissesTheSolution) {
  reach::LohnerOptions o;
  std::mt19937_64 g(2), g2(2);
  const Outcome sound = run<Logistic>({0.1}, 1e-3, 1.0 / 8, 40, o, g);
  const Outcome twin = run<Logistic, reach::NoInflation>({0.1}, 1e-3, 1.0 / 8, 40, o, g2);
  EXPECT_EQ(sound.misses, 0);
  EXPECT_GT(twin.misses, 0);
}

TEST(LohnerTwins, CentreRoundedToNearestMissesTheSolution) {
  reach::LohnerOptions o;
  o.order = 16;
  int sound_misses = 0, twin_misses = 0;
  for (int trial = 0; trial < 4; ++trial) {
    std::mt19937_64 g(10 + trial), g2(10 + trial);
    const std::array<double, 2> c{0.3 + 0.1 * trial, -0.7};
    sound_misses += run<Oscillator>(c, 0.0, 1.0 / 16, 320, o, g).misses;
    twin_misses += run<Oscillator, reach::NearestCentre>(c, 0.0, 1.0 / 16, 320, o, g2).misses;
  }
  EXPECT_EQ(sound_misses, 0);
  EXPECT_GT(twin_misses, 0);
}
