#pragma once
// The order-n loop's state between its two drivers (src/sim/simulate_n.cpp: fixed-step;
// src/sim/simulate_n_adaptive.cpp: sampled and continuous monitoring, on the event loop of
// src/sim/event_driver.hpp): the components, the control-update log, the metrics at the
// evaluation points and the failure record.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/control/observer.hpp"
#include "src/control/trigger.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/closed_loop_n.hpp"
#include "src/sim/control_updates.hpp"
#include "src/sim/simulate_n.hpp"
#include "src/solvers/fixed_step.hpp"

namespace ftaudit::sim::detail {

class LoopN {
  friend class DrivenN;  // the adaptive driver's callbacks (simulate_n_adaptive.cpp)

 public:
  using State = ClosedLoopN::Y;
  LoopN(const Scenario& s, RunResultN& out, bool record, const PartsN& parts);
  void run();

 private:
  /// What an evaluation point is: a sampling instant or grid point, or a located event.
  enum class At { sample, event };
  /// The checks, metrics and trajectory at (t, y) under the held u; the trigger's decision
  /// there, or nullopt when the run stopped.
  std::optional<Trigger::Decision> observe(double t, const double* y, At at);
  /// u = varpi at t (counted, guarded against Zeno bursts); false when a guard stopped the run.
  bool fire(double t, double varpi, const double* y);
  bool sample(double t, bool last);                           // the fixed-step loop at t_k
  bool advance(FixedStepper& stepper, double t0, double t1);  //   and one step of it to t_{k+1}
  void run_adaptive(SUNContext ctx);                          // sampled and continuous monitoring
  bool solver_ok(int flag, const char* what, double t, const double* y, const PlantSolver& ps);
  void fail(RunStatus st, const std::string& msg, double t, const double* y);
  void finish();

  const Scenario& s_;
  RunResultN& out_;
  bool record_;
  const PartsN& parts_;
  OrderNPlant truth_;
  BacksteppingN law_;
  Trigger trig_;
  Observer obs_;
  ControlUpdates updates_;
  ClosedLoopN sys_;
  State x_{};
  std::unique_ptr<ObserverTrack> track_;
  struct Points {  // at the evaluation points
    std::vector<double> t, abs_e1, abs_dtilde;
    double prev_e1 = 0.0, max_xd = 0.0, max_d = 0.0;
  } pts_;
  long steps_ = 0;
  bool failed_ = false;
};

}  // namespace ftaudit::sim::detail
