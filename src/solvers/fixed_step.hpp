#pragma once
// One step of the explicit fixed-step methods of `sim.integrator` for y' = f(t, y), y in R^n,
// in place (the fixed-step monitor of order 2 and of order n, and the baselines'):
//   euler:  y1 = y0 + h f(t0, y0);
//   rk4:    the classical Runge-Kutta method of order 4 (Hairer, Norsett & Wanner, Solving
//           Ordinary Differential Equations I, 2nd ed., Springer 1993, II.1, table 1.2)
//             k1 = f(t0, y0),            k2 = f(t0 + h/2, y0 + h/2 k1),
//             k3 = f(t0 + h/2, y0 + h/2 k2),  k4 = f(t0 + h, y0 + h k3),
//             y1 = y0 + h/6 (k1 + 2 k2 + 2 k3 + k4),
//           evaluated in this order and with these groupings (the fixed-step outputs of the
//           paper's examples are pinned bit for bit: tests/answers/output_digests.json).
// The stage buffers are the stepper's, allocated once.
#include <cstddef>
#include <vector>

#include "src/model/params.hpp"

namespace ftaudit::sim {

class FixedStepper {
 public:
  FixedStepper(FixedStepMethod method, std::size_t n) : method_(method), k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}

  /// y (n values) <- one step of h from t0; f(t, y, dy) writes dy = f(t, y). Returns the
  /// number of evaluations of f (1 or 4).
  template <class F>
  int step(F&& f, double t0, double h, double* y) {
    const std::size_t n = k1_.size();
    f(t0, static_cast<const double*>(y), k1_.data());
    if (method_ == FixedStepMethod::euler) {
      for (std::size_t i = 0; i < n; ++i) y[i] += h * k1_[i];
      return 1;
    }
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = y[i] + 0.5 * h * k1_[i];
    f(t0 + 0.5 * h, static_cast<const double*>(tmp_.data()), k2_.data());
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = y[i] + 0.5 * h * k2_[i];
    f(t0 + 0.5 * h, static_cast<const double*>(tmp_.data()), k3_.data());
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = y[i] + h * k3_[i];
    f(t0 + h, static_cast<const double*>(tmp_.data()), k4_.data());
    for (std::size_t i = 0; i < n; ++i) y[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    return 4;
  }

 private:
  FixedStepMethod method_;
  std::vector<double> k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace ftaudit::sim
