#pragma once
// The instants a run is asked about, in time order: the output grid t_j = j output_dt, the
// sampling instants t_k = k Ts (sampled monitoring; the trigger is checked there) and t_end.
// Grids are indexed (t_j = j dt, no accumulated rounding).
#include <algorithm>
#include <cmath>

#include "src/sim/sample_grid.hpp"

namespace ftaudit::sim {

struct Grid {
  double dt;
  long n;  // last index with j*dt <= t_end (+1e-9 relative slack)
  long j = 0;
  Grid(double step, double t_end) : dt(step), n(last_grid_index(step, t_end)) {}
  double next() const { return static_cast<double>(j) * dt; }
  bool done() const { return j > n; }
};

class OutputSchedule {
 public:
  /// The output grid from j = 1 (t = 0 is the run's first point), sampling instants from k = 1.
  OutputSchedule(double output_dt, double Ts, double t_end, bool sampled)
      : out_(output_dt, t_end), samp_(Ts, t_end), t_end_(t_end), sampled_(sampled) {
    out_.j = 1;
    samp_.j = 1;
  }
  /// The next instant still to answer (HUGE_VAL when none is left).
  double next() const {
    double tq = HUGE_VAL;
    if (!out_.done()) tq = out_.next();
    if (sampled_ && !samp_.done()) tq = std::min(tq, samp_.next());
    if (!end_done_) tq = std::min(tq, t_end_);
    return tq;
  }
  bool is_output(double tq) const { return !out_.done() && out_.next() == tq; }
  bool is_sample(double tq) const { return sampled_ && !samp_.done() && samp_.next() == tq; }
  /// Marks t_end answered once tq reaches it.
  void reach(double tq) {
    if (tq >= t_end_) end_done_ = true;
  }
  void output_done() { ++out_.j; }
  void sample_done() { ++samp_.j; }
  bool finished() const { return end_done_ && out_.done() && (!sampled_ || samp_.done()); }
  double t_end() const { return t_end_; }

 private:
  Grid out_, samp_;
  double t_end_;
  bool sampled_;
  bool end_done_ = false;
};

}  // namespace ftaudit::sim
