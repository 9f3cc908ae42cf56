#include "src/sim/grid_worker.hpp"

#include <cmath>

#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim {

struct GridWorker::Feed final : ObserverTrack::Feed {
  SundialsContext ctx;                 // outlives src (declared first)
  std::unique_ptr<ObserverTrack> src;  // the integrating track (the worker's)
  SpscRing<ObserverTrack::StepRecord> ring{256};
  ObserverTrack::StepRecord next() override {
    const ObserverTrack::StepRecord rec = ring.front();
    ring.pop();
    return rec;
  }
  std::string failure_message() override { return src->message(); }  // written before the record
  /// The worker: one step of src into r; false when there is no step after it.
  bool step(ObserverTrack::StepRecord& r, double t_end) {
    if (!src->ensure(std::nextafter(src->reached(), HUGE_VAL))) {
      r = ObserverTrack::StepRecord{};
      r.code = src->code();
      return false;
    }
    r = src->last_step();
    return src->reached() < t_end;
  }
};

GridWorker::GridWorker(const LoopModel& m, const ClosedLoopSystem& sys, const PointCheck& check, RunMetrics metrics,
                       double t_end, TrackFactory make_track)
    : m_(m),
      sys_(sys),
      check_(check),
      t_end_(t_end),
      make_track_(std::move(make_track)),
      metrics_(std::move(metrics)) {}

GridWorker::~GridWorker() {
  try {
    stop();  // only on an exception out of the run: the run stops the worker itself
  } catch (...) {
    // the worker's own exception was not asked for; the one in flight is the caller's
  }
}

void GridWorker::start(ObserverTrack* track) {
  ring_ = std::make_unique<SpscRing<Item>>(1024, 8);
  if (track && make_track_) {
    // The FTDO on the worker too: an identical track integrates there and hands its steps
    // over; the loop's track takes them as it needs them (ObserverTrack::feed_from).
    auto f = std::make_unique<Feed>();
    if (f->ctx.ok()) {
      f->src = make_track_(f->ctx.get());  // constructed as the loop's track was
      track->feed_from(f.get());
      feed_ = std::move(f);
    }
  }
  lease_.emplace();
  (*lease_)->start([this] { work(); });
}

void GridWorker::stop() {
  if (!lease_) return;
  ring_->slot().kind = Item::Kind::end;
  ring_->publish();
  ring_->flush();
  (*lease_)->wait();
  lease_.reset();
  feed_.reset();  // the loop's track keeps the steps it took
}

void GridWorker::queue(Item::Kind kind, double t, const double* y, double u, long ne, bool record, bool dtilde) {
  Item& it = ring_->slot();
  it.kind = kind;
  it.record = record;
  it.dtilde = dtilde;
  it.ne = ne;
  it.u = u;
  it.t = t;
  it.y = {y[0], y[1], y[2], sys_.full_n() == 4 ? y[3] : 0.0};  // four stores
  ring_->publish();
}

void GridWorker::point(const Point& p, const double* y, double u, long ne, bool record) {
  queue(Item::Kind::point, p.t, y, u, ne, record);
}

bool GridWorker::grid(double t, const double* yi, long ne, bool record) {
  if (failed()) return false;
  if (!sys_.split()) {
    queue(Item::Kind::grid, t, yi, sys_.u(), ne, record);
    return true;
  }
  const double y[3] = {yi[0], yi[1], sys_.track()->dtilde(t)};  // d(t) - d~(t) is full()'s d_hat
  queue(Item::Kind::grid, t, y, sys_.u(), ne, record, true);
  return true;
}

void GridWorker::work() {
  const PointEval ev(m_.law, m_.trig, m_.truth, m_.trigm);  // its own memo
  bool failed = false;
  bool feeding = feed_ != nullptr;  // the FTDO's steps go ahead of the loop, a step at a time
  for (Backoff idle;;) {
    bool worked = false;
    if (feeding)
      if (ObserverTrack::StepRecord* r = feed_->ring.try_slot()) {
        feeding = feed_->step(*r, t_end_);
        feed_->ring.publish();
        worked = true;
      }
    const Item* next = ring_->try_front();
    if (!next) {
      if (worked)
        idle.reset();
      else
        idle.wait();
      continue;
    }
    idle.reset();
    const Item& it = *next;
    if (it.kind == Item::Kind::end) break;
    if (!failed) {
      std::array<double, 4> y = it.y;
      if (it.dtilde) y[2] = ev.d_at(it.t, y[0], y[1]) - y[2];  // as full() forms it
      const Point& p = ev.at(it.t, y.data(), it.u);
      if (it.kind == Item::Kind::grid && check_.unusable(y.data(), sys_.full_n(), p, true)) {
        failed = true;  // the loop stops at its next step; simulate() runs again on one thread
        failed_.store(true, std::memory_order_release);
      } else {
        metrics_.record(p, y.data(), it.u, it.ne, it.record);
      }
    }
    ring_->pop();
  }
}

}  // namespace ftaudit::sim
