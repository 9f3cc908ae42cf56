#include "lemmas/reach/simulation_check.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace ftaudit::lemmas::reach {

DecisionCheck check_decisions(const CertifyResult& r, const std::vector<sim::Event>& simulated, double ts,
                              double t_simulated) {
  std::set<long> sim_fires, cert_fires;
  for (const auto& e : simulated) sim_fires.insert(std::lround(e.t / ts));
  for (const auto& e : r.events) cert_fires.insert(e.sample);
  DecisionCheck c;
  c.samples_compared = std::min(r.samples, std::lround(std::floor(t_simulated / ts + 1e-9)) + 1);
  for (long k = 0; k < c.samples_compared; ++k) {
    const bool s = sim_fires.count(k) > 0, f = cert_fires.count(k) > 0;
    if (s != f) {
      c.first_wrong = k;
      c.simulated_fires = s;
      c.certified_fires = f;
      return c;
    }
    if (f) ++c.agreeing_events;
  }
  return c;
}

}  // namespace ftaudit::lemmas::reach
