// The certified loop's plant, enclosed (lemmas/reach/enclosed_plant.hpp).
#include "lemmas/reach/enclosed_plant.hpp"

#include "src/core/text.hpp"

namespace ftaudit::lemmas::reach::closed_loop {

I enc(double p) {
  return ia::hull(I(p), ia::enclose_decimal(format_lossless(p)));
}
I enc_freq(double w, double w_default, const char* c) {
  if (w != w_default) return enc(w);
  return ia::hull(enc(w), ia::enclose_decimal(c) * ia::pi());
}

Params make_params(const sim::Scenario& s) {
  const auto& c = s.control;
  const auto& b = s.barrier;
  const auto& ob = s.observer;
  const auto& tr = s.trigger;
  const sim::DisturbanceParams d0;
  PlantFormulas plant;
  plant.example = s.example;
  if (plant.arm()) plant = {s.example, enc(s.plant.J), enc(s.plant.B), enc(s.plant.mgl)};
  return {plant,
          enc(s.plant.f1_scale),
          enc(s.plant.g1_scale),
          enc(s.plant.f2_scale),
          enc(s.plant.g2_scale),
          enc(s.disturbance.a1),
          enc(s.disturbance.a2),
          enc_freq(s.disturbance.w1, d0.w1, "0.4"),
          enc_freq(s.disturbance.w2, d0.w2, "0.7"),
          enc(b.ka1),
          enc(b.kb1),
          enc(b.ka2),
          enc(b.kb2),
          enc(c.k11),
          enc(c.k12),
          enc(c.k21),
          enc(c.k22),
          enc(c.v),
          enc(c.w),
          enc(ob.kd),
          enc(ob.c1),
          enc(ob.c2),
          enc(ob.iota),
          enc(ob.varsigma),
          enc(tr.kappa),
          enc(tr.rho),
          enc(tr.h),
          enc(tr.lambda1),
          enc(tr.lambda2),
          enc(tr.lambda3),
          enc(tr.lambda4),
          enc(tr.epsilon),
          enc(tr.Phi),
          enc(s.sim.Ts),
          tr.mode};
}

I dist(const Params& P, const I& t) {
  return P.plant.lumped(P.a1 * ia::sin(P.w1 * t) + P.a2 * ia::cos(P.w2 * t));
}
I ddot(const Params& P, const I& t) {
  return P.plant.lumped(P.a1 * P.w1 * ia::cos(P.w1 * t) - P.a2 * P.w2 * ia::sin(P.w2 * t));
}

}  // namespace ftaudit::lemmas::reach::closed_loop
