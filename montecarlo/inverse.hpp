#pragma once
// The inverse search (`ftaudit inverse`): is there an admissible setting of the parameters the
// paper leaves out that reproduces a number it prints? NLopt (falsify.hpp, Objective::target)
// minimises |m - target| jointly over the given ranges, and a Monte Carlo sweep of the same
// budget covers the box independently; the verdict rests on the closest value of both:
//   reproduced      some run that ended ok gives |m - target| <= tolerance (the printed
//                   precision): the number is reachable, so a claim that depends on it is
//                   not-reproducible rather than false; the setting is reported;
//   not_reproduced  no run within the tolerance: the closest value and its setting are
//                   reported with the search record (a budget exhausted, not a proof);
//   inconclusive    no run ended ok.
#include <cstddef>
#include <string>

namespace ftaudit::montecarlo {

enum class InverseVerdict { reproduced, not_reproduced, inconclusive };

/// The verdict of the header comment from the smallest |m - target| over the runs that ended
/// ok (NaN when none did) and the tolerance.
InverseVerdict inverse_verdict(double closest_distance, double tolerance, std::size_t ok_runs);
std::string to_string(InverseVerdict v);

}  // namespace ftaudit::montecarlo
