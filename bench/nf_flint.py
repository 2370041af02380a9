#!/usr/bin/env python3
"""FLINT peer of crates/birkhoff/benches/normal_form.rs: the symbolic normal form H2..H_{2N}
of eq. (HamToBeNormaled), symbolic in f1, f2, mu, by the same algorithm as kamnf's
`consolidate::symbolic_fast` (modules consolidate and reversible of crates/birkhoff):

1. time scaling and homogeneity: compute H/(f1+f2) at G = f1 - f2 = 1 with m = mu/F,
   F = f1 + f2, a polynomial over Q in (w1, w2, v4, F, m);
2. the reversor v3 -> -v3: H is even in v3, so with v3^2 = 4 w1 w2 - v4^2 every part is a
   polynomial in (w1, w2, v4) and a generating function is G = v3 g(w1, w2, v4);
3. Lie series degree by degree: the homological equation solved by the top-down recurrence
   g_{c-1} = (4 (c+1) w1 w2 g_{c+1} - r_c)/c on the coefficients of v4^c; brackets as
   {G, T} = alpha S_T - beta T_4 with alpha = (N_k - H_k)/4 and beta = R S_g + 2(w1+w2) g,
   R = 4 w1 w2 - v4^2, S = d/dw1 + d/dw2; {G, H_1} = N_k - H_k is not recomputed;
4. back to (f1, f2, mu): c w^a F^i m^j of part d is c F^(1+i-j) G^(2d-i) mu^j; for each
   (w1, w2) monomial a numerator polynomial in f1, f2, mu over the smallest powers of
   f1 + f2 and f1 - f2 that clear it (kamnf's canonical Param form).

Polynomials are fmpq_mpoly in lex order. python-flint has no operation for "the part of
degree d in some variables" or "the coefficient of v4^c", so those two splits are done on
the term list in Python (kamnf does them on its packed term list too).

Prints, per order, a check line (number of terms of every H_{2k} in (w1, w2), and the value
of H_{2N} at w1 = 1, w2 = 2, f1 = 3, f2 = 1, mu = 1/2) that the Rust benchmark prints too,
then the time (median of several runs).

Run: python3 bench/nf_flint.py [orders...]   (default: 4 8 12 16; needs python-flint 0.9.0)
"""

import statistics
import sys
import time

import flint
from flint import fmpq

NAMES = ("w1", "w2", "v4", "F", "m")
CTX = flint.fmpq_mpoly_ctx.get(NAMES, "lex")
PCTX = flint.fmpq_mpoly_ctx.get(("f1", "f2", "mu"), "lex")


def series(n):
    """Coefficients to t^n of f = 1/(1 + sqrt(1 - t)), t f^2 and sqrt(1 - t) - 1 + t/2."""
    # sqrt(1 - t) = sum binom(1/2, k) (-t)^k
    sq = [fmpq(1)]
    for k in range(1, n + 1):
        sq.append(sq[-1] * (fmpq(1, 2) - (k - 1)) / k * -1)
    # f = 1 / (1 + sq): invert the series a = 1 + sq (a0 = 2)
    a = [fmpq(2)] + sq[1:]
    f = [fmpq(1, 2)]
    for k in range(1, n + 1):
        s = sum((a[i] * f[k - i] for i in range(1, k + 1)), fmpq(0))
        f.append(-s / a[0])
    ff = [sum((f[i] * f[k - i] for i in range(k + 1)), fmpq(0)) for k in range(n + 1)]
    tf2 = [fmpq(0)] + ff[:n]
    g = list(sq)
    g[0] = fmpq(0)
    if n >= 1:
        g[1] += fmpq(1, 2)
    return f, tf2, g


def split_w_degree(h, n):
    """Parts of degree 0..n in (w1, w2, v4)."""
    parts = [dict() for _ in range(n + 1)]
    for e, c in h.to_dict().items():
        d = e[0] + e[1] + e[2]
        if d <= n:
            parts[d][e] = c
    return [CTX.from_dict(p) for p in parts]


def even_hamiltonian(n):
    w1, w2, v4, F, m = CTX.gens()
    f, tf2, g = series(n)
    s = w1 + w2 + v4
    lam = 4 * F * (w2 - w1)
    F2 = F * F
    h = (w1 + w2 - v4) - 8 * F2 * (4 * w1 * w2 - v4 * v4) - (F2 - 1) * s
    rho = 8 * F2 * s
    rho_k = CTX.from_dict({(0, 0, 0, 0, 0): 1})
    for k in range(n + 1):
        c = tf2[k] / 2 + g[k] * m
        if k < n:
            c = c - f[k] * lam
        h += c * rho_k
        rho_k = rho_k * rho
    return split_w_degree(h, n)


def solve(r):
    """L(v3 g) = r - N: (g, N)."""
    w1, w2, v4, F, m = CTX.gens()
    d = r.to_dict()
    top = max((e[2] for e in d), default=0)
    rc = [dict() for _ in range(top + 1)]
    for e, c in d.items():
        rc[e[2]][(e[0], e[1], 0, e[3], e[4])] = c
    rc = [CTX.from_dict(x) for x in rc]
    w12 = w1 * w2
    g = [CTX.from_dict({}) for _ in range(top + 2)]
    for c in range(top, 0, -1):
        up = g[c + 1] * w12 * (4 * (c + 1)) if c + 1 <= top else 0
        g[c - 1] = (up - rc[c]) / c
    nk = rc[0] - 4 * w12 * g[1] if top >= 1 else rc[0]
    gp = CTX.from_dict({})
    v4c = CTX.from_dict({(0, 0, 0, 0, 0): 1})
    for c in range(top + 1):
        if not g[c].is_zero():
            gp += g[c] * v4c
        v4c = v4c * v4
    return gp, nk


def normalize(parts, omega):
    w1, w2, v4, F, m = CTX.gens()
    n = len(parts) - 1
    rel = 4 * w1 * w2 - v4 * v4
    for k in range(2, n + 1):
        gp, nk = solve(parts[k])
        g = gp * (-1 / fmpq(omega))
        dk = nk - parts[k]
        alpha = dk / omega
        beta = rel * (g.derivative(0) + g.derivative(1)) + 2 * (w1 + w2) * g

        def br(t):
            t4 = t.derivative(2)
            a = alpha * (t.derivative(0) + t.derivative(1))
            return a if t4.is_zero() else a - beta * t4

        shift = k - 1
        acc = list(parts)
        term = [None] * (n + 1)
        term[k] = dk
        for d in range(2, n - shift + 1):
            b = br(parts[d])
            term[d + shift] = b if term[d + shift] is None else term[d + shift] + b
        j = 1
        while True:
            if j > 1:
                nxt = [None] * (n + 1)
                anyb = False
                for d in range(k, n + 1):
                    if d + shift > n or term[d] is None or term[d].is_zero():
                        continue
                    b = br(term[d]) / j
                    if not b.is_zero():
                        anyb = True
                    nxt[d + shift] = b
                if not anyb:
                    break
                term = nxt
            for d in range(n + 1):
                if term[d] is not None and not term[d].is_zero():
                    acc[d] = acc[d] + term[d]
            j += 1
        acc[k] = nk
        parts = acc
    return parts


def to_param(h):
    """Per part, {(a1, a2): (numerator in f1, f2, mu, exponent of F, exponent of G in the
    denominator)}."""
    f1, f2, mu = PCTX.gens()
    FF, GG = f1 + f2, f1 - f2
    fpow, gpow = [PCTX.from_dict({(0, 0, 0): 1})], [PCTX.from_dict({(0, 0, 0): 1})]
    out = []
    for d, part in enumerate(h):
        by_w = {}
        for e, c in part.to_dict().items():
            by_w.setdefault((e[0], e[1]), []).append((e[3], e[4], c))
        res = {}
        for key, cs in sorted(by_w.items(), reverse=True):
            fmin = min(1 + i - j for i, j, _ in cs)
            gmin = min(2 * d - i for i, _, _ in cs)
            fs, gs = min(fmin, 0), min(gmin, 0)
            num = PCTX.from_dict({})
            for i, j, c in cs:
                a, b = 1 + i - j - fs, 2 * d - i - gs
                while len(fpow) <= a:
                    fpow.append(fpow[-1] * FF)
                while len(gpow) <= b:
                    gpow.append(gpow[-1] * GG)
                num += fpow[a] * gpow[b] * PCTX.from_dict({(0, 0, j): c})
            res[key] = (num, -fs, -gs)
        out.append(res)
    return out


def symbolic(n):
    parts = even_hamiltonian(n)
    return to_param(normalize(parts, 4))


def check(n, nf):
    terms = [len(p) for p in nf]
    pt = (fmpq(3), fmpq(1), fmpq(1, 2))
    w = (fmpq(1), fmpq(2))
    val = fmpq(0)
    for (a1, a2), (num, ef, eg) in nf[n].items():
        v = num(*pt) / ((pt[0] + pt[1]) ** ef * (pt[0] - pt[1]) ** eg)
        val += v * w[0] ** a1 * w[1] ** a2
    return f"check symbolic H{2 * n}: terms {terms[1:]} value {val}"


def timeit(fn, min_time=2.0, min_runs=3, max_runs=200):
    fn()
    samples = []
    start = time.perf_counter()
    while len(samples) < min_runs or (
        time.perf_counter() - start < min_time and len(samples) < max_runs
    ):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), len(samples)


def main():
    orders = [int(a) for a in sys.argv[1:]] or [4, 8, 12, 16]
    print(f"python-flint {flint.__version__}")
    for n in orders:
        print(check(n, symbolic(n)), flush=True)
        med, runs = timeit(lambda: symbolic(n), min_time=2.0 if n < 16 else 0.0)
        print(f"flint symbolic H{2 * n}: median {med * 1e3:.3f} ms over {runs} runs", flush=True)


if __name__ == "__main__":
    main()
