#!/usr/bin/env python3
"""SymPy peer of crates/birkhoff/benches/user_hamiltonian.rs: the exact complex Birkhoff
normal form of a user's Hamiltonian (what `kamnf birkhoff --hamiltonian EXPR --order N`
computes), by the same algorithm as kamnf's `user_hamiltonian::normal_form`
(`complex_birkhoff::normalize_until_resonance`), and its certificate, by the same algorithm
as `lie_certificate::certify`.

Normal form (over Q(i)):
- H in (q1, p1, q2, p2) over Q with quadratic part a1 (q1^2+p1^2)/2 + a2 (q2^2+p2^2)/2; the
  engine's frequencies are omega1 = a1, omega2 = -a2;
- complex coordinates x_j = q_j + i p_j, y_j = q_j - i p_j, i.e. H is composed with
  q = (x + y)/2, p = -i (x - y)/2, and split into homogeneous parts of degree 0..2N;
- bracket {F, G} = 2i sum_j (F_xj G_yj - F_yj G_xj) (the q, p bracket
  F_p G_q - F_q G_p of crates/birkhoff/src/invariants.rs);
- at each degree d = 3..2N, term by term: a monomial x1^a y1^b x2^c y2^d with
  lambda = i (omega1 (a-b) - omega2 (c-d)) != 0 goes into G_d with coefficient -c/lambda,
  the others (functions of x_j y_j here: the frequencies are non-resonant through H10) stay;
- then the Lie transform exp(ad G_d) of all parts, truncated at degree 2N (kamnf's
  lie_series::lie_transform: term_j = {G_d, term_{j-1}}/j part by part, the part of degree k
  going to degree k + d - 2), and the degree-d part replaced by the kept terms (checked equal);
- x1^a y1^a x2^b y2^b = 2^(a+b) I1^a I2^b.

Certificate (over Q, in (q, p)): each G_d converted to (q, p) by x = q + i p, y = q - i p and
checked real; exp(ad G_d) applied in turn to H with {F, G} = F_p G_q - F_q G_p (a plain loop
over homogeneous parts, like lie_certificate::lie_apply); the result compared with
H2 + ... + H_2N expanded back in (q, p) with I_j = (q_j^2 + p_j^2)/2.

Arithmetic: SymPy's sparse polynomial rings (sympy.polys.rings.ring, PolyElement: a dict
from exponent tuples to coefficients, the fastest exact multivariate arithmetic SymPy has) in
lex order, over the Gaussian rationals QQ_I (GaussianRational: a pair of QQ elements) for the
normal form and over QQ for the certificate. SymPy picks its ground types itself (python-flint
if installed, else gmpy2, else pure Python); the script prints which.

Prints, per order, the check lines that the Rust benchmark prints too (the number of terms of
every H_{2k}, k = 1..N, in (I1, I2) and the exact value of H_{2N} at I1 = 1, I2 = 2; the
number of coefficients the certificate compared), then median times.

Run: python3 bench/user_nf_sympy.py [orders...]   (default: 4 5; sympy 1.14 was used)
"""

import statistics
import sys
import time

import sympy
from sympy import QQ, QQ_I, sympify
from sympy.external.gmpy import GROUND_TYPES
from sympy.polys.rings import ring

DENSE = (
    "(q1^2+p1^2)/2 - 7/11*(q2^2+p2^2)/2 + (q1+p2+q2)^3/3"
    " + (q1 - p1 + 2*q2 + p2)^4 + q1*p1*q2*p2"
)

XY, X1, Y1, X2, Y2 = ring("x1,y1,x2,y2", QQ_I, "lex")
QPI, QI1, PI1, QI2, PI2 = ring("q1,p1,q2,p2", QQ_I, "lex")
QP, Q1, P1, Q2, P2 = ring("q1,p1,q2,p2", QQ, "lex")
IR, I1, I2 = ring("I1,I2", QQ, "lex")
I = QQ_I(0, 1)


def parse(expr, order):
    """H through degree 2N, constant term dropped; (H, a1, a2)."""
    h = QP.from_expr(sympify(expr, convert_xor=True))
    h = QP.from_dict({e: c for e, c in h.items() if 2 <= sum(e) <= 2 * order})
    a1 = h.coeff(Q1**2) * 2
    a2 = h.coeff(Q2**2) * 2
    return h, a1, a2


def compose(h, images, ring_):
    """h (a PolyElement of another ring) at the images (PolyElements of ring_)."""
    powers = [[ring_.one] for _ in images]
    out = ring_.zero
    for e, c in h.items():
        m = ring_.one
        for k, ek in enumerate(e):
            while len(powers[k]) <= ek:
                powers[k].append(powers[k][-1] * images[k])
            if ek:
                m = m * powers[k][ek]
        out += m.mul_ground(ring_.domain.convert(c))
    return out


def homogeneous_parts(p, n):
    parts = [dict() for _ in range(n + 1)]
    for e, c in p.items():
        d = sum(e)
        if d <= n:
            parts[d][e] = c
    return [p.ring.from_dict(q) for q in parts]


def bracket(f, g):
    """{F, G} = 2i sum_j (F_xj G_yj - F_yj G_xj)."""
    acc = XY.zero
    for x, y in ((X1, Y1), (X2, Y2)):
        acc += f.diff(x) * g.diff(y) - f.diff(y) * g.diff(x)
    return acc.mul_ground(2 * I)


def lie_transform(parts, g, shift):
    """exp(ad G) of all parts, truncated at len(parts) - 1 (lie_series::lie_transform)."""
    n = len(parts) - 1
    acc = list(parts)
    term = list(parts)
    j = 1
    while True:
        nxt = [XY.zero] * (n + 1)
        anyb = False
        inv = QQ_I(QQ(1, j), 0)
        for d in range(n + 1):
            if d + shift > n or not term[d]:
                continue
            b = bracket(g, term[d]).mul_ground(inv)
            if b:
                anyb = True
                nxt[d + shift] = nxt[d + shift] + b
        if not anyb:
            break
        for d in range(n + 1):
            acc[d] = acc[d] + nxt[d]
        term = nxt
        j += 1
    return acc


def normal_form(h, a1, a2, order):
    """(H_0, H_2, ..., H_2N in (I1, I2) over QQ, generating functions G_0..G_2N in (x, y))."""
    n = 2 * order
    o1, o2 = a1, -a2
    half = QQ_I(QQ(1, 2), 0)
    images = [
        (X1 + Y1).mul_ground(half),
        (X1 - Y1).mul_ground(-I * half),
        (X2 + Y2).mul_ground(half),
        (X2 - Y2).mul_ground(-I * half),
    ]
    parts = homogeneous_parts(compose(h, images, XY), n)
    parts[2] = XY.from_dict({e: c for e, c in parts[2].items() if e[0] == e[1] and e[2] == e[3]})
    gens = [XY.zero] * (n + 1)
    for d in range(3, n + 1):
        g, kept = {}, {}
        for e, c in parts[d].items():
            lam = o1 * (e[0] - e[1]) - o2 * (e[2] - e[3])  # lambda = i * lam
            if lam:
                g[e] = -c / (I * QQ_I(lam, 0))
            elif e[0] == e[1] and e[2] == e[3]:
                kept[e] = c
            else:
                raise ValueError(f"resonant term {e} at degree {d}")
        g = XY.from_dict(g)
        parts = lie_transform(parts, g, d - 2)
        kept = XY.from_dict(kept)
        if parts[d] != kept:
            raise ValueError(f"homological equation not solved at degree {d}")
        parts[d] = kept
        gens[d] = g
    out = []
    for k in range(order + 1):
        t = {}
        for e, c in parts[2 * k].items():
            if e[0] != e[1] or e[2] != e[3] or c.y != 0:
                raise ValueError(f"a non-normal term survived in H{2 * k}")
            t[(e[0], e[2])] = c.x * 2 ** (e[0] + e[2])
        out.append(IR.from_dict(t))
    return out, gens


# --- certificate (lie_certificate.rs) ---------------------------------------------------


def poisson(f, g):
    """{F, G} = sum_j F_pj G_qj - F_qj G_pj."""
    acc = QP.zero
    for q, p in ((Q1, P1), (Q2, P2)):
        acc += f.diff(p) * g.diff(q) - f.diff(q) * g.diff(p)
    return acc


def lie_apply(h, g, max_degree):
    n = max_degree
    gs = homogeneous_parts(g, n)
    acc = QP.from_dict({e: c for e, c in h.items() if sum(e) <= n})
    term = homogeneous_parts(acc, n)
    j = 1
    while any(term):
        inv = QQ(1, j)
        nxt = [QP.zero] * (n + 1)
        for dg, gd in enumerate(gs):
            if not gd:
                continue
            for dt, t in enumerate(term):
                if t and dg + dt >= 2 and dg + dt - 2 <= n:
                    nxt[dg + dt - 2] = nxt[dg + dt - 2] + poisson(gd, t)
        term = [p.mul_ground(inv) for p in nxt]
        for t in term:
            acc = acc + t
        j += 1
        if j > 2 * n + 2:
            break
    return acc


def to_real(g):
    images = [QI1 + I * PI1, QI1 - I * PI1, QI2 + I * PI2, QI2 - I * PI2]
    gq = compose(g, images, QPI)
    t = {}
    for e, c in gq.items():
        if c.y != 0:
            raise ValueError("a generating function is not real")
        t[e] = c.x
    return QP.from_dict(t)


def certify(h, gens, nf, max_degree):
    """The number of compared coefficients, or an exception."""
    real = [to_real(g) for g in gens]
    image = QP.from_dict({e: c for e, c in h.items() if sum(e) <= max_degree})
    for g in real:
        image = lie_apply(image, g, max_degree)
    half = QQ(1, 2)
    actions = [(Q1**2 + P1**2).mul_ground(half), (Q2**2 + P2**2).mul_ground(half)]
    nfq = QP.zero
    for p in nf:
        nfq += compose(p, actions, QP)
    nfq = QP.from_dict({e: c for e, c in nfq.items() if sum(e) <= max_degree})
    if image != nfq:
        raise ValueError("the certificate fails")
    return max(len(image), len(nfq))


def check_line(nf, order):
    terms = [len(p) for p in nf[1:]]
    value = nf[order](QQ(1), QQ(2))
    return f"check user H{2 * order}: terms {terms} value {value}"


def median_time(f, min_runs=3, min_total=2.0, max_runs=20):
    samples = []
    while len(samples) < min_runs or (sum(samples) < min_total and len(samples) < max_runs):
        t0 = time.perf_counter()
        f()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), len(samples)


def bench_main(label, version, parse, normal_form, certify, check_line, max_runs=20):
    """The peers' common driver: check lines for every order first, then the timings."""
    orders = [int(a) for a in sys.argv[1:]] or [4, 5]
    print(version)
    cases = []
    for order in orders:
        h, a1, a2 = parse(DENSE, order)
        nf, gens = normal_form(h, a1, a2, order)
        compared = certify(h, gens, nf, 2 * order)
        print(check_line(nf, order), flush=True)
        print(f"check user H{2 * order}: certificate: {compared} coefficients compared", flush=True)
        cases.append((order, h, a1, a2, nf, gens))
    for order, h, a1, a2, nf, gens in cases:
        med, runs = median_time(lambda: normal_form(h, a1, a2, order), max_runs=max_runs)
        print(f"{label} user_nf/N{order}: median {med * 1e3:.2f} ms over {runs} runs", flush=True)
        med, runs = median_time(lambda: certify(h, gens, nf, 2 * order), max_runs=max_runs)
        print(f"{label} user_cert/N{order}: median {med * 1e3:.2f} ms over {runs} runs", flush=True)


def main():
    bench_main(
        "sympy",
        f"sympy {sympy.__version__} (ground types {GROUND_TYPES})",
        parse,
        normal_form,
        certify,
        check_line,
    )


if __name__ == "__main__":
    main()
