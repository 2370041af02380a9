#!/usr/bin/env python3
"""FLINT peer of crates/birkhoff/benches/normal_form.rs: the symbolic normal form H2..H_{2N}
of eq. (HamToBeNormaled), symbolic in f1, f2, mu: the same normal form as kamnf's
`consolidate::symbolic_fast` (which runs the even representation of module reversible of
crates/birkhoff), by the design that is strongest on FLINT:

1. time scaling and homogeneity: compute H/(f1+f2) at G = f1 - f2 = 1 with m = mu/F,
   F = f1 + f2 (one parameter fewer), a polynomial over Q in (w1, w2, v4, F, m);
2. charge grading: with Y = v4 + i v3 (charge 1 under the SO(2) flow of H2, Y Ybar =
   4 w1 w2 = r2), a part of degree d is sum_c A_c(w1, w2, F, m) Y^c, |c| <= d, A_c of
   degree d - |c| in w: the relation is built in (Y^a Ybar^b = r2^min(a,b) Y^(a-b), a
   monomial), and {w_i, Y} = i Y, {Y, Ybar} = -4i (w1 + w2);
3. reality symmetry: H is real and even under the reversor v3 -> -v3, so A_(-c) = A_c and
   only c >= 0 is stored and computed; a generating function is G = sum_c i g_c Y^c with
   g_(-c) = -g_c, stored for c >= 1;
4. the homological operator is diagonal: {i g_c Y^c, H2} = c Omega g_c Y^c, so
   g_c = -A_c/(c Omega) and the normal form part is A_0;
5. a bracket {G, T} is, per pair of charges (a >= 1, b >= 0), the three products
   X = g_a S(T_b), P = S(g_a) T_b, Z = u_a T_b with S = d/dw1 + d/dw2 and
   u_a = r2 S(g_a) + 4a (w1 + w2) g_a: charge a + b gets a X - b P, charge |a - b| gets
   b r2^(m-1) Z + a r2^m X (m = min(a, b); twice at a = b);
6. back to (f1, f2, mu): c w^a F^i m^j of part d is c F^(1+i-j) G^(2d-i) mu^j; for each
   (w1, w2) monomial a numerator polynomial in f1, f2, mu over the smallest powers of
   f1 + f2 and f1 - f2 that clear it (kamnf's canonical Param form).

Denominators: by default the components are fmpq_mpoly (FLINT's content times an integer
polynomial). `--one-denominator` makes every component of a grade an fmpz_mpoly over the
grade's one integer denominator D_d, fixed before the Lie series: D_d = L^(2(d-2)) with
L = 4 lcm(1..N) for d >= 2 (so a generator over D_k 4c divides D_k L, a bracket of grades
k and d lands exactly over D_(k+d-1) / L, and the 1/j of the series is absorbed by the spare
L): additions never rescale; measured 2 to 4 times slower (the fixed powers of L make the
integers far longer than the true denominators, which are small).

Prints, per order, a check line (number of terms of every H_{2k} in (w1, w2), and the value
of H_{2N} at w1 = 1, w2 = 2, f1 = 3, f2 = 1, mu = 1/2) that the Rust benchmark prints too,
then the time (median of several runs).

Run: python3 bench/nf_flint.py [--one-denominator] [orders...]   (default: 4 8 12 16; python-flint 0.9.0)
"""

import statistics
import sys
import time
from math import comb, lcm

import flint
from flint import fmpq, fmpz

NAMES5 = ("w1", "w2", "v4", "F", "m")
CTX5 = flint.fmpq_mpoly_ctx.get(NAMES5, "lex")
NAMES = ("w1", "w2", "F", "m")
QCTX = flint.fmpq_mpoly_ctx.get(NAMES, "lex")
ZCTX = flint.fmpz_mpoly_ctx.get(NAMES, "lex")
PCTX = flint.fmpq_mpoly_ctx.get(("f1", "f2", "mu"), "lex")


def series(n):
    """Coefficients to t^n of f = 1/(1 + sqrt(1 - t)), t f^2 and sqrt(1 - t) - 1 + t/2."""
    sq = [fmpq(1)]
    for k in range(1, n + 1):
        sq.append(sq[-1] * (fmpq(1, 2) - (k - 1)) / k * -1)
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


def even_hamiltonian(n):
    """H/F at G = 1 in (w1, w2, v4, F, m), v3^2 eliminated (the form kamnf builds)."""
    w1, w2, v4, F, m = CTX5.gens()
    f, tf2, g = series(n)
    s = w1 + w2 + v4
    lam = 4 * F * (w2 - w1)
    F2 = F * F
    h = (w1 + w2 - v4) - 8 * F2 * (4 * w1 * w2 - v4 * v4) - (F2 - 1) * s
    rho = 8 * F2 * s
    rho_k = CTX5.from_dict({(0, 0, 0, 0, 0): 1})
    for k in range(n + 1):
        c = tf2[k] / 2 + g[k] * m
        if k < n:
            c = c - f[k] * lam
        h += c * rho_k
        rho_k = rho_k * rho
    return h


def charges(h, n):
    """The components A_c, c = 0..d, of every part d = 0..n, as dicts over Q:
    v4^e = 2^-e sum_j binom(e, j) r2^min(j, e-j) Y^(2j-e)."""
    comps = [[dict() for _ in range(d + 1)] for d in range(n + 1)]
    for (a, b, e, i, j), q in h.to_dict().items():
        d = a + b + e
        if d > n:
            continue
        base = q / fmpq(2) ** e
        for jj in range((e + 1) // 2, e + 1):
            c, mn = 2 * jj - e, e - jj
            key = (a + mn, b + mn, i, j)
            t = comps[d][c]
            t[key] = t.get(key, 0) + base * comb(e, jj) * 4**mn
    return comps


class Grades:
    """Polynomial arithmetic of the components, with the denominators of one design."""

    def __init__(self, n, integer):
        self.integer = integer
        self.ctx = ZCTX if integer else QCTX
        L = 4 * lcm(*range(1, n + 1))
        self.L = fmpz(L)
        # D_d = L^(2(d-2)) for d >= 2 (grades 0 and 1 never enter a product)
        self.den = [fmpz(1)] * 2 + [self.L ** (2 * (d - 2)) for d in range(2, n + 1)]
        w1, w2, _, _ = self.ctx.gens()
        self.w1, self.w2 = w1, w2
        self.ws = w1 + w2
        self.zero = self.ctx.from_dict({})

    def from_q(self, d, comp):
        if not self.integer:
            return QCTX.from_dict(comp)
        den = self.den[d]
        out = {}
        for k, q in comp.items():
            v = q * den
            assert v.q == 1, "the grade's denominator clears every coefficient"
            out[k] = v.p
        return ZCTX.from_dict(out)

    def to_q(self, d, p):
        if not self.integer:
            return p
        den = self.den[d]
        return QCTX.from_dict({k: fmpq(c) / den for k, c in p.to_dict().items()})


def r2pow(ctx, mm):
    """(4 w1 w2)^mm."""
    return ctx.from_dict({(mm, mm, 0, 0): 4**mm})


def normalize(parts, n, gr, omega=4):
    """Lie series degree by degree on the charge components; returns the parts A_0."""
    ctx = gr.ctx
    r2p = [r2pow(ctx, mm) for mm in range(n + 2)]
    S = lambda p: p.derivative(0) + p.derivative(1)
    for k in range(2, n + 1):
        hk = parts[k]
        # generator: g_c = -A_c/(c Omega), over D_k L (integer mode: times L/(c Omega))
        if gr.integer:
            g = [None] + [-hk[c] * (gr.L // (c * omega)) for c in range(1, k + 1)]
        else:
            g = [None] + [-hk[c] / (c * omega) for c in range(1, k + 1)]
        sg = [None] + [S(x) for x in g[1:]]
        u = [None] + [r2p[1] * sg[a] + 4 * a * gr.ws * g[a] for a in range(1, k + 1)]
        act = [a for a in range(1, k + 1) if not g[a].is_zero()]

        def br(t, d):
            """{G, T} for T of grade d, as grade d + k - 1 (integer mode: over D_(d+k-1)/L)."""
            out = [gr.zero] * (d + k)
            st = [S(x) for x in t]
            for a in act:
                ga, sga, ua = g[a], sg[a], u[a]
                for b in range(len(t)):
                    tb = t[b]
                    if tb.is_zero():
                        continue
                    x = ga * st[b]
                    if b == 0:
                        out[a] += a * x
                        continue
                    p = sga * tb
                    z = ua * tb
                    if a + b < d + k:  # else both products vanish (w-free factors)
                        out[a + b] += a * x - b * p
                    mm = min(a, b)
                    diff = b * r2p[mm - 1] * z + a * r2p[mm] * x
                    if a == b:
                        out[0] += 2 * diff
                    else:
                        out[abs(a - b)] += diff
            return out

        shift = k - 1
        acc = [list(p) for p in parts]
        # j = 1: {G, H2} = N_k - H_k; {G, H_d} for d >= 2
        term = [None] * (n + 1)
        term[k] = [gr.zero] + [-x for x in hk[1:]]
        spare = [None] * (n + 1)  # the bracket's spare factor L, per grade
        for d in range(2, n - shift + 1):
            term[d + shift] = br(parts[d], d)
            spare[d + shift] = True
        j = 1
        while True:
            if j > 1:
                nxt = [None] * (n + 1)
                anyb = False
                for d in range(k, n + 1):
                    if d + shift > n or term[d] is None:
                        continue
                    b = br(term[d], d)
                    # over D/L; the series' 1/j is absorbed into L
                    if gr.integer:
                        f = gr.L // j
                        b = [x * f for x in b]
                    else:
                        b = [x / j for x in b]
                    if any(not x.is_zero() for x in b):
                        anyb = True
                        nxt[d + shift] = b
                if not anyb:
                    break
                term = nxt
            elif gr.integer:
                for d in range(n + 1):
                    if spare[d]:
                        term[d] = [x * gr.L for x in term[d]]
            for d in range(n + 1):
                if term[d] is not None:
                    row = acc[d]
                    for c, x in enumerate(term[d]):
                        row[c] += x
            j += 1
        acc[k] = [hk[0]]
        parts = acc
    return [gr.to_q(d, p[0]) for d, p in enumerate(parts)]


def to_param(h):
    """Per part (a polynomial in w1, w2, F, m), {(a1, a2): (numerator in f1, f2, mu,
    exponent of F, exponent of G in the denominator)}."""
    f1, f2, mu = PCTX.gens()
    FF, GG = f1 + f2, f1 - f2
    fpow, gpow = [PCTX.from_dict({(0, 0, 0): 1})], [PCTX.from_dict({(0, 0, 0): 1})]
    out = []
    for d, part in enumerate(h):
        by_w = {}
        for e, c in part.to_dict().items():
            by_w.setdefault((e[0], e[1]), []).append((e[2], e[3], c))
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


def symbolic(n, integer=True):
    gr = Grades(n, integer)
    comps = charges(even_hamiltonian(n), n)
    parts = [[gr.from_q(d, c) for c in g] for d, g in enumerate(comps)]
    return to_param(normalize(parts, n, gr))


def check(n, nf):
    terms = [len(p) for p in nf]
    pt = (fmpq(3), fmpq(1), fmpq(1, 2))
    w = (fmpq(1), fmpq(2))
    val = fmpq(0)
    for (a1, a2), (num, ef, eg) in nf[n].items():
        v = num(*pt) / ((pt[0] + pt[1]) ** ef * (pt[0] - pt[1]) ** eg)
        val += v * w[0] ** a1 * w[1] ** a2
    return f"check symbolic H{2 * n}: terms {terms[1:]} value {val}"


def timeit(fn, min_time=2.0, min_runs=3, max_runs=200, warm=True):
    if warm:
        fn()
    samples, cpu = [], []
    start = time.perf_counter()
    while len(samples) < min_runs or (
        time.perf_counter() - start < min_time and len(samples) < max_runs
    ):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        samples.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(samples), statistics.median(cpu), len(samples)


def main():
    args = sys.argv[1:]
    integer = "--one-denominator" in args
    orders = [int(a) for a in args if not a.startswith("--")] or [4, 8, 12, 16]
    mode = "fmpz over one denominator a grade" if integer else "fmpq_mpoly components"
    print(f"python-flint {flint.__version__} ({mode})")
    for n in orders:
        print(check(n, symbolic(n, integer)), flush=True)
        # from H32 on, the check run is the warm-up and one timed run follows (a run takes
        # seconds; on a loaded machine, minutes)
        big = n >= 16
        med, cpu, runs = timeit(
            lambda: symbolic(n, integer),
            min_time=0.0 if big else 2.0,
            min_runs=1 if big else 3,
            warm=not big,
        )
        print(
            f"flint symbolic H{2 * n}: median {med * 1e3:.3f} ms over {runs} runs"
            f" (CPU {cpu * 1e3:.3f} ms: the figure to compare on a loaded machine)",
            flush=True,
        )


if __name__ == "__main__":
    main()
