// The FTDO's track (observer_track.hpp): integration on demand, the splice onto a shared
// reference, and the feed from an identically constructed track on another thread.
#include "src/observer/observer_track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cvode/cvode.h>

#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

std::string ObserverTrack::code_name() const {
  if (solver_ == ObserverSolver::cvode) return cvode_name(code_);
  return cvode_numbered_name("RADAU5", code_);
}

ObserverTrack::ObserverTrack(SUNContext ctx, const Observer& obs, const Plant& truth, const Settings& s)
    : solver_(s.tuning.solver), p_{obs, truth, s.rtol, s.atol, s.t_end, std::max(1L, s.max_steps)} {
  const double y0 = p_.truth.d(0.0) - s.dhat0;
  if (solver_ == ObserverSolver::radau5) {
    s_exp_ = 1.0 / p_.obs.p.iota;
    radau_ = std::make_unique<FtdoRadau5Stepper>(p_, y0);
    poly_.start(0.0, radau_->s0());  // step 0: the constant s(0) at t = 0
    return;
  }
  poly_.start(0.0, y0);  // step 0: the constant y0 at t = 0
  cvode_ = std::make_unique<FtdoCvodeStepper>(ctx, p_, y0, s.tuning.lsetup_frequency, s.tuning.nonlin_conv_coef, code_,
                                              msg_);
}

ObserverTrack::~ObserverTrack() = default;

bool ObserverTrack::ensure(double t) {
  const double target = std::min(t, p_.t_end);
  while (code_ == 0 && !spliced() && reached() < target) {
    if (steps() >= p_.max_steps) {  // CV_ONE_STEP: CVODE's own mxstep counts per call
      code_ = solver_ == ObserverSolver::cvode ? CV_TOO_MUCH_WORK : kRadauTooMuchWork;
      msg_ = std::string(solver_ == ObserverSolver::cvode ? "observer CVode" : "observer Radau5") + " returned " +
             code_name() + ": sim.max_steps = " + std::to_string(p_.max_steps) +
             " steps taken before t = " + std::to_string(target);
      break;
    }
    double tn = 0.0, yn = 0.0;
    if (feed_) {
      if (!advance_fed(tn)) break;
      continue;  // fed: no reference (feed_from)
    }
    if (solver_ == ObserverSolver::cvode) {
      const bool ok = cvode_->step(poly_, tn, yn, code_, msg_);
      rhs_evals_ = cvode_->rhs_evals();
      if (!ok) break;
    } else {
      if (!radau_->step(poly_, tn, yn, code_, msg_)) break;
      rhs_evals_ = radau_->rhs_evals();
    }
    if (ref_) {
      if (tn <= ref_->reached() &&
          std::fabs(yn - ref_->eval(tn, ref_cursor_)) <= p_.rtol * std::fabs(p_.truth.d(tn) - yn) + p_.atol) {
        splice_t_ = tn;
        release_solver();
        break;
      }
    }
  }
  return code_ == 0;
}

double ObserverTrack::eval(double t, std::size_t& cursor) const {
  const double v = poly_.eval(t, cursor);
  return s_exp_ == 1.0 ? v : sigpow(v, s_exp_);
}

ObserverTrack::StepRecord ObserverTrack::last_step() const {
  StepRecord r;
  r.t = poly_.back();
  const std::span<const double> c = poly_.last_coefficients();
  if (c.size() > r.c.size())
    throw std::logic_error("ObserverTrack::last_step: " + std::to_string(c.size()) +
                           " coefficients (allowed: at most " + std::to_string(r.c.size()) + ")");
  r.nc = static_cast<int>(c.size());
  std::copy(c.begin(), c.end(), r.c.begin());
  r.code = code_;
  r.rhs_evals = rhs_evals_;
  return r;
}

void ObserverTrack::feed_from(Feed* feed) {
  if (ref_) throw std::logic_error("ObserverTrack::feed_from: a track with a splice reference is not fed");
  release_solver();
  feed_ = feed;
}

bool ObserverTrack::advance_fed(double& tn) {
  const StepRecord r = feed_->next();
  if (r.code != 0) {
    code_ = r.code;
    msg_ = feed_->failure_message();
    return false;
  }
  poly_.append(r.t, r.c.begin(), r.c.begin() + r.nc);
  rhs_evals_ = r.rhs_evals;
  tn = r.t;
  return true;
}

void ObserverTrack::release_solver() {
  cvode_.reset();
  radau_.reset();
}

}  // namespace ftaudit::sim
