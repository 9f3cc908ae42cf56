// The cache of the FTDO splice references (reference_cache.hpp).
#include "src/observer/reference_cache.hpp"

#include <utility>

#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim {

ObserverReferenceKey ObserverReferenceKey::of(const Observer& obs, const Plant& truth, double rtol, double atol,
                                              double t_end, long max_steps, ObserverSolver solver) {
  const auto& D = truth.dist;
  return {.example = truth.example,
          .J = truth.p.J,
          .a1 = D.a1,
          .w1 = D.w1,
          .a2 = D.a2,
          .w2 = D.w2,
          .kd = obs.p.kd,
          .c1 = obs.p.c1,
          .c2 = obs.p.c2,
          .iota = obs.p.iota,
          .varsigma = obs.p.varsigma,
          .rtol = rtol,
          .atol = atol,
          .t_end = t_end,
          .max_steps = max_steps,
          .solver = solver};
}

namespace {
// The reference's own SUNContext lives as long as the track.
struct OwnedReference {
  SundialsContext ctx;  // outlives track (declared first)
  std::unique_ptr<ObserverTrack> track;
};
}  // namespace

std::shared_ptr<const ObserverTrack> ObserverReferenceCache::build(const Observer& obs, const Plant& truth, double rtol,
                                                                   double atol, double t_end, long max_steps,
                                                                   ObserverSolver solver) {
  auto owner = std::make_shared<OwnedReference>();
  if (!owner->ctx.ok()) return nullptr;
  // d~(0) = 0: d_hat(0) = d(0)
  ObserverTrack::Settings s{.dhat0 = truth.d(0.0),
                            .rtol = rtol,
                            .atol = atol,
                            .t_end = t_end,
                            .max_steps = max_steps,
                            .tuning = {.solver = solver}};
  owner->track = std::make_unique<ObserverTrack>(owner->ctx.get(), obs, truth, s);
  if (!owner->track->ensure(t_end)) return nullptr;
  owner->track->release_solver();
  const ObserverTrack* p = owner->track.get();
  return std::shared_ptr<const ObserverTrack>(std::move(owner),
                                              p);  // aliasing: keeps the context alive
}

std::shared_ptr<const ObserverTrack> ObserverReferenceCache::get(const Observer& obs, const Plant& truth, double rtol,
                                                                 double atol, double t_end, long max_steps,
                                                                 ObserverSolver solver) {
  ObserverReferenceKey key = ObserverReferenceKey::of(obs, truth, rtol, atol, t_end, max_steps, solver);
  std::lock_guard<std::mutex> lock(m_);
  auto it = refs_.find(key);
  if (it != refs_.end()) return it->second;
  auto r = build(obs, truth, rtol, atol, t_end, max_steps, solver);
  refs_.emplace(std::move(key), r);
  return r;
}

std::size_t ObserverReferenceCache::size() const {
  std::lock_guard<std::mutex> lock(m_);
  return refs_.size();
}

}  // namespace ftaudit::sim
