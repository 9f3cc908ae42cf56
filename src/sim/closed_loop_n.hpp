#pragma once
// The closed loop of order n between control updates, u held (eq. 1 of order n with the FTDO,
// eq. 18), as the plant solver sees it (src/solvers/plant_solver.hpp):
//   x_i' = f_i + g_i x_{i+1} (i < n),   x_n' = f_n + g_n u + d(t)            (true plant),
// y = (x_1..x_n) with the literal FTDO integrated on its own (ObserverTrack, as for n = 2), or
// y = (x_1..x_n, d_hat, z) with the implementable FTDO (src/control/observer.hpp) on x_n:
//   sigma = x_n - z,  z' = f_n + g_n u + d_hat + l phi1(sigma),  d_hat' = kd phi2(sigma)
// (f_n, g_n of the controller's model; d_hat estimates the lumped term d(t) of x_n').
// Root functions: the barrier margins of e_1..e_n (eqs. 28-31, direction down), under
// continuous monitoring the event condition of eq. 47 on e_n (Trigger::decide, direction up)
// and, under the AETM, the thresholds' switching functions (Trigger::switches), as the n = 2
// loop (src/sim/closed_loop_system.hpp). Jacobian: forward differences (CVODE BDF only).
#include <array>
#include <string>

#include "src/control/backstepping_n.hpp"
#include "src/control/observer.hpp"
#include "src/control/trigger.hpp"
#include "src/model/order_n_plant.hpp"
#include "src/observer/observer_track.hpp"
#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// What the order-n loop is made of (owned by the caller, alive for the run).
struct LoopModelN {
  const OrderNPlant& truth;
  const BacksteppingN& law;
  const Trigger& trig;
  const Observer& obs;
  bool implementable = false;  // y carries (d_hat, z) after x
};

class ClosedLoopN final : public OdeSystem {
 public:
  static constexpr int kMaxY = BacksteppingN::kMaxN + 2;
  using Y = std::array<double, kMaxY>;

  /// event: the event condition is a root function (continuous monitoring); switches: and
  /// the thresholds' switching functions after it.
  ClosedLoopN(const LoopModelN& m, bool event, bool switches);

  void rhs(double t, const double* y, double* yd) override;
  bool roots(double t, const double* y, double* g) override;
  void jacobian(double t, const double* y, double* J) override;

  int n() const { return n_; }
  /// Length of y: n, or n + 2 with the implementable FTDO.
  int ny() const { return m_.implementable ? n_ + 2 : n_; }
  /// Root functions: n barrier margins, then the event condition (event).
  int nroots() const { return event_ ? n_ + 1 : n_; }
  std::size_t nswitches() const { return switches_ ? Trigger::kSwitches : 0; }

  void hold(double u) { u_ = u; }
  double u() const { return u_; }
  void set_track(ObserverTrack* track) { track_ = track; }

  /// d_hat at (t, y): y[n] (implementable) or the track's (literal: false when the track
  /// cannot reach t; message() says why).
  bool dhat(double t, const double* y, double& dhat);
  const std::string& message() const { return msg_; }
  /// What the trigger sees at (t, y) under the held u, and e_n, e_n' there. The laws'
  /// evaluation at the last (t, x, d_hat) asked for is kept: an event asks for it again under
  /// the new u (ControlUpdates' repeat check) and the solver's restart at the roots.
  struct Seen {
    BacksteppingN::Eval E;
    Trigger::Decision D;
    double en_dot = 0.0;
  };
  Seen see(double t, const double* y, double dhat) const;
  /// e_1..e_n at (t, y) alone (BacksteppingN::errors, the e of see() bit for bit, at a lower
  /// series order). The e do not depend on d_hat: see()'s kept evaluation at (t, y) answers
  /// whatever its d_hat; the last errors() evaluation is kept as well.
  const BacksteppingN::Values& errors(double t, const double* y) const;

  long rhs_evals() const { return rhs_evals_; }
  long root_evals() const { return root_evals_; }
  /// Evaluations of the laws by see() and errors() (those their kept evaluations answered not
  /// counted).
  long law_evals() const { return law_evals_; }

 private:
  LoopModelN m_;
  int n_;
  bool event_, switches_;
  double u_ = 0.0;
  ObserverTrack* track_ = nullptr;
  std::string msg_;
  long rhs_evals_ = 0, root_evals_ = 0;
  using Key = std::array<double, BacksteppingN::kMaxN + 2>;  // (t, x_1..x_n, d_hat), zeros after
  Key key_of(double t, const double* y, double dhat) const;
  struct Memo {  // the last BacksteppingN::eval, keyed by the bits of (t, x_1..x_n, d_hat)
    bool valid = false;
    Key key{};
    BacksteppingN::Eval E;
  };
  mutable Memo memo_;
  struct ErrorsMemo {  // the last BacksteppingN::errors, keyed by the bits of (t, x_1..x_n) (d_hat 0)
    bool valid = false;
    Key key{};
    BacksteppingN::Values e{};
  };
  mutable ErrorsMemo errors_memo_;
  mutable long law_evals_ = 0;
};

}  // namespace ftaudit::sim
