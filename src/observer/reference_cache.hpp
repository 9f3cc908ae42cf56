#pragma once
// The references of the FTDO splice (observer_track.hpp): the track from d~(0) = 0, i.e.
// d_hat(0) = d(0), for a disturbance d, observer gains, tolerances, t_end, step budget and
// integrator, fully integrated once and shared read-only by every run of a sweep that has
// the same inputs. A reference is a deterministic function of its key, so a cached one and a
// fresh one give the same bits.
#include <compare>
#include <map>
#include <memory>
#include <mutex>

#include "src/control/observer.hpp"
#include "src/model/params.hpp"
#include "src/model/plant.hpp"
#include "src/observer/observer_track.hpp"

namespace ftaudit::sim {

/// Every input of a reference solution: d(t) through its plant and samples' parameters, the
/// observer gains, the tolerances, the horizon, the step budget and the integrator.
struct ObserverReferenceKey {
  Example example = Example::numerical;
  double J = 0.0;                                 // the plant's inertia (the arm's d is d_raw / J)
  double a1 = 0.0, w1 = 0.0, a2 = 0.0, w2 = 0.0;  // d = a1 sin(w1 t) + a2 cos(w2 t)
  double kd = 0.0, c1 = 0.0, c2 = 0.0, iota = 0.0, varsigma = 0.0;
  double rtol = 0.0, atol = 0.0, t_end = 0.0;
  long max_steps = 0;
  ObserverSolver solver = ObserverSolver::cvode;

  static ObserverReferenceKey of(const Observer& obs, const Plant& truth, double rtol, double atol, double t_end,
                                 long max_steps, ObserverSolver solver);
  auto operator<=>(const ObserverReferenceKey&) const = default;
};

/// References for the splice, shared by the runs of a sweep (thread-safe).
class ObserverReferenceCache {
 public:
  /// The reference for (truth's d, obs, rtol, atol, t_end, max_steps, solver); built on first use.
  /// nullptr when its integration failed (the caller then integrates without a splice).
  std::shared_ptr<const ObserverTrack> get(const Observer& obs, const Plant& truth, double rtol, double atol,
                                           double t_end, long max_steps, ObserverSolver solver = ObserverSolver::cvode);
  /// Builds one without caching (what a single run does).
  static std::shared_ptr<const ObserverTrack> build(const Observer& obs, const Plant& truth, double rtol, double atol,
                                                    double t_end, long max_steps,
                                                    ObserverSolver solver = ObserverSolver::cvode);
  /// References built so far.
  std::size_t size() const;

 private:
  mutable std::mutex m_;
  std::map<ObserverReferenceKey, std::shared_ptr<const ObserverTrack>> refs_;
};

}  // namespace ftaudit::sim
