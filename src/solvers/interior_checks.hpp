#pragma once
// Root functions checked inside each step (PlantSolverSettings::interior_checks = K > 0,
// sim.event_checks). Every plant solver, CVODE's included, finds a root of g_i as a sign
// change of g_i between the ends of a step. A root function that crosses and crosses back
// within one step is not seen: under continuous monitoring an event of eq. 47 (the infimum of
// the instants where the condition holds) is skipped, and a barrier margin that dips below
// zero and back is a constraint violation that goes unreported.
//
// InteriorChecks wraps any plant solver. After each of its steps (t_a, t_b] it evaluates g on
// the step's interpolant at t_a + k (t_b - t_a) / K, k = 1..K-1. The first sample where a root
// function has crossed in its allowed direction since the sample before brackets a root, which
// is located by the switch-aware TOMS 748 of root_locator.hpp (to 100 eps (|t| + |h|)) and
// returned as a root of the step: t and y() are the root's, root_info() names the function.
// A root the wrapped solver returns itself is returned unless a sampled one comes first.
// Every loop restarts (or stops) at a root, so the rest of the step is discarded; if a loop
// stepped on without a restart, the next step is not checked.
//
// Not a proof: a crossing and crossing back between two samples is still missed (a margin,
// not a certificate: the closed loop's validated enclosure is ftaudit certify's).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "src/solvers/plant_solver.hpp"
#include "src/solvers/root_locator.hpp"

namespace ftaudit::sim {

class InteriorChecks final : public PlantSolver {
 public:
  /// s: the wrapped solver's settings (root directions, switches, interior_checks = K >= 2).
  InteriorChecks(const PlantSolverSettings& s, OdeSystem& sys, std::unique_ptr<PlantSolver> inner);

  int init(double t0, const double* y0) override;
  int step(double tout, double& t) override;
  int dense(double t, double* y) override { return inner_->dense(t, y); }
  int root_info(int* found) override;
  int restart(double t, const double* y) override;
  double* y() override { return own_ ? y_.data() : inner_->y(); }
  long steps() const override { return inner_->steps(); }
  std::string code_name(int code) const override { return inner_->code_name(code); }
  const std::string& message() const override { return msg_.empty() ? inner_->message() : msg_; }
  long interior_roots() const override { return found_inside_; }

 private:
  using G = SwitchAwareRootLocator::G;
  /// g at (t, the interpolant there); false: the system or the interpolant failed (msg_ says which).
  bool g_at(double t, G& g);
  /// g at t_ (the start of the next step) from the state y.
  int mark(double t, const double* y);

  PlantSolverSettings s_;
  OdeSystem& sys_;
  std::unique_ptr<PlantSolver> inner_;
  std::size_t nr_;
  SwitchAwareRootLocator roots_;
  double t_ = 0.0;       // where the current step starts
  G g_{};                // g there
  bool checked_ = true;  // false after a returned root until the restart
  bool own_ = false;     // the last step() returned a root found by the samples
  std::vector<double> y_;
  std::array<int, SwitchAwareRootLocator::kMaxFunctions> found_{};
  std::vector<double> yq_;
  long found_inside_ = 0;
  std::string msg_;
};

}  // namespace ftaudit::sim
