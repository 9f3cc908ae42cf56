// SummaryN to JSON (from its field table) and the order-n trajectory to CSV (summary_n.hpp).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/sim/record_json.hpp"
#include "src/sim/summary_n.hpp"

namespace ftaudit::sim {

nlohmann::json to_json(const SummaryN& S) {
  return detail::record_json(S, kSummaryNFields);
}

void write_trajectory_csv(const TrajectoryN& tr, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw CommandFailed("cannot write " + path);
  const std::size_t n = tr.x.size();
  std::fprintf(f, "t");
  for (std::size_t i = 1; i <= n; ++i) std::fprintf(f, ",x%zu", i);
  std::fprintf(f, ",x_d");
  for (std::size_t i = 1; i <= n; ++i) std::fprintf(f, ",e%zu", i);
  std::fprintf(f, ",d,d_hat,u\n");
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    std::fprintf(f, "%.17g", tr.t[k]);
    for (std::size_t i = 0; i < n; ++i) std::fprintf(f, ",%.17g", tr.x[i][k]);
    std::fprintf(f, ",%.17g", tr.xd[k]);
    for (std::size_t i = 0; i < n; ++i) std::fprintf(f, ",%.17g", tr.e[i][k]);
    std::fprintf(f, ",%.17g,%.17g,%.17g\n", tr.d[k], tr.dhat[k], k < tr.u.size() ? tr.u[k] : std::nan(""));
  }
  if (std::fclose(f) != 0) throw CommandFailed("cannot write " + path);
}

}  // namespace ftaudit::sim
