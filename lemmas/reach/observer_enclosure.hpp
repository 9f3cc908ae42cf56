#pragma once
// The literal FTDO's error d~ = d - d_hat of the certified sampled loop
// (lemmas/reach/certify_loop.hpp), enclosed over one step: d~' = d'(t) - kd phi(d~),
// phi(y) = c1 sig^iota(y) + c2 sig^varsigma(y) (eq. 18), between a sub- and a super-solution of
// the scalar comparison equations z' = D - kd phi(z) with D the bounds of d' over the step.
#include "lemmas/reach/enclosed_plant.hpp"

namespace ftaudit::lemmas::reach::closed_loop {

/// phi(y) = c1 sig^iota(y) + c2 sig^varsigma(y) over y.
I phi(const Params& P, const I& y);
/// d~ at t + h from d~(t) in y. Comparison: d~' <= Dhi - kd phi(d~) =: G(d~) (G non-increasing),
/// so d~ stays below the solution z of z' = G(z), z(0) = b = y_hi (the standard argument: where
/// d~ > z, (d~ - z)' <= G(d~) - G(z) <= 0). z is monotone (scalar, autonomous) and
/// z(s) in Y = hull(b, b + h G(b)) on [0, h] (G(z(s)) lies between G(b) and G(z(h))). Bounds of z(h):
///  * z(h) <= b + h max(0, G(b)); where G(b) <= 0, also z(h) <= the backward-Euler value (G(z(s)) <=
///    G(z(h)) gives q(z(h)) <= 0 for the increasing q of q_at);
///  * z(h) = b + h G(b) + h^2/2 z''(xi), z'' = G'(z) G(z) = -kd phi'(z) G(z) enclosed over Y, where 0
///    is not in Y (phi' is unbounded at 0);
///  * z(h) <= max(b, y*), y* the equilibrium G(y*) = 0: a monotone scalar solution does not cross it.
/// The lower bound is the mirror image with Dlo (a sub-solution from y_lo).
I observer_step(const Params& P, const I& y, const I& t, const I& h);

}  // namespace ftaudit::lemmas::reach::closed_loop
