#!/usr/bin/env python3
"""SciPy peer of `kamnf periods` (crates/periodcheck): T(eps) of Table nf-ok-table by DOP853.

Same problem as the Rust crate: eq. (HamToBeNormaled) in closed form, initial data
q = eps*q0, u = eps*p0, period = first return of the SO(2)-reduced state, located as the
crossing of the half-line through the initial (w3, w4) in the direction it leaves at t = 0.
Prints T(eps)/T0 with 17 digits and the wall time of the whole table (best of --repeat runs).
Usage: python3 bench/periods_scipy.py [--repeat N] [--rtol R]
"""
import argparse
import time

import numpy as np
from scipy.integrate import solve_ivp

f1, f2, mu = np.sqrt(5) / 2, 1.0, 0.5
F, G = f1 + f2, f1 - f2
k = f1 * f2 / F
T0 = 2 * np.pi / G
q0, p0 = (0.5, 1.0), (-0.75, 0.0)
EPS = [1e-4, 2e-4, 4e-4, 8e-4, 16e-4]


def rhs(t, x):
    q1, q2, u1, u2 = x
    rho = q1 * q1 + q2 * q2
    s = np.sqrt(1 - rho)
    f = 1 / (1 + s)
    fp = f * f / (2 * s)
    a, b, c = u1 + f * q2, u2 - f * q1, q1 * u1 + q2 * u2
    d = 2 * fp * (a * q2 - b * q1)
    m = mu * rho * f / s
    hq1 = F * (q1 * d - b * f - c * u1) - k * q1 - m * q1
    hq2 = F * (q2 * d + a * f - c * u2) - k * q2 - m * q2
    return [F * (a - c * q1), F * (b - c * q2), -hq1, -hq2]


def w34(x):
    q1, q2, u1, u2 = x
    Q1, P2 = (q1 / (2 * F) - u2 / G) / 2, (q1 / (2 * F) + u2 / G) / 2
    P1, Q2 = (q2 / (2 * F) + u1 / G) / 2, (q2 / (2 * F) - u1 / G) / 2
    return Q1 * Q2 - P1 * P2, Q1 * P2 + Q2 * P1


def period(eps, rtol):
    x0 = np.array([eps * q0[0], eps * q0[1], eps * p0[0], eps * p0[1]])
    a0, b0 = w34(x0)
    n = a0 * a0 + b0 * b0

    def g(t, x):
        a, b = w34(x)
        return (a0 * b - b0 * a) / n

    g.direction = np.sign(g(0, x0 + 1e-3 * np.array(rhs(0, x0))))
    sol = solve_ivp(rhs, [0, 1.5 * T0], x0, method="DOP853", rtol=rtol, atol=1e-30, events=g)
    ts = [t for t in sol.t_events[0] if t > 0.3 * T0]
    return ts[0], sol.nfev


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--rtol", type=float, default=2.3e-14)
    a = ap.parse_args()
    best = float("inf")
    for _ in range(a.repeat):
        t = time.perf_counter()
        res = [period(e, a.rtol) for e in EPS]
        best = min(best, time.perf_counter() - t)
    for e, (T, nfev) in zip(EPS, res):
        print(f"eps={e:.4g} T/T0={T / T0:.17f} nfev={nfev}")
    print(f"table wall time (best of {a.repeat}): {best * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
