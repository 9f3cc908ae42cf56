#pragma once
// Switch-aware root location on one step's interpolant, as CVODE does it: the root functions
// g_i (i < nr) are known at the step's ends a and b; a sign change of g_i in its allowed
// direction (+1: up, -1: down, 0: either) is bracketed and narrowed by TOMS 748 (Boost.Math,
// Alefeld-Potra-Shi) to ttol, and the root returned is the final bracket's right end (where
// g_i has crossed). The earliest root over all i is returned, with every g_i whose root lies
// within ttol of it.
//
// Switching functions (the components nr .. nr + nw - 1 of g): the system promises that a
// root function jumps only where a switching function changes sign. If TOMS 748 has not
// converged after kSmoothEvals evaluations and a switch changes sign on what is left of the
// bracket, the switch's zero is located (a continuous function) and g_i's root is before it
// (g_i crosses on [l, switch)), at it (g_i jumps across) or after it (the search goes on from
// there), instead of TOMS 748 bisecting the jump.
//
// g is given by the caller as eval(t, g) (false: the system failed); the values at the
// instants evaluated during one search are remembered, so the ends of a TOMS 748 bracket are
// looked up, not evaluated again.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <boost/math/tools/roots.hpp>

namespace ftaudit::sim {

class SwitchAwareRootLocator {
 public:
  static constexpr std::size_t kMaxFunctions = 12;
  using G = std::array<double, kMaxFunctions>;  // root-function values, then the switching functions'

  SwitchAwareRootLocator(std::vector<int> directions, std::size_t switches)
      : dirs_(std::move(directions)), nr_(dirs_.size()), nw_(switches) {
    seen_.reserve(64);
  }

  /// Whether root function i crosses in its allowed direction between the values lo and hi.
  bool crosses(std::size_t i, double lo, double hi) const {
    const int dir = dirs_[i];
    if (lo == 0.0) return false;  // a root exactly at the step's start was handled there
    const bool up = lo < 0.0 && hi >= 0.0, down = lo > 0.0 && hi <= 0.0;
    return dir > 0 ? up : (dir < 0 ? down : (up || down));
  }

  /// Starts a search on the step [a, b], g(a) = ga, g(b) = gb.
  void begin(double a, const G& ga, double b, const G& gb) {
    seen_.clear();
    seen_.emplace_back(a, ga);
    seen_.emplace_back(b, gb);
    failed_ = false;
  }
  /// Whether eval() has failed since begin().
  bool failed() const { return failed_; }

  /// The earliest root of the root functions on (a, b] (begin() called with these ends),
  /// HUGE_VAL if none; found[i] = +1 (g_i increasing) or -1 for every g_i whose root lies
  /// within ttol of it, 0 otherwise. On a failure of eval, failed() and HUGE_VAL.
  template <class Eval>
  double earliest(double a, double b, const G& ga, const G& gb, double ttol, Eval& eval,
                  std::array<int, kMaxFunctions>& found) {
    double tbest = HUGE_VAL;
    found.fill(0);
    G troots;
    troots.fill(HUGE_VAL);
    for (std::size_t i = 0; i < nr_; ++i) {
      if (!crosses(i, ga[i], gb[i])) continue;
      troots[i] = root_of(i, a, b, ga, gb, ttol, eval);
      if (failed_) return HUGE_VAL;
      tbest = std::min(tbest, troots[i]);
    }
    if (tbest == HUGE_VAL) return tbest;
    for (std::size_t i = 0; i < nr_; ++i)
      if (troots[i] <= tbest + ttol) found[i] = gb[i] >= 0.0 ? 1 : -1;  // +1: g increasing
    return tbest;
  }

  /// g at tt, remembered for the current search. A failing eval sets failed().
  template <class Eval>
  G at(double tt, Eval& eval) {
    for (const auto& e : seen_)
      if (e.first == tt) return e.second;
    G g{};
    if (!eval(tt, g)) failed_ = true;
    seen_.emplace_back(tt, g);
    return g;
  }

 private:
  /// TOMS 748 on component k of g over [l, r], gl and gr (g at the ends) of opposite signs
  /// in k, for at most max_evals evaluations: the final bracket (at most ttol wide unless
  /// the evaluations ran out).
  template <class Eval>
  std::pair<double, double> narrow(std::size_t k, double l, double r, const G& gl, const G& gr, double ttol, Eval& eval,
                                   std::uintmax_t max_evals = 200) {
    return boost::math::tools::toms748_solve([&](double tt) { return at(tt, eval)[k]; }, l, r, gl[k], gr[k],
                                             [ttol](double x, double y) { return std::fabs(y - x) <= ttol; },
                                             max_evals);
  }
  /// Evaluations TOMS 748 gets before a jump is suspected: a smooth crossing takes 5 to 9
  /// (the events of the paper's examples), one at a jump 30 to 85, bisecting it.
  static constexpr std::uintmax_t kSmoothEvals = 12;
  /// The root of root function i on (a, b], where it crosses between ga and gb: the right end
  /// of the final bracket. TOMS 748 first; if it has not converged after kSmoothEvals and a
  /// switching function changes sign on what is left of the bracket, g_i may jump there: the
  /// switch's zero is located (a smooth function), and the root is before it (i crosses on
  /// [l, switch)), at it (i jumps across), or after it (the search goes on from there).
  template <class Eval>
  double root_of(std::size_t i, double a, double b, G ga, G gb, double ttol, Eval& eval) {
    for (int pass = 0; pass < 64 && !failed_; ++pass) {
      const auto br = narrow(i, a, b, ga, gb, ttol, eval, kSmoothEvals);
      if (failed_ || std::fabs(br.second - br.first) <= ttol) return br.second;
      a = br.first;
      b = br.second;
      ga = at(a, eval);
      gb = at(b, eval);
      std::pair<double, double> sw{HUGE_VAL, HUGE_VAL};
      for (std::size_t k = nr_; k < nr_ + nw_ && !failed_; ++k)
        if ((ga[k] < 0.0 && gb[k] > 0.0) || (ga[k] > 0.0 && gb[k] < 0.0)) {
          const auto bs = narrow(k, a, b, ga, gb, ttol, eval);
          if (bs.first < sw.first) sw = bs;
        }
      if (failed_ || sw.first == HUGE_VAL) break;  // no switch: a steep but continuous g_i
      const G gl = at(sw.first, eval), gr = at(sw.second, eval);
      if (crosses(i, ga[i], gl[i])) {  // before the switch: g_i is continuous on [a, sw.first]
        b = sw.first;
        gb = gl;
      } else if (crosses(i, gl[i], gr[i])) {  // the jump across the switch
        return sw.second;
      } else {  // after it
        a = sw.second;
        ga = gr;
      }
    }
    return failed_ ? b : narrow(i, a, b, ga, gb, ttol, eval).second;
  }

  std::vector<int> dirs_;
  std::size_t nr_, nw_;                     // root and switching functions
  std::vector<std::pair<double, G>> seen_;  // g at the instants evaluated by the current search
  bool failed_ = false;
};

}  // namespace ftaudit::sim
