#pragma once
// Every parameter of one closed-loop run of Zhang et al. (2025), Actuators 14, 231, as plain
// structs with their one set of defaults: plant (Sec. 4.1 numerical example / Sec. 4.2 arm
// J q'' + B q' + mgl sin q = u + d), barrier bounds k_a, k_b of the BLF (eqs. 28, 31), gains of
// alpha_1 (eq. 32) and u_bar (eq. 55), the FTDO (eq. 18), the event trigger (eqs. 47-49), the
// reference, the disturbance, the initial state and the simulation settings.
// Defaults are the values printed in Section 4; parameters the paper leaves out (iota,
// varsigma, lambda_1..4, epsilon, solver, monitoring) are documented in docs/reconstruction.md.
// Each component takes only its own struct; src/scenario/ aggregates them (Scenario), names
// them (dotted keys), reads and writes them (TOML, JSON) and checks their ranges.
// A leaf: includes nothing of ftaudit's but src/core.
#include <array>

#include "src/core/vector_trig.hpp"

namespace ftaudit::sim {

/// numerical, robot_arm: the two examples of Section 4 (n = 2). chain: a synthetic
/// strict-feedback chain of order plant.n = 2..6; motor_arm: a single-link arm driven by a DC
/// motor (n = 3). The last two run on the order-n closed loop (src/sim/simulate_n.hpp).
enum class Example { numerical, robot_arm, chain, motor_arm };
/// true for the examples of order n run by simulate_n().
inline bool is_order_n(Example e) {
  return e == Example::chain || e == Example::motor_arm;
}
enum class ObserverForm { literal, implementable };
enum class TriggerMode { aetm, fixed, ttm };
enum class Monitor { continuous, sampled, fixed_step };
enum class FixedStepMethod { euler, rk4 };
enum class Lmm { automatic, adams, bdf };
/// Integrator of the plant part between events (src/solvers/plant_solver.hpp).
enum class Solver { cvode, erk, dopri5 };
enum class ObserverSolver { cvode, radau5 };  // the literal FTDO's integrator (src/observer/observer_track.hpp)
/// fixed_time: the paper's law (both exponents v and w); finite_time: the
/// single-exponent baseline (the w-terms k12, k22 switched off). The comparison baselines of
/// Section 4.1 (docs/baselines.md; src/sim/simulate_baseline.hpp): rbfnn (adaptive RBF neural
/// backstepping), fts (finite-time backstepping, no observer) and fteso (the proposed laws and
/// trigger with a fixed-time extended state observer instead of the FTDO).
enum class Design { fixed_time, finite_time, rbfnn, fts, fteso };
/// true for the comparison baselines, which run on their own loop (simulate_baseline).
inline bool is_baseline(Design d) {
  return d == Design::rbfnn || d == Design::fts || d == Design::fteso;
}

/// A single-link robot arm turned by a brush DC motor (Dawson, Carroll and Schneider, IEEE
/// Trans. Control Syst. Technol. 2(3), 1994), in the units of that model:
///   M q'' + B q' + N sin q = I,   L I' + R I + K_B q' = V
/// with J = 1.625e-3, m = 0.506, L0 = 0.305, M0 = 0.434, R0 = 0.023, B0 = 16.25e-3,
/// K_tau = 0.9, G = 9.8: M = J/K_tau + m L0^2/(3 K_tau) + M0 L0^2/K_tau + 2 M0 R0^2/(5 K_tau),
/// N = m L0 G/(2 K_tau) + M0 L0 G/K_tau, B = B0/K_tau (docs/reconstruction.md).
struct MotorArmParams {
  static constexpr double kJ = 1.625e-3, km = 0.506, kL0 = 0.305, kM0 = 0.434, kR0 = 0.023, kB0 = 16.25e-3, kKtau = 0.9,
                          kG = 9.8;
  double M =
      kJ / kKtau + km * kL0 * kL0 / (3.0 * kKtau) + kM0 * kL0 * kL0 / kKtau + 2.0 * kM0 * kR0 * kR0 / (5.0 * kKtau);
  double N = km * kL0 * kG / (2.0 * kKtau) + kM0 * kL0 * kG / kKtau;
  double B = kB0 / kKtau;
  double L = 25e-3, R = 5.0, KB = 0.9;
};

struct PlantParams {
  int n = 2;                           // order (chain: 2..6; the other examples fix it)
  double J = 0.5, B = 1.0, mgl = 9.8;  // robot arm (Sec. 4.2)
  MotorArmParams motor;
  // True plant = scale * controller's model (1 = no model mismatch).
  double f1_scale = 1.0, g1_scale = 1.0, f2_scale = 1.0, g2_scale = 1.0;
  // Numerical example only: bit k negates one term of f1, g1, f2, g2 (the signs the paper's
  // extraction may have lost), for the plant and the controller's model alike; the order is
  // f1 (sin, cos), g1 (sin, cos), f2 (sin, cos), g2 (sin, cos). 0 = the printed signs.
  int sign_flips = 0;
};
struct BarrierParams {
  double ka1 = 0.9, kb1 = 0.9, ka2 = 6.0, kb2 = 6.0;                           // -ka_i < e_i < kb_i
  std::array<double, 4> ka_hi{6.0, 6.0, 6.0, 6.0}, kb_hi{6.0, 6.0, 6.0, 6.0};  // steps 3..6 (order n)
};
struct ControlParams {
  double k11 = 5.0, k12 = 7.0, k21 = 4.0, k22 = 4.0;
  std::array<double, 4> k1_hi{4.0, 4.0, 4.0, 4.0}, k2_hi{4.0, 4.0, 4.0, 4.0};  // k_i1, k_i2, steps 3..6
  int r = 1;                                                                   // BLF exponent, positive integer
  double v = 0.7, w = 2.0;
  Design design = Design::fixed_time;
  // Order-n examples, a departure from the paper (opt-in): eps > 0 replaces |e|^{r(v-1)} by
  // (e^2 + eps^2)^{r(v-1)/2} in every step's v-term (src/control/backstepping_n.hpp). 0: the paper.
  double sig_eps = 0.0;
};
/// The comparison baselines' own parameters (the paper gives none; docs/baselines.md). fts
/// uses control.k11, control.k21 and control.v (its single exponent); fteso the proposed
/// control.* and trigger.* keys.
struct BaselineParams {
  // rbfnn: linear gains c1, c2, adaptation gain Gamma, sigma-modification, RBF nodes per
  // input dimension, the dynamic-surface filter's time constant tau
  double nn_c1 = 5.0, nn_c2 = 4.0, nn_gamma = 20.0, nn_sigma = 0.05, nn_tau = 0.02;
  int nn_nodes = 7;
  // fteso: exponents alpha in (2/3, 1] and gamma in [1, 4/3] of the homogeneous corrections,
  // bandwidth omega (gains 3 omega, 3 omega^2, omega^3). alpha = 0.9 keeps alpha_3 = 0.7: at
  // alpha = 0.8 (alpha_3 = 0.4) the sampled loop takes about 17 times as many steps.
  double eso_alpha = 0.9, eso_gamma = 1.2, eso_omega = 20.0;
};
struct ReferenceParams {
  double amplitude = 1.0, omega = 1.0;  // x_d = amplitude * sin(omega t)
};
struct ObserverParams {
  ObserverForm form = ObserverForm::literal;
  double kd = 15.0, c1 = 2.0, c2 = 2.0;
  double iota = 0.5, varsigma = 1.5;  // 0 < iota < 1 < varsigma (paper: unspecified)
  double l = 4.0;                     // implementable form only: gain of the x_n-copy
};
struct TriggerParams {
  TriggerMode mode = TriggerMode::aetm;
  double rho = 0.2, h = 0.4, kappa = 0.6;  // fixed values of Sec. 4 (mode fixed)
  double lambda1 = 0.2, lambda2 = 0.1, lambda3 = 0.4, lambda4 = 0.2, epsilon = 0.8;  // eqs. 48-49
  double Phi = 0.01;
  bool allow_zero_threshold = false;  // alone permits h = 0 with rho = 0 (Zeno twin)
};
struct DisturbanceParams {
  // d(t) = a1 sin(w1 t) + a2 cos(w2 t)  (Sec. 4.1); the arm sees d/J.
  double a1 = 0.1, w1 = 0.4 * 3.14159265358979323846, a2 = 0.1, w2 = 0.7 * 3.14159265358979323846;
};
struct InitialState {
  double x1 = 0.6, x2 = 0.0, dhat = 0.0;
  // Order n: e3(0)..e6(0), x_i(0) = alpha_{i-1}(x(0), 0) + e_i(0) (0.1: away from the
  // sig-powers' singularity at e_i = 0, inside every default barrier).
  std::array<double, 4> e_hi{0.1, 0.1, 0.1, 0.1};
};
struct SimParams {
  Monitor monitor = Monitor::continuous;
  FixedStepMethod integrator = FixedStepMethod::rk4;  // fixed-step monitor only
  Solver solver = Solver::cvode;  // plant integrator: CVODE (lmm), ARKODE ERK or Odeint dopri5 (both Dormand-Prince)
  // CVODE family; automatic: adams when the literal FTDO is integrated on its own
  // (the plant part is not stiff), bdf for the coupled implementable FTDO (stiff near sigma = 0)
  Lmm lmm = Lmm::automatic;
  double Ts = 0.01;  // sampling period (sampled, fixed-step, ttm)
  double t_end = 20.0;
  double rtol = 1e-8, atol = 1e-10;
  double output_dt = 0.01;       // uniform grid of the trajectory and of the metrics
  double settle_band = 0.005;    // e1 band, fraction of max|x_d|
  double observer_band = 0.005;  // d_tilde band, fraction of max|d|
  double zeno_window = 1e-3;     // Zeno guard: more than zeno_max_events events
  int zeno_max_events = 200;     //   within zeno_window seconds stops the run
  long max_events = 1000000;
  long max_steps = 5000000;  // CVODE internal steps in total
  // K >= 2: the plant solver also evaluates the root functions at K - 1 instants inside each
  // step and locates a crossing it steps over (src/solvers/interior_checks.hpp); 0: step ends only
  int event_checks = 0;
  // literal FTDO: hand over to a shared reference solution once they agree to one local
  // tolerance (src/observer/observer_track.hpp; exact by contraction; for sweeps)
  bool observer_splice = false;
  // literal FTDO's integrator when it runs on its own: CVODE BDF or the scalar Radau IIA(5)
  ObserverSolver observer_solver = ObserverSolver::cvode;
  // sin and cos in the closed loop's hot path: glibc's scalar libm (correctly rounded, the
  // same bits everywhere) or its vector libmvec (<= 4 ulp; src/core/vector_trig.hpp)
  ftaudit::TrigMath trig = ftaudit::TrigMath::libm;
};

}  // namespace ftaudit::sim
