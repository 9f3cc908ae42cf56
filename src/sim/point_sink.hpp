#pragma once
// Where a run's evaluation points go, in time order, to become its metrics (RunMetrics):
// the Points the loop computes itself (control updates, sampling instants, roots) and the
// output-grid points, which do not act on the loop. DirectSink records them on the loop's
// thread; GridWorker (src/sim/grid_worker.hpp) on a second one.
#include "src/sim/closed_loop_system.hpp"
#include "src/sim/point_check.hpp"
#include "src/sim/run_metrics.hpp"

namespace ftaudit::sim {

class PointSink {
 public:
  virtual ~PointSink() = default;
  /// The integration starts; track: the split observer's (nullptr if none).
  virtual void start(ObserverTrack* track) { (void)track; }
  /// A Point the loop computed (y: its full state) under u after ne control updates.
  virtual void point(const Point& p, const double* y, double u, long ne, bool record) = 0;
  /// The output-grid point at t (yi: the integrator's state). false: stop the run.
  virtual bool grid(double t, const double* yi, long ne, bool record) = 0;
  /// A point the run must stop at was met where RunFailure cannot record it (the second
  /// thread): the attempt is to be discarded.
  virtual bool failed() const { return false; }
  /// No more points (joins a worker thread; idempotent).
  virtual void stop() {}
  virtual RunMetrics& metrics() = 0;
};

/// Every point recorded on the loop's thread.
class DirectSink final : public PointSink {
 public:
  DirectSink(ClosedLoopSystem& sys, const PointCheck& check, RunFailure& failure, RunMetrics metrics)
      : sys_(sys), check_(check), failure_(failure), metrics_(std::move(metrics)) {}
  void point(const Point& p, const double* y, double u, long ne, bool record) override {
    metrics_.record(p, y, u, ne, record);
  }
  bool grid(double t, const double* yi, long ne, bool record) override {
    const std::array<double, 4> yf = sys_.full(t, yi);
    const Point& p = sys_.point(t, yf.data());
    if (!accept_point(check_, failure_, t, yf.data(), sys_.full_n(), p, true)) return false;
    metrics_.record(p, yf.data(), sys_.u(), ne, record);
    return true;
  }
  RunMetrics& metrics() override { return metrics_; }

 private:
  ClosedLoopSystem& sys_;
  const PointCheck& check_;
  RunFailure& failure_;
  RunMetrics metrics_;
};

}  // namespace ftaudit::sim
