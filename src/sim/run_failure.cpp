#include "src/sim/run_failure.hpp"

#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

void RunFailure::fail(RunStatus st, const std::string& msg, double t, const double* y, int n, int code,
                      const std::string& code_name) {
  if (failed_) return;
  failed_ = true;
  status_ = st;
  message_ = msg;
  t_ = t;
  state_.assign(y, y + n);
  code_ = code;
  code_name_ = code ? (code_name.empty() ? cvode_name(code) : code_name) : "";
}

void RunFailure::write_to(Summary& s) const {
  if (barrier_hit_) s.constraints_ok = false;
  if (!failed_) return;
  s.status = status_;
  s.message = message_;
  s.fail_t = t_;
  s.fail_state = state_;
  s.cvode_code = code_;
  s.cvode_code_name = code_name_;
}

}  // namespace ftaudit::sim
