#pragma once
// The output grid on a second thread (RunOptions::threads = 2). The grid's Points do not act
// on the loop (continuous monitoring never fires at a grid point; sampled monitoring computes
// its sampling instants' Points itself), so the worker computes them and records every point
// in the sequential order from a queue the loop fills. The worker writes only its own
// RunMetrics; the loop writes nothing the worker reads while it runs. A grid point the run
// must stop at makes the worker raise failed(); the loop stops at its next step and simulate()
// runs the scenario again on one thread, so a failed run reports exactly the sequential result.
// With the literal FTDO integrated on its own (no splice) the worker also integrates it: an
// identical ObserverTrack steps there and hands each step over a second ring; the loop's
// track is fed (ObserverTrack::feed_from), so it has exactly the steps of the lazy one.
// An item is one cache line: the instant, the full state, the held u and the event count; the
// worker computes the Point itself (a Point is a function of (t, y, u): the same bits).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "src/core/spsc_ring.hpp"
#include "src/core/worker_thread.hpp"
#include "src/sim/point_sink.hpp"

namespace ftaudit::sim {

class GridWorker final : public PointSink {
 public:
  using TrackFactory = std::function<std::unique_ptr<ObserverTrack>(SUNContext)>;
  /// make_track: builds an ObserverTrack identical to the loop's (split observer, no splice).
  GridWorker(const LoopModel& m, const ClosedLoopSystem& sys, const PointCheck& check, RunMetrics metrics, double t_end,
             TrackFactory make_track);
  ~GridWorker() override;

  void start(ObserverTrack* track) override;
  void point(const Point& p, const double* y, double u, long ne, bool record) override;
  bool grid(double t, const double* yi, long ne, bool record) override;
  bool failed() const override { return failed_.load(std::memory_order_acquire); }
  void stop() override;
  RunMetrics& metrics() override { return metrics_; }

 private:
  struct alignas(64) Item {
    enum class Kind : unsigned char { grid, point, end } kind = Kind::end;
    bool record = false;
    bool dtilde = false;  // y[2] is the split observer's d~(t): the worker forms d_hat = d(t) - d~
    long ne = 0;          // events so far
    double u = 0.0;       // the held control
    double t = 0.0;
    std::array<double, 4> y{};
  };
  static_assert(sizeof(Item) == 64);
  /// The FTDO integrated on the worker and handed to the loop's track.
  struct Feed;
  void queue(Item::Kind kind, double t, const double* y, double u, long ne, bool record, bool dtilde = false);
  void work();

  LoopModel m_;
  const ClosedLoopSystem& sys_;
  const PointCheck& check_;
  double t_end_;
  TrackFactory make_track_;
  std::unique_ptr<SpscRing<Item>> ring_;
  std::unique_ptr<Feed> feed_;
  std::optional<WorkerThread::Lease> lease_;
  alignas(64) std::atomic<bool> failed_{false};
  alignas(64) RunMetrics metrics_;  // the worker's while it runs
};

}  // namespace ftaudit::sim
