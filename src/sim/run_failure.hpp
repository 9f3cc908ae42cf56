#pragma once
// How a run stopped, if it did: the first failure wins (kind, message, time, full state and
// the solver's named return code), and whether the loop saw the state reach a barrier.
#include <string>
#include <vector>

#include "src/sim/summary.hpp"

namespace ftaudit::sim {

class RunFailure {
 public:
  /// Records the failure unless one is recorded already. y: the full state (n values).
  void fail(RunStatus st, const std::string& msg, double t, const double* y, int n, int code = 0,
            const std::string& code_name = "");
  bool failed() const { return failed_; }
  /// The state reached a barrier (Theorem 2's constraints are violated).
  void barrier_hit() { barrier_hit_ = true; }
  /// status, message, fail_* and, after a barrier hit, constraints_ok = false.
  void write_to(Summary& s) const;

 private:
  bool failed_ = false;
  bool barrier_hit_ = false;
  RunStatus status_ = RunStatus::ok;
  std::string message_;
  double t_ = 0.0;
  std::vector<double> state_;
  int code_ = 0;
  std::string code_name_;
};

}  // namespace ftaudit::sim
