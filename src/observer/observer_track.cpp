#include "src/observer/observer_track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "src/solvers/sundials_codes.hpp"
#include "src/solvers/radau5_scalar.hpp"

namespace ftaudit::sim {

namespace {
int track_rhs(sunrealtype t, N_Vector y, N_Vector yd, void* ud) {
  static_cast<ObserverTrack*>(ud)->rhs(t, NV_Ith_S(y, 0), NV_Ith_S(yd, 0));
  return 0;
}
int track_jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  SM_ELEMENT_D(J, 0, 0) = static_cast<ObserverTrack*>(ud)->jac(t, NV_Ith_S(y, 0));
  return 0;
}
int track_ewt(N_Vector y, N_Vector w, void* ud) {
  auto* T = static_cast<ObserverTrack*>(ud);
  sunrealtype t = 0.0;
  if (CVodeGetCurrentTime(T->mem(), &t) != CV_SUCCESS) return -1;
  NV_Ith_S(w, 0) = T->weight(t, NV_Ith_S(y, 0));
  return 0;
}
}  // namespace

// radau5: the FTDO error equation in s = sig^iota(d~) (src/solvers/radau5_scalar.hpp's P).
struct FtdoInS {
  Observer O;
  Plant P;
  double rtol, atol, p, q;  // p = 1/iota (d~ = sig^p(s)), q = varsigma/iota (sig^varsigma(d~) = sig^q(s))
  double Y(double s) const { return sigpow(s, p); }
  double dY(double s) const { return p * upow(std::fabs(s), p - 1.0); }
  double S(double y) const { return sigpow(y, O.p.iota); }
  double F(double t, double s) const { return ddot(t) - O.p.kd * (O.p.c1 * s + O.p.c2 * sigpow(s, q)); }
  /// d'(t), remembered for the last three instants: every Newton iteration of a step asks for
  /// it at the same three stage times (and f0 of the next step at the last one).
  double ddot(double t) const {
    for (int k = 0; k < 3; ++k)
      if (memo_t[k] == t) return memo_v[k];
    memo_next = (memo_next + 1) % 3;
    memo_t[memo_next] = t;
    memo_v[memo_next] = P.ddot(t);
    return memo_v[memo_next];
  }
  mutable double memo_t[3] = {NAN, NAN, NAN}, memo_v[3] = {0.0, 0.0, 0.0};
  mutable int memo_next = 0;
  double dF_ds(double, double s) const { return -O.p.kd * (O.p.c1 + O.p.c2 * q * upow(std::fabs(s), q - 1.0)); }
  double dfdy(double, double y) const { return -O.p.kd * O.dphi2(y); }  // capped at 1e12 (Observer)
  double scale(double t, double y) const { return rtol * std::fabs(P.d(t) - y) + atol; }
};
struct ObserverTrack::Radau {
  ScalarRadau5<FtdoInS> R;
};

namespace {
// numbered as CVODE's (code_name())
constexpr int kRadauTooMuchWork = CV_TOO_MUCH_WORK, kRadauErrFailure = CV_ERR_FAILURE,
              kRadauConvFailure = CV_CONV_FAILURE;
}

std::string ObserverTrack::code_name() const {
  if (solver_ == ObserverSolver::cvode) return cvode_name(code_);
  return cvode_numbered_name("RADAU5", code_);
}

void ObserverTrack::rhs(double t, double y, double& yd) {
  ++rhs_evals_;
  yd = truth_.ddot(t) - obs_.dhat_dot_literal(y);
}
double ObserverTrack::jac(double, double y) const { return -obs_.p.kd * obs_.dphi2(y); }
double ObserverTrack::weight(double t, double y) const { return 1.0 / (rtol_ * std::fabs(truth_.d(t) - y) + atol_); }

ObserverTrack::ObserverTrack(SUNContext ctx, const Observer& obs, const Plant& truth, double dhat0, double rtol,
                             double atol, double t_end, long max_steps, Tuning tuning)
    : solver_(tuning.solver),
      obs_(obs),
      truth_(truth),
      rtol_(rtol),
      atol_(atol),
      t_end_(t_end),
      max_steps_(std::max(1L, max_steps)),
      ctx_(ctx) {
  const double y0 = truth_.d(0.0) - dhat0;
  t_.push_back(0.0);
  off_.push_back(0);
  if (solver_ == ObserverSolver::radau5) {
    s_exp_ = 1.0 / obs_.p.iota;
    const FtdoInS P{obs_, truth_, rtol_, atol_, s_exp_, obs_.p.varsigma / obs_.p.iota};
    c_.push_back(P.S(y0));  // step 0: the constant s(0) at t = 0
    radau_ = std::make_unique<Radau>(Radau{ScalarRadau5<FtdoInS>(P, 0.0, y0)});
    return;
  }
  y_ = N_VNew_Serial(1, ctx_);
  dky_ = N_VNew_Serial(1, ctx_);
  NV_Ith_S(y_, 0) = y0;
  c_.push_back(y0);  // step 0: the constant y0 at t = 0
  mem_ = CVodeCreate(CV_BDF, ctx_);
  auto ok = [this](int flag, const char* what) {
    if (code_ == 0 && !cvode_ok(flag)) {
      code_ = flag;
      msg_ = std::string("observer ") + what + " returned " + cvode_name(flag);
    }
    return code_ == 0;
  };
  if (!mem_) {
    code_ = CV_MEM_FAIL;
    msg_ = "observer CVodeCreate failed";
    return;
  }
  A_ = SUNDenseMatrix(1, 1, ctx_);
  LS_ = SUNLinSol_Dense(y_, A_, ctx_);
  ok(CVodeSetErrHandlerFn(mem_, store_sundials_message, &cvode_msg), "CVodeSetErrHandlerFn") &&
      ok(CVodeInit(mem_, track_rhs, 0.0, y_), "CVodeInit") && ok(CVodeSetUserData(mem_, this), "CVodeSetUserData") &&
      ok(CVodeWFtolerances(mem_, track_ewt), "CVodeWFtolerances") &&
      ok(CVodeSetMaxNumSteps(mem_, std::max(1L, max_steps)), "CVodeSetMaxNumSteps") &&
      ok(CVodeSetStopTime(mem_, t_end_), "CVodeSetStopTime") &&
      ok(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver") &&
      ok(CVodeSetJacFn(mem_, track_jac), "CVodeSetJacFn") &&
      ok(CVodeSetLSetupFrequency(mem_, tuning.lsetup_frequency), "CVodeSetLSetupFrequency") &&
      ok(CVodeSetNonlinConvCoef(mem_, tuning.nonlin_conv_coef), "CVodeSetNonlinConvCoef");
}

ObserverTrack::~ObserverTrack() {
  if (mem_) CVodeFree(&mem_);
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (dky_) N_VDestroy(dky_);
}

bool ObserverTrack::record() {
  sunrealtype tn = 0.0;
  int q = 0;
  if (!cvode_ok(CVodeGetCurrentTime(mem_, &tn)) || !cvode_ok(CVodeGetLastOrder(mem_, &q))) return false;
  // The order is changed only at the start of the next step, so the Nordsieck array
  // at return has the last step's order q: CVodeGetDky accepts k = 0..q.
  off_.push_back(c_.size());
  double fact = 1.0;
  for (int k = 0; k <= q; ++k) {
    if (k > 0) fact *= k;
    if (!cvode_ok(CVodeGetDky(mem_, tn, k, dky_))) return false;
    c_.push_back(NV_Ith_S(dky_, 0) / fact);
  }
  t_.push_back(tn);
  return true;
}

bool ObserverTrack::advance_cvode(double& tn, double& yn) {
  sunrealtype tret = 0.0;
  cvode_msg.clear();
  const int flag = CVode(mem_, t_end_, y_, &tret, CV_ONE_STEP);
  if (!cvode_ok(flag)) {
    code_ = flag;
    msg_ = "observer CVode returned " + cvode_name(flag) + " at t = " + std::to_string(tret) +
           (cvode_msg.empty() ? "" : " (" + cvode_msg + ")");
    return false;
  }
  if (!record()) {
    code_ = CV_MEM_NULL;
    msg_ = "observer dense output (CVodeGetCurrentTime/GetLastOrder/GetDky) failed";
    return false;
  }
  tn = t_.back();
  yn = NV_Ith_S(y_, 0);
  return true;
}

bool ObserverTrack::advance_radau(double& tn, double& yn) {
  using R5 = ScalarRadau5<FtdoInS>;
  R5::Step st{};
  const R5::Status status = radau_->R.step(t_end_, st);
  if (status != R5::Status::ok) {
    code_ = status == R5::Status::newton_failures ? kRadauConvFailure : kRadauErrFailure;
    char buf[160];
    std::snprintf(buf, sizeof buf, " at t = %.17g, d~ = %.17g: the step size fell below 16 eps |t|", radau_->R.t(),
                  radau_->R.y());
    msg_ = "observer Radau5 returned " + code_name() + buf;
    return false;
  }
  off_.push_back(c_.size());
  c_.insert(c_.end(), st.spoly.begin(), st.spoly.end());
  t_.push_back(st.t1);
  rhs_evals_ = radau_->R.rhs_evals();
  tn = st.t1;
  yn = st.y1;
  return true;
}

bool ObserverTrack::ensure(double t) {
  const double target = std::min(t, t_end_);
  while (code_ == 0 && !spliced() && reached() < target) {
    if (steps() >= max_steps_) {  // CV_ONE_STEP: CVODE's own mxstep counts per call
      code_ = solver_ == ObserverSolver::cvode ? CV_TOO_MUCH_WORK : kRadauTooMuchWork;
      msg_ = std::string(solver_ == ObserverSolver::cvode ? "observer CVode" : "observer Radau5") + " returned " +
             code_name() + ": sim.max_steps = " + std::to_string(max_steps_) + " steps taken before t = " +
             std::to_string(target);
      break;
    }
    double tn = 0.0, yn = 0.0;
    if (feed_) {
      if (!advance_fed(tn)) break;
      continue;  // fed: no reference (feed_from)
    }
    if (!(solver_ == ObserverSolver::cvode ? advance_cvode(tn, yn) : advance_radau(tn, yn))) break;
    if (ref_) {
      if (tn <= ref_->reached() &&
          std::fabs(yn - ref_->eval(tn, ref_cursor_)) <= rtol_ * std::fabs(truth_.d(tn) - yn) + atol_) {
        splice_t_ = tn;
        release_solver();
        break;
      }
    }
  }
  return code_ == 0;
}

double ObserverTrack::eval(double t, std::size_t& cursor) const {
  // the step n with t_[n-1] <= t <= t_[n] (n >= 1), or step 0 at t = 0
  const std::size_t N = t_.size();
  std::size_t n = std::min(cursor, N - 1);
  if (n + 1 < N && t > t_[n] && t <= t_[n + 1]) ++n;  // queries mostly move forward by one step
  if (!(n >= 1 && t_[n - 1] <= t && t <= t_[n])) {
    const auto it = std::lower_bound(t_.begin(), t_.end(), t);
    n = it == t_.end() ? N - 1 : static_cast<std::size_t>(it - t_.begin());
  }
  cursor = n;
  const std::size_t a = off_[n], b = n + 1 < N ? off_[n + 1] : c_.size();
  const double s = t - t_[n];
  double v = 0.0;
  for (std::size_t k = b; k-- > a;) v = v * s + c_[k];
  return s_exp_ == 1.0 ? v : sigpow(v, s_exp_);
}

ObserverTrack::StepRecord ObserverTrack::last_step() const {
  StepRecord r;
  r.t = t_.back();
  const std::size_t a = off_.back();
  if (c_.size() - a > r.c.size())
    throw std::logic_error("ObserverTrack::last_step: " + std::to_string(c_.size() - a) +
                           " coefficients (allowed: at most " + std::to_string(r.c.size()) + ")");
  r.nc = static_cast<int>(c_.size() - a);
  std::copy(c_.begin() + static_cast<std::ptrdiff_t>(a), c_.end(), r.c.begin());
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
  off_.push_back(c_.size());
  c_.insert(c_.end(), r.c.begin(), r.c.begin() + r.nc);
  t_.push_back(r.t);
  rhs_evals_ = r.rhs_evals;
  tn = r.t;
  return true;
}

void ObserverTrack::release_solver() {
  if (mem_) CVodeFree(&mem_);
  mem_ = nullptr;
  radau_.reset();
}

namespace {
// The reference's own SUNContext lives as long as the track.
struct OwnedReference {
  SUNContext ctx = nullptr;
  std::unique_ptr<ObserverTrack> track;
  ~OwnedReference() {
    track.reset();
    if (ctx) SUNContext_Free(&ctx);
  }
};
}  // namespace

std::shared_ptr<const ObserverTrack> ObserverReferenceCache::build(const Observer& obs, const Plant& truth,
                                                                   double rtol, double atol, double t_end,
                                                                   long max_steps, ObserverSolver solver) {
  auto owner = std::make_shared<OwnedReference>();
  if (SUNContext_Create(nullptr, &owner->ctx) != 0) return nullptr;
  // d~(0) = 0: d_hat(0) = d(0)
  ObserverTrack::Tuning tuning;
  tuning.solver = solver;
  owner->track =
      std::make_unique<ObserverTrack>(owner->ctx, obs, truth, truth.d(0.0), rtol, atol, t_end, max_steps, tuning);
  if (!owner->track->ensure(t_end)) return nullptr;
  owner->track->release_solver();
  const ObserverTrack* p = owner->track.get();
  return std::shared_ptr<const ObserverTrack>(std::move(owner), p);  // aliasing: keeps the context alive
}

std::shared_ptr<const ObserverTrack> ObserverReferenceCache::get(const Observer& obs, const Plant& truth, double rtol,
                                                                 double atol, double t_end, long max_steps,
                                                                 ObserverSolver solver) {
  // every input of the reference: d(t) through its samples' parameters, the gains, the tolerances
  const auto& D = truth.dist;
  std::vector<double> key{static_cast<double>(truth.example), truth.p.J, D.a1, D.w1, D.a2, D.w2, obs.p.kd, obs.p.c1,
                          obs.p.c2, obs.p.iota, obs.p.varsigma, rtol, atol, t_end, static_cast<double>(max_steps),
                          static_cast<double>(solver)};
  std::lock_guard<std::mutex> lock(m_);
  auto it = refs_.find(key);
  if (it != refs_.end()) return it->second;
  auto r = build(obs, truth, rtol, atol, t_end, max_steps, solver);
  refs_.emplace(std::move(key), r);
  return r;
}

}  // namespace ftaudit::sim
