#include "src/sim/event_driver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <cvode/cvode.h>

#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

bool drive(PlantSolver& S, int n, int nroots, OutputSchedule& sched, DrivenLoop& loop, long& restarts) {
  using Next = DrivenLoop::Next;
  const auto un = static_cast<std::size_t>(n);
  std::vector<double> yq(un), yr(un);
  std::vector<int> found(static_cast<std::size_t>(nroots));
  auto ok = [&](int flag, const char* what, double t, const double* y) {
    if (cvode_ok(flag)) return true;
    loop.solver_failed(flag, what, t, y);
    return false;
  };
  const double t_end = sched.t_end();
  double tr = 0.0;
  for (;;) {
    const int flag = S.step(t_end, tr);
    double* ys = S.y();
    if (!loop.step_ok(tr, ys)) return false;
    if (!ok(flag, "step", tr, ys)) return false;
    // The query instants inside the step, in time order, before a root found in it.
    bool restarted = false;
    for (;;) {
      const double tq = sched.next();
      if (tq == HUGE_VAL || tq > tr) break;
      const DrivenLoop::Query q{tq, sched.is_output(tq), sched.is_sample(tq), !(tq < t_end)};
      sched.reach(tq);
      if (q.output) sched.output_done();
      if (q.sample) sched.sample_done();
      if (!ok(S.dense(tq, yq.data()), "dense output", tr, ys)) return false;
      const Next next = loop.at_query(q, yq.data());
      if (next == Next::stop) return false;
      if (next == Next::restart) {
        ++restarts;
        if (!ok(S.restart(tq, yq.data()), "restart", tq, yq.data())) return false;
        restarted = true;
        break;
      }
    }
    if (restarted) continue;
    if (sched.finished()) return true;
    // A root after t_end is never acted on: the t_end instant has finished the run first.
    if (flag != CV_ROOT_RETURN) continue;  // CV_ROOT_RETURN == ARK_ROOT_RETURN
    if (!ok(S.root_info(found.data()), "root_info", tr, ys)) return false;
    std::copy(ys, ys + n, yr.begin());
    const Next next = loop.at_root(tr, yr.data(), found.data());
    if (next == Next::stop) return false;
    if (next == Next::restart) {
      ++restarts;
      if (!ok(S.restart(tr, yr.data()), "restart", tr, yr.data())) return false;
    }
  }
}

}  // namespace ftaudit::sim
