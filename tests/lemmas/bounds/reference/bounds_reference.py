#!/usr/bin/env python3
"""Independent reference values for tests/lemmas/bounds (stdlib only: decimal, 60 digits).

Evaluates the corrected and printed settling-time formulas of docs/bounds.md at the
paper's parameters (Zhang et al., Actuators 2025, 14, 231, Sec. 4.1; unspecified
iota = 0.5, varsigma = 1.5 as in src/scenario/scenario.hpp), with D1 = 0.11 pi exactly:
d'(t) = 0.04 pi cos(0.4 pi t) - 0.07 pi sin(0.7 pi t) reaches the trivial bound
0.04 pi + 0.07 pi at t = 5 s (cos 2pi = 1, sin 3.5pi = -1).

Run:  python3 bounds_reference.py > bounds_reference.json
The C++ test checks that every enclosure contains these values.
"""
import json
from decimal import Decimal as D, getcontext

getcontext().prec = 60


def pi():
    # Machin: pi = 16 atan(1/5) - 4 atan(1/239)
    def atan_inv(n):
        x = D(1) / n
        x2 = x * x
        term, total, k = x, x, 1
        while True:
            term *= -x2
            t = term / (2 * k + 1)
            if abs(t) < D(10) ** -70:
                return total
            total += t
            k += 1
    return 16 * atan_inv(5) - 4 * atan_inv(239)


PI = pi()
ONE, TWO = D(1), D(2)


def young(D1, a, K):
    return (a - 1) / a * D1 * (D1 / (a * K)) ** (ONE / (a - 1))


def theorem1(kd, c1, c2, iota, vs, D1, eps, th, form):
    alpha, beta = (iota + 1) / 2, (vs + 1) / 2
    scale = ONE - eps if form == "corrected" else ONE
    g1 = scale * TWO ** alpha * kd * c1
    g2 = scale * TWO ** beta * kd * c2
    vt = min(young(D1, iota + 1, eps * kd * c1), young(D1, vs + 1, eps * kd * c2))
    if form == "printed":
        T1 = TWO ** ((1 - iota) / 2) / (kd * c1 * th * (1 - iota)) + TWO ** ((1 - vs) / 2) / (kd * c1 * th * (vs - 1))
    else:
        T1 = 1 / (g1 * th * (1 - alpha)) + 1 / (g2 * th * (beta - 1))
    V = min((vt / (g1 * (1 - th))) ** (1 / alpha), (vt / (g2 * (1 - th))) ** (1 / beta))
    return {"T1": T1, "V": V, "dbar": (2 * V).sqrt(), "vartheta": vt}


def theorem2(k1, k2, n, r, v, w, k, gmax, kappa, h, delta, dbar, th, form):
    alpha, beta = (v + 1) / 2, (w + 1) / 2
    A = min(k1)
    if form == "printed":
        B = min(k1)
        g1, g2 = A, B
        T = 2 / (g2 * th * (1 - v)) + 2 / (g1 * th * (w - 1))
        extra = D(0)
    else:
        B = min(k2)
        g1 = A * D(2 * r) ** alpha
        g2 = B * D(2 * r) ** beta * D(n) ** ((1 - w) / 2)
        T = 2 / (g1 * th * (1 - v)) + 2 / (g2 * th * (w - 1))
        extra = (delta * k) ** (2 * r - 1) * dbar
    rho = (gmax * (D("0.2785") * kappa + h * h / 2) + extra) / (k ** (2 * r) * (1 - delta ** (2 * r)))
    V = min((rho / (g1 * (1 - th))) ** (1 / alpha), (rho / (g2 * (1 - th))) ** (1 / beta))
    return {"T": T, "rho": rho, "V": V}


def main():
    out = []
    for example in ("numerical", "robot-arm"):
        J = D("0.5")
        D1 = D("0.11") * PI / (J if example == "robot-arm" else 1)
        gmax = (1 / J) if example == "robot-arm" else 1 + D("0.2").sqrt()
        h = D("0.4") / D("0.8")  # aetm: max(lambda3, lambda4) * max(eps, 1/eps)
        out.append({"example": example, "id": "theorem1_D1", "form": "derived", "theta": None, "value": str(D1)})
        for ths in ("0.25", "0.5", "0.75", "0.9"):
            th = D(ths)
            t1 = {f: theorem1(D(15), D(2), D(2), D("0.5"), D("1.5"), D1, D("0.5"), th, f) for f in ("printed", "corrected")}
            for f in ("printed", "corrected"):
                out.append({"example": example, "id": "theorem1_T1", "form": f, "theta": ths, "value": str(t1[f]["T1"])})
                out.append({"example": example, "id": "theorem1_residual", "form": f, "theta": ths, "value": str(t1[f]["V"])})
                dbar = t1["corrected"]["dbar"] if f == "corrected" else D(0)
                t2 = theorem2([D(5), D(4)], [D(7), D(4)], 2, 1, D("0.7"), D(2), D(6), gmax, D("0.6"), h, D("0.9"), dbar, th, f)
                out.append({"example": example, "id": "theorem2_T", "form": f, "theta": ths, "value": str(t2["T"])})
                out.append({"example": example, "id": "theorem2_rho", "form": f, "theta": ths, "value": str(t2["rho"])})
                out.append({"example": example, "id": "theorem2_Xi", "form": f, "theta": ths, "value": str(t2["V"])})
    print(json.dumps({"generator": "tests/lemmas/bounds/reference/bounds_reference.py",
                      "precision_digits": 60, "values": out}, indent=1))


if __name__ == "__main__":
    main()
