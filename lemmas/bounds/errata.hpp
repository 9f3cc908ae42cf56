#pragma once
// Errata of the settling-time analysis of Zhang et al. (Actuators 2025, 14, 231):
// Theorem 1 (eqs. 23-25) and Theorem 2 (eqs. 57-68), each with the printed form,
// the corrected form and the reason; docs/bounds.md gives the derivations.
// `visible_for_paper_parameters` says whether the erratum changes a number at the
// parameters of Section 4 (several are hidden by c1 = c2 and min k_i1 = min k_i2).
#include <nlohmann/json.hpp>

namespace ftaudit::lemmas::bounds {

inline nlohmann::json errata_json() {
  using nlohmann::json;
  auto e = [](const char* id, const char* eq, const char* printed, const char* corrected, const char* reason,
              bool visible) {
    return json{{"id", id},           {"equation", eq},
                {"printed", printed}, {"corrected", corrected},
                {"reason", reason},   {"visible_for_paper_parameters", visible}};
  };
  return json::array({
      e("T1_c1_for_c2", "24",
        "T1 <= 2^((1-iota)/2)/(kd c1 theta (1-iota)) + 2^((1-varsigma)/2)/(kd c1 theta (varsigma-1))",
        "... + 2^((1-varsigma)/2)/(kd c2 theta (varsigma-1))",
        "Lemma 1 pairs 1/(gamma2 theta (beta-1)) with gamma2 = 2^((1+varsigma)/2) kd c2.", false),
      e("T1_gain_double_count", "23",
        "V_d' <= -2^((iota+1)/2) kd c1 V_d^((iota+1)/2) - 2^((1+varsigma)/2) kd c2 V_d^((1+varsigma)/2) + vartheta",
        "V_d' <= -(1-eps) 2^((iota+1)/2) kd c1 V_d^((iota+1)/2) - (1-eps) 2^((1+varsigma)/2) kd c2 "
        "V_d^((1+varsigma)/2) + vartheta, vartheta = min{Y(iota+1, eps kd c1), Y(varsigma+1, eps kd c2)}, "
        "Y(a,K) = ((a-1)/a) D1 (D1/(a K))^(1/(a-1))",
        "|dt| D1 is unbounded in dt, so no constant vartheta absorbs it while the full gains are kept; "
        "the printed chain first weakens (dt^2)^p to (dt^2/2)^p (which frees a part of the gain) and "
        "then multiplies by 2^p again, undoing it. Part of a gain must be spent (Lemma 2).",
        true),
      e("vartheta_undefined", "23, 25", "vartheta (not defined; Lemma 1 asks 0 < vartheta < 1)",
        "vartheta = min{Y(iota+1, eps kd c1), Y(varsigma+1, eps kd c2)} with D1 = sup|d'| enclosed",
        "The residual set of eq. 25 cannot be evaluated without it.", true),
      e("theorem1_practical_only", "Theorem 1, 58",
        "dt converges (to 0) within the fixed time T1; eq. 58 drops Omega_n e_n^(2r-1) dt after T1",
        "dt enters {V_d <= V_d*} within T1 (practical fixed-time); the term stays, bounded by "
        "Omega_n |e_n|^(2r-1) sqrt(2 V_d*), and enters rho",
        "With D1 > 0 the observer error does not vanish (vartheta > 0); the sig^iota term vanishes "
        "at dt = 0 and cannot dominate d'.",
        true),
      e("xi1_exponent", "25", "exponent 2/(2 zeta + 1) in the second term", "2/(varsigma + 1)",
        "Lemma 1: 1/beta with beta = (1+varsigma)/2 (zeta is a typo for varsigma).", false),
      e("omega_min_unused", "62", "Omega = min{Omega_i} substituted in eq. 61",
        "eq. 64 follows from eq. 61 directly (Omega_i e_i^2r = m_i^2r/(1-m_i^2r))",
        "Eq. 64 uses each Omega_i again through m_i, which does not follow from eq. 62 (Omega <= Omega_i); "
        "the step is superfluous.",
        false),
      e("B_min_k_i1", "65", "A = min{k_i1} and B = min{k_i1}", "B = min{k_i2}",
        "B multiplies the w-terms, whose gains are k_i2.", false),
      e("lemma34_factors", "66", "V' <= -A V^((v+1)/2) - B V^((w+1)/2) + rho",
        "V' <= -A (2r)^((v+1)/2) V^((v+1)/2) - B (2r)^((w+1)/2) n^((1-w)/2) V^((w+1)/2) + rho",
        "Lemma 4 gives m^2r/(1-m^2r) >= 2r V_(i) (factor (2r)^s), Lemma 3 with exponent (w+1)/2 > 1 "
        "gives the factor n^((1-w)/2) < 1. Omitting n^((1-w)/2) is unsound in general; at the paper's "
        "n = 2, r = 1, w = 2 the product 2^(3/2) 2^(-1/2) = 2 >= 1, so the printed inequality still holds "
        "(loosely). At the paper's gains (steps >= 3 with k21, k22) the printed eq. 66 is rigorously unsound "
        "from n = 9 at r = 1 (n = 65 at r = 2), the printed T of eq. 68 only from n = 50 (r = 1) and n = 701 "
        "(r = 2): `ftaudit bounds --n-table`.",
        true),
      e("T_gamma_swap", "68", "T <= 2/(gamma2 theta (1-v)) + 2/(gamma1 theta (w-1))",
        "T <= 2/(gamma1 theta (1-v)) + 2/(gamma2 theta (w-1))",
        "Lemma 1: 1/(gamma1 theta (1-alpha)) with alpha = (v+1)/2 and 1/(gamma2 theta (beta-1)) with "
        "beta = (w+1)/2; eq. 67 itself pairs gamma1 with v. Hidden at the printed A = B.",
        false),
      e("rho_unbounded", "59", "Omega_n g_n (0.2785 kappa + h^2/2) < rho, 'Omega_n bounded'",
        "rho bounded over |e_n| <= barrier_frac k_n: Omega_n <= 1/(k_n^2r (1 - barrier_frac^2r))",
        "Omega_n = 1/(k_n^2r - e_n^2r) -> infinity at the barrier, so it is bounded only on a compact "
        "subset of the constraint set.",
        true),
      e("T_counts_from_T1", "58, 68", "tracking error converges within T",
        "within T1 + T (eq. 58 holds only for t >= T1)", "Eq. 58 is derived for t >= T1.", true),
  });
}

}  // namespace ftaudit::lemmas::bounds
