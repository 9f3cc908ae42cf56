// Summary to JSON, trajectory and events to CSV (src/sim/summary.hpp).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "src/core/enum_names.hpp"
#include "src/core/error.hpp"
#include "src/sim/record_json.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

namespace {
constexpr EnumName<RunStatus> kRunStatusNames[] = {{"ok", RunStatus::ok},
                                                   {"solver_failure", RunStatus::solver_failure},
                                                   {"non_finite", RunStatus::non_finite},
                                                   {"zeno_guard", RunStatus::zeno_guard}};
}  // namespace

std::string to_string(RunStatus s) {
  return name_of(kRunStatusNames, s);
}

nlohmann::json to_json(const Summary& S) {
  return detail::record_json(S, kSummaryFields);
}

void write_trajectory_csv(const Trajectory& tr, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw CommandFailed("cannot write " + path);
  std::fprintf(f, "t,x1,x2,x_d,e1,e2,d,d_hat,u,varpi,V\n");
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", tr.t[i], tr.x1[i], tr.x2[i],
                 tr.xd[i], tr.e1[i], tr.e2[i], tr.d[i], tr.dhat[i], tr.u[i], tr.varpi[i], tr.V[i]);
  if (std::fclose(f) != 0) throw CommandFailed("cannot write " + path);
}

void write_events_csv(const std::vector<Event>& ev, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw CommandFailed("cannot write " + path);
  std::fprintf(f, "t_k,u_k,inter_event_s\n");
  for (const auto& e : ev) {
    if (e.inter_event_s)
      std::fprintf(f, "%.17g,%.17g,%.17g\n", e.t, e.u, *e.inter_event_s);
    else
      std::fprintf(f, "%.17g,%.17g,\n", e.t, e.u);
  }
  if (std::fclose(f) != 0) throw CommandFailed("cannot write " + path);
}

}  // namespace ftaudit::sim
