#pragma once
// The double-precision simulator's trigger decisions, checked against the certified ones.
//
// A certified run (certify_loop.hpp) decides, at every sample k of [0, decided_until], whether
// the trigger fires or holds for every trajectory in its enclosure, and the enclosure contains
// the trajectory of the simulator's own doubles (docs/certify.md). A simulated run of the same
// scenario under sampled monitoring takes the same decisions wherever it is right; the first
// sample where its decision differs is a decision of the simulator that the enclosure proves
// wrong. Beyond that sample the simulated event sequence is not the loop's.
#include <vector>

#include "lemmas/reach/certify_loop.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::lemmas::reach {

struct DecisionCheck {
  long samples_compared = 0;  // the samples 0 .. samples_compared - 1
  long first_wrong = -1;      // the first sample whose simulated decision differs, -1 if none
  bool simulated_fires = false, certified_fires = false;  // the two decisions there
  long agreeing_events = 0;                               // events before first_wrong (all certified events if none)
};

/// Compares the events of a simulated run (sampled monitoring, sampling period ts: an event at
/// t is sample round(t / ts)) that reached t_simulated with the certified decisions of r, sample by
/// sample, over the samples both decided (k ts <= t_simulated and k < r.samples).
DecisionCheck check_decisions(const CertifyResult& r, const std::vector<sim::Event>& simulated, double ts,
                              double t_simulated);

}  // namespace ftaudit::lemmas::reach
