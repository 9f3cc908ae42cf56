// The certified loop's trigger thresholds, enclosed (lemmas/reach/enclosed_law.hpp).
#include "lemmas/reach/enclosed_law.hpp"

namespace ftaudit::lemmas::reach::closed_loop {

Thresholds thresholds(const Params& P, const Law<I>& L) {
  if (P.mode != sim::TriggerMode::aetm) return {P.rho, P.h};
  I delta = L.e2dot;  // Delta = d|e2|/dt = sign(e2) e2' (0 at e2 = 0)
  if (L.e2.upper() < 0.0)
    delta = -L.e2dot;
  else if (!(L.e2.lower() > 0.0))
    delta = ia::hull(ia::hull(L.e2dot, -L.e2dot), I(0.0));
  bool first = true;
  I scale(1.0);
  auto add = [&](const I& f) {
    scale = first ? f : ia::hull(scale, f);
    first = false;
  };
  if (delta.upper() > 0.0) add(P.eps);
  if (delta.lower() < 0.0) add(I(1.0) / P.eps);
  if (ia::zero_in(delta)) add(I(1.0));
  const I mag = ia::abs(L.e2);
  const bool far = mag.upper() > P.Phi.lower(), near = !(mag.lower() > P.Phi.upper());
  const I l_rho = far && near ? ia::hull(P.lambda1, P.lambda2) : (far ? P.lambda1 : P.lambda2);
  const I l_h = far && near ? ia::hull(P.lambda3, P.lambda4) : (far ? P.lambda3 : P.lambda4);
  return {l_rho * scale, l_h * scale};
}

}  // namespace ftaudit::lemmas::reach::closed_loop
