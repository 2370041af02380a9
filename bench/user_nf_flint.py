#!/usr/bin/env python3
"""FLINT peer of crates/birkhoff/benches/user_hamiltonian.rs: the same work as
bench/user_nf_sympy.py (read its docstring for the algorithm: kamnf's
`user_hamiltonian::normal_form` over Q(i) and `lie_certificate::certify` over Q), with
python-flint's fmpq_mpoly (lex order).

FLINT has no multivariate polynomials over Q(i) (python-flint 0.9 has the scalar fmpzi, no
fmpzi_mpoly or Gaussian-rational mpoly), so a polynomial over Q(i) is a pair (re, im) of
fmpq_mpoly and a product is four fmpq_mpoly products, (a + ib)(c + id) = (ac - bd) + i(ad + bc).
The substitutions q = (x + y)/2, p = -i (x - y)/2 (normal form) and x = q + i p, y = q - i p
(certificate) are fmpq_mpoly.compose into a ring with one more variable s standing for i,
followed by a pass over the term list reducing s^2 = -1. python-flint has no operation for
"the homogeneous part of degree d", so the split is done on the term list in Python, as is
the homological equation (term by term, as kamnf does it); everything else is library calls.
The expression is read by SymPy (user_nf_sympy.py, untimed), so SymPy must be installed too.

Prints the same check lines as the Rust benchmark and the SymPy peer, then median times.

Run: python3 bench/user_nf_flint.py [orders...]   (default: 4 5; python-flint 0.9.0 was used)
"""


import flint
from flint import fmpq

from user_nf_sympy import DENSE, QP as SQP  # the same expression, parsed once by SymPy
from user_nf_sympy import bench_main

XY = flint.fmpq_mpoly_ctx.get(("x1", "y1", "x2", "y2"), "lex")
XYS = flint.fmpq_mpoly_ctx.get(("x1", "y1", "x2", "y2", "s"), "lex")
QP = flint.fmpq_mpoly_ctx.get(("q1", "p1", "q2", "p2"), "lex")
QPS = flint.fmpq_mpoly_ctx.get(("q1", "p1", "q2", "p2", "s"), "lex")
IR = flint.fmpq_mpoly_ctx.get(("I1", "I2"), "lex")
ZXY = XY.from_dict({})
ZQP = QP.from_dict({})


def parse(expr, order):
    """H through degree 2N over Q in (q, p) (parsed by SymPy, not timed); (H, a1, a2)."""
    from sympy import sympify

    h = SQP.from_expr(sympify(expr, convert_xor=True))
    d = {e: fmpq(int(c.numerator), int(c.denominator)) for e, c in h.items() if 2 <= sum(e) <= 2 * order}
    h = QP.from_dict(d)
    return h, 2 * d[(2, 0, 0, 0)], 2 * d[(0, 0, 2, 0)]


def drop_s(p, ctx):
    """A polynomial in (vars..., s) with s = i, as (re, im) in ctx (the vars without s)."""
    re, im = {}, {}
    for e, c in p.to_dict().items():
        k = e[-1]
        c = c if k % 4 < 2 else -c
        t = re if k % 2 == 0 else im
        t[e[:-1]] = t.get(e[:-1], 0) + c
    return ctx.from_dict(re), ctx.from_dict(im)


def split(p, n):
    """Homogeneous parts of degree 0..n."""
    parts = [dict() for _ in range(n + 1)]
    for e, c in p.to_dict().items():
        d = sum(e)
        if d <= n:
            parts[d][e] = c
    return [p.context().from_dict(q) for q in parts]


def cmul(a, b):
    return (a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0])


def bracket(f, g):
    """{F, G} = 2i sum_j (F_xj G_yj - F_yj G_xj) on pairs (re, im)."""
    sr, si = ZXY, ZXY
    for x, y in ((0, 1), (2, 3)):
        fx = (f[0].derivative(x), f[1].derivative(x))
        fy = (f[0].derivative(y), f[1].derivative(y))
        gx = (g[0].derivative(x), g[1].derivative(x))
        gy = (g[0].derivative(y), g[1].derivative(y))
        a, b = cmul(fx, gy), cmul(fy, gx)
        sr += a[0] - b[0]
        si += a[1] - b[1]
    return (-2 * si, 2 * sr)


def is_zero(p):
    return p[0].is_zero() and p[1].is_zero()


def lie_transform(parts, g, shift):
    n = len(parts) - 1
    acc = list(parts)
    term = list(parts)
    j = 1
    while True:
        nxt = [(ZXY, ZXY)] * (n + 1)
        anyb = False
        inv = fmpq(1, j)
        for d in range(n + 1):
            if d + shift > n or is_zero(term[d]):
                continue
            b = bracket(g, term[d])
            b = (b[0] * inv, b[1] * inv)
            if not is_zero(b):
                anyb = True
                nxt[d + shift] = (nxt[d + shift][0] + b[0], nxt[d + shift][1] + b[1])
        if not anyb:
            break
        for d in range(n + 1):
            acc[d] = (acc[d][0] + nxt[d][0], acc[d][1] + nxt[d][1])
        term = nxt
        j += 1
    return acc


def normal_form(h, a1, a2, order):
    n = 2 * order
    o1, o2 = a1, -a2
    x1, y1, x2, y2, s = XYS.gens()
    half = fmpq(1, 2)
    hs = h.compose((x1 + y1) * half, -s * (x1 - y1) * half, (x2 + y2) * half, -s * (x2 - y2) * half, ctx=XYS)
    re, im = drop_s(hs, XY)
    parts = list(zip(split(re, n), split(im, n)))
    diag = lambda e: e[0] == e[1] and e[2] == e[3]  # noqa: E731
    parts[2] = tuple(XY.from_dict({e: c for e, c in p.to_dict().items() if diag(e)}) for p in parts[2])
    gens = [(ZXY, ZXY)] * (n + 1)
    for d in range(3, n + 1):
        cre, cim = parts[d][0].to_dict(), parts[d][1].to_dict()
        gre, gim, kre, kim = {}, {}, {}, {}
        for e in set(cre) | set(cim):
            a, b = cre.get(e, fmpq(0)), cim.get(e, fmpq(0))
            lam = o1 * (e[0] - e[1]) - o2 * (e[2] - e[3])  # lambda = i lam
            if lam != 0:
                # -(a + ib)/(i lam) = (i a - b)/lam
                gre[e], gim[e] = -b / lam, a / lam
            elif diag(e):
                kre[e], kim[e] = a, b
            else:
                raise ValueError(f"resonant term {e} at degree {d}")
        g = (XY.from_dict(gre), XY.from_dict(gim))
        parts = lie_transform(parts, g, d - 2)
        kept = (XY.from_dict(kre), XY.from_dict(kim))
        if parts[d] != kept:
            raise ValueError(f"homological equation not solved at degree {d}")
        parts[d] = kept
        gens[d] = g
    out = []
    for k in range(order + 1):
        re, im = parts[2 * k]
        if not im.is_zero():
            raise ValueError(f"complex coefficient in H{2 * k}")
        t = {}
        for e, c in re.to_dict().items():
            if not diag(e):
                raise ValueError(f"a non-normal term survived in H{2 * k}")
            t[(e[0], e[2])] = c * 2 ** (e[0] + e[2])
        out.append(IR.from_dict(t))
    return out, gens


# --- certificate -------------------------------------------------------------------------


def poisson(f, g):
    acc = ZQP
    for q, p in ((0, 1), (2, 3)):
        acc += f.derivative(p) * g.derivative(q) - f.derivative(q) * g.derivative(p)
    return acc


def truncate(p, n):
    return p.context().from_dict({e: c for e, c in p.to_dict().items() if sum(e) <= n})


def lie_apply(h, g, n):
    gs = split(g, n)
    acc = truncate(h, n)
    term = split(acc, n)
    j = 1
    while any(not t.is_zero() for t in term):
        inv = fmpq(1, j)
        nxt = [ZQP] * (n + 1)
        for dg, gd in enumerate(gs):
            if gd.is_zero():
                continue
            for dt, t in enumerate(term):
                if not t.is_zero() and dg + dt >= 2 and dg + dt - 2 <= n:
                    nxt[dg + dt - 2] = nxt[dg + dt - 2] + poisson(gd, t)
        term = [p * inv for p in nxt]
        for t in term:
            acc = acc + t
        j += 1
        if j > 2 * n + 2:
            break
    return acc


def to_real(g):
    q1, p1, q2, p2, s = QPS.gens()
    images = (q1 + s * p1, q1 - s * p1, q2 + s * p2, q2 - s * p2)
    rr, ri = drop_s(g[0].compose(*images, ctx=QPS), QP)
    ir, ii = drop_s(g[1].compose(*images, ctx=QPS), QP)
    # (rr + i ri) + i (ir + i ii)
    if not (ri + ir).is_zero():
        raise ValueError("a generating function is not real")
    return rr - ii


def certify(h, gens, nf, n):
    real = [to_real(g) for g in gens]
    image = truncate(h, n)
    for g in real:
        image = lie_apply(image, g, n)
    q1, p1, q2, p2 = QP.gens()
    half = fmpq(1, 2)
    a1, a2 = (q1 * q1 + p1 * p1) * half, (q2 * q2 + p2 * p2) * half
    nfq = ZQP
    for p in nf:
        nfq += p.compose(a1, a2, ctx=QP)
    nfq = truncate(nfq, n)
    if image != nfq:
        raise ValueError("the certificate fails")
    return max(len(image), len(nfq))


def check_line(nf, order):
    terms = [len(p) for p in nf[1:]]
    value = nf[order](fmpq(1), fmpq(2))
    return f"check user H{2 * order}: terms {terms} value {value}"


def main():
    bench_main(
        "flint",
        f"python-flint {flint.__version__}",
        parse,
        normal_form,
        certify,
        check_line,
        max_runs=50,
    )


if __name__ == "__main__":
    main()
