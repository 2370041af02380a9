#!/usr/bin/env python3
"""SymPy peer of crates/birkhoff/benches/normal_form.rs: the normal form H2..H_{2N} of
eq. (HamToBeNormaled) at the rational point f1 = 3, f2 = 1, mu = 1/2, by the same algorithm
as kamnf's `normal_form::normal_form` at a point (lie_series::normalize, which takes the
route of crates/birkhoff/src/reversible.rs for this Hamiltonian):

- H is even in v3; with v3^2 = 4 w1 w2 - v4^2 every part is a polynomial in (w1, w2, v4)
  and a generating function is G = v3 g(w1, w2, v4);
- Lie series degree by degree: the homological equation by the top-down recurrence
  g_{c-1} = (4 (c+1) w1 w2 g_{c+1} - r_c)/c on the coefficients of v4^c, brackets as
  {G, T} = alpha S_T - beta T_4 with alpha = (N_k - H_k)/Omega, beta = R S_g + 2(w1+w2) g,
  R = 4 w1 w2 - v4^2, S = d/dw1 + d/dw2; {G, H_1} = N_k - H_k is not recomputed;
- like kamnf, the generating functions are also returned as polynomials in (w1, w2, v3, v4)
  with v4 to at most the first power.

The Hamiltonian is built directly in (w1, w2, v4) (kamnf composes the (rho, sigma, tau,
lambda) form with the invariants first; either is a negligible part of the time).

Polynomials are sympy Poly over QQ (SymPy's dense recursive DMP representation) in lex order.

Prints, per order, a check line (number of terms of every H_{2k} in (w1, w2), and the value
of H_{2N} at w1 = 1, w2 = 2) that the Rust benchmark prints too, then the time.

Run: python3 bench/nf_sympy.py [orders...]   (default: 4 8; sympy 1.14 was used)
"""

import statistics
import sys
import time

import sympy
from sympy import QQ, Poly, Rational, symbols

W1, W2, V4 = symbols("w1 w2 v4")
V3 = symbols("v3")
GENS = (W1, W2, V4)
F1, F2, MU = Rational(3), Rational(1), Rational(1, 2)


def P(expr):
    return Poly(expr, *GENS, domain=QQ)


def zero():
    return Poly(0, *GENS, domain=QQ)


def series(n):
    """Coefficients to t^n of f = 1/(1 + sqrt(1 - t)) and sqrt(1 - t) - 1 + t/2."""
    sq = [Rational(1)]
    for k in range(1, n + 1):
        sq.append(sq[-1] * (Rational(1, 2) - (k - 1)) / k * -1)
    a = [Rational(2)] + sq[1:]
    f = [Rational(1, 2)]
    for k in range(1, n + 1):
        f.append(-sum(a[i] * f[k - i] for i in range(1, k + 1)) / a[0])
    g = list(sq)
    g[0] = Rational(0)
    if n >= 1:
        g[1] += Rational(1, 2)
    return f, g


def trunc(p, n):
    return Poly.from_dict(
        {e: c for e, c in p.as_dict().items() if sum(e) <= n} or {(0, 0, 0): 0},
        *GENS,
        domain=QQ,
    )


def hamiltonian(n):
    """eq. (HamToBeNormaled) at the point, in (w1, w2, v4), parts of degree 0..n."""
    F, G = F1 + F2, F1 - F2
    w1, w2, v4 = P(W1), P(W2), P(V4)
    f, g = series(n)
    rho = (w1 + w2 + v4) * (8 * F * F)
    sigma = (w1 + w2 - v4) * (2 * G * G)
    tau2 = (w1 * w2 * 4 - v4 * v4) * (16 * F * F * G * G)
    lam = (w2 - w1) * (4 * F * G)
    fr, gr = zero(), zero()
    rho_k = P(1)
    for k in range(n + 1):
        fr += rho_k * f[k]
        gr += rho_k * g[k]
        rho_k = trunc(rho_k * rho, n)
    kinetic = sigma - trunc(fr * lam, n) * 2 + trunc(trunc(fr * fr, n) * rho, n) - tau2
    h = kinetic * (F / 2) - rho * (F1 * F2 / (2 * F)) + gr * MU
    parts = [dict() for _ in range(n + 1)]
    for e, c in h.as_dict().items():
        if sum(e) <= n:
            parts[sum(e)][e] = c
    return [Poly.from_dict(p or {(0, 0, 0): 0}, *GENS, domain=QQ) for p in parts]


def solve(r):
    d = r.as_dict()
    top = max((e[2] for e, c in d.items() if c != 0), default=0)
    rc = [dict() for _ in range(top + 1)]
    for e, c in d.items():
        rc[e[2]][(e[0], e[1], 0)] = c
    rc = [Poly.from_dict(x or {(0, 0, 0): 0}, *GENS, domain=QQ) for x in rc]
    w12 = P(W1 * W2)
    g = [zero() for _ in range(top + 2)]
    for c in range(top, 0, -1):
        up = g[c + 1] * w12 * (4 * (c + 1)) if c + 1 <= top else zero()
        g[c - 1] = (up - rc[c]) * Rational(1, c)
    nk = rc[0] - g[1] * w12 * 4 if top >= 1 else rc[0]
    gp = zero()
    v4 = P(V4)
    v4c = P(1)
    for c in range(top + 1):
        gp += g[c] * v4c
        v4c = v4c * v4
    return gp, nk


def to_invariants(g):
    """v3 g in (w1, w2, v3, v4) with v4^2 = 4 w1 w2 - v3^2."""
    gens4 = (W1, W2, V3, V4)
    base = Poly(4 * W1 * W2 - V3**2, *gens4, domain=QQ)
    out = Poly(0, *gens4, domain=QQ)
    pows = [Poly(1, *gens4, domain=QQ)]
    for e, c in g.as_dict().items():
        m = e[2] // 2
        while len(pows) <= m:
            pows.append(pows[-1] * base)
        mono = Poly(W1 ** e[0] * W2 ** e[1] * V3 * V4 ** (e[2] % 2), *gens4, domain=QQ)
        out += pows[m] * mono * c
    return out


def normalize(parts):
    n = len(parts) - 1
    F, G = F1 + F2, F1 - F2
    omega = 4 * G * G * F  # omega1 - omega2 = 4 (f1 - f2)(f1 + f2)(f1 - f2)
    w1, w2, v4 = P(W1), P(W2), P(V4)
    rel = w1 * w2 * 4 - v4 * v4
    gens = []
    for k in range(2, n + 1):
        gp, nk = solve(parts[k])
        g = gp * (-1 / omega)
        dk = nk - parts[k]
        alpha = dk * (1 / omega)
        beta = rel * (g.diff(W1) + g.diff(W2)) + (w1 + w2) * g * 2

        def br(t):
            t4 = t.diff(V4)
            a = alpha * (t.diff(W1) + t.diff(W2))
            return a if t4.is_zero else a - beta * t4

        shift = k - 1
        acc = list(parts)
        term = [zero() for _ in range(n + 1)]
        term[k] = dk
        for d in range(2, n - shift + 1):
            term[d + shift] = term[d + shift] + br(parts[d])
        j = 1
        while True:
            if j > 1:
                nxt = [zero() for _ in range(n + 1)]
                anyb = False
                for d in range(k, n + 1):
                    if d + shift > n or term[d].is_zero:
                        continue
                    b = br(term[d]) * Rational(1, j)
                    anyb = anyb or not b.is_zero
                    nxt[d + shift] = b
                if not anyb:
                    break
                term = nxt
            for d in range(n + 1):
                if not term[d].is_zero:
                    acc[d] = acc[d] + term[d]
            j += 1
        acc[k] = nk
        parts = acc
        gens.append(to_invariants(g))
    return parts, gens


def normal_form(n):
    return normalize(hamiltonian(n))


def check(n, nf):
    parts, _ = nf
    terms = [len([c for c in p.as_dict().values() if c != 0]) for p in parts]
    val = parts[n].eval({W1: 1, W2: 2, V4: 0})
    return f"check point H{2 * n}: terms {terms[1:]} value {val}"


def main():
    orders = [int(a) for a in sys.argv[1:]] or [4, 8]
    print(f"sympy {sympy.__version__}")
    for n in orders:
        t0 = time.perf_counter()
        nf = normal_form(n)
        first = time.perf_counter() - t0
        print(check(n, nf), flush=True)
        samples = [first]
        while sum(samples) < 2.0 and len(samples) < 20:
            t0 = time.perf_counter()
            normal_form(n)
            samples.append(time.perf_counter() - t0)
        med = statistics.median(samples)
        print(f"sympy point H{2 * n}: median {med * 1e3:.3f} ms over {len(samples)} runs", flush=True)


if __name__ == "__main__":
    main()
