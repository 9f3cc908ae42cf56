#include "montecarlo/inverse.hpp"

#include <cmath>

namespace ftaudit::montecarlo {

InverseVerdict inverse_verdict(double closest_distance, double tolerance, std::size_t ok_runs) {
  if (ok_runs == 0 || std::isnan(closest_distance)) return InverseVerdict::inconclusive;
  return closest_distance <= tolerance ? InverseVerdict::reproduced : InverseVerdict::not_reproduced;
}

std::string to_string(InverseVerdict v) {
  switch (v) {
    case InverseVerdict::reproduced:
      return "reproduced";
    case InverseVerdict::not_reproduced:
      return "not_reproduced";
    case InverseVerdict::inconclusive:
      return "inconclusive";
  }
  return "inconclusive";
}

}  // namespace ftaudit::montecarlo
