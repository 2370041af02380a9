#!/usr/bin/env python3
"""FLINT peer of crates/poly/benches/mul.rs: the same products with python-flint.

- z_pow10, q_pow10: f * (f + 1), f = (1 + x + y + z + t)^10, fmpz_mpoly and fmpq_mpoly;
- z_pow20, q_pow20: the same with f = (1 + x + y + z + t)^20;
- z_pow30: the same over Z with f = (1 + x + y + z + t)^30 (about 10 s a product: 5 runs);
- param_grade8: two dense grade-8 polynomials in x, y, z, t whose coefficients are
  polynomials in f1, f2, mu divided by (f1+f2) or (f1-f2)^2. FLINT has no such coefficient
  ring, so the peer multiplies, in fmpq_mpoly with the 7 variables x, y, z, t, f1, f2, mu,
  the numerators after bringing each factor to a common denominator (f1+f2)^a (f1-f2)^b.
  The inputs come from the same 64-bit LCG as the Rust side.

Only the product is timed (f + 1 and the numerators are built beforehand). Before timing,
every product's number of terms and a value are printed, to compare with the Rust output.

Run: python3 bench/poly_flint.py [--threads N] [CASE ...]
(needs python-flint; the tables were made with 0.9.0). --threads sets FLINT's thread count
(flint.ctx.threads, default 1); CASE names select cases by substring (z_pow30, param, ...).
"""

import statistics
import sys
import time

import flint

MASK = (1 << 64) - 1


class Lcg:
    """The generator of the Rust benchmark: state = 6364136223846793005 * state + 1442695040888963407."""

    def __init__(self, seed):
        self.s = seed & MASK

    def next(self):
        self.s = (self.s * 6364136223846793005 + 1442695040888963407) & MASK
        return self.s >> 33


def grade8_data(g):
    """One factor: [(exps of x,y,z,t), [(exps of f1,f2,mu), int coefficient], (a, b))], with
    the coefficient divided by (f1+f2)^a (f1-f2)^b. Must match `grade8_data` in mul.rs."""
    out = []
    for a in range(9):
        for b in range(9 - a):
            for c in range(9 - a - b):
                for d in range(9 - a - b - c):
                    terms = []
                    for _ in range(1 + g.next() % 3):
                        e1 = g.next() % 4
                        e2 = g.next() % (4 - e1)
                        e3 = g.next() % (4 - e1 - e2)
                        k = int(g.next() % 9) - 4
                        terms.append(((e1, e2, e3), k if k != 0 else 5))
                    r = g.next() % 4
                    den = (1, 0) if r == 2 else (0, 2) if r == 3 else (0, 0)
                    out.append(((a, b, c, d), terms, den))
    return out


def numerator(ctx, data):
    """sum_m x^m * c_m * (f1+f2)^(A-a_m) (f1-f2)^(B-b_m), and (A, B)."""
    x, y, z, t, f1, f2, mu = ctx.gens()
    A = max(d[0] for _, _, d in data)
    B = max(d[1] for _, _, d in data)
    p, q = f1 + f2, f1 - f2
    num = ctx.from_dict({})
    for (a, b, c, d), terms, (da, db) in data:
        coeff = ctx.from_dict({})
        for (e1, e2, e3), k in terms:  # exponents may repeat: add, as the Rust side does
            coeff += ctx.from_dict({(0, 0, 0, 0, e1, e2, e3): k})
        num += x**a * y**b * z**c * t**d * coeff * p ** (A - da) * q ** (B - db)
    return num, (A, B)


def timeit(fn, min_time=2.0, min_runs=10, max_runs=2000):
    fn()  # warm up
    samples = []
    start = time.perf_counter()
    while len(samples) < min_runs or (time.perf_counter() - start < min_time and len(samples) < max_runs):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.mean(samples), statistics.median(samples), len(samples)


def show(t):
    return f"{t * 1e3:.4g} ms"


def main():
    args = sys.argv[1:]
    if "--threads" in args:
        k = args.index("--threads")
        flint.ctx.threads = int(args[k + 1])
        del args[k : k + 2]

    def wanted(name):
        return not args or any(a in name for a in args)

    print(f"python-flint {flint.__version__}, python {sys.version.split()[0]}, threads {flint.ctx.threads}")
    names = ("x", "y", "z", "t")
    results = []
    for n, rings in ((10, "zq"), (20, "zq"), (30, "z")):
        for ring, ctx in (
            ("z", flint.fmpz_mpoly_ctx.get(names, "lex")),
            ("q", flint.fmpq_mpoly_ctx.get(names, "lex")),
        ):
            if ring not in rings or not wanted(f"{ring}_pow{n}"):
                continue
            x, y, z, t = ctx.gens()
            f = (1 + x + y + z + t) ** n
            g = f + 1
            p = f * g
            print(f"check {ring}_pow{n}: terms {len(p)} value_at_ones {p(1, 1, 1, 1)}")
            slow = n == 30
            results.append(
                (f"{ring}_pow{n}", timeit(lambda: f * g, min_time=0.0 if slow else 2.0, min_runs=5 if slow else 10))
            )

    if not wanted("param_grade8"):
        report(results)
        return

    ctx7 = flint.fmpq_mpoly_ctx.get(("x", "y", "z", "t", "f1", "f2", "mu"), "lex")
    gen = Lcg(42)
    da, db = grade8_data(gen), grade8_data(gen)
    na, (a1, b1) = numerator(ctx7, da)
    nb, (a2, b2) = numerator(ctx7, db)
    p = na * nb
    xmonos = {m[:4] for m in p.monoms()}
    nonzero = [len({m[:4] for m in n.monoms()}) for n in (na, nb)]
    point = (1, 1, 1, 1, 3, 1, 2)  # x = y = z = t = 1, f1 = 3, f2 = 1, mu = 2
    value = p(*point) / (flint.fmpq(4) ** (a1 + a2) * flint.fmpq(2) ** (b1 + b2))
    print(
        f"check param_grade8: terms {nonzero[0]} x {nonzero[1]}, product terms in x,y,z,t {len(xmonos)}, "
        f"value at x=y=z=t=1, f1=3, f2=1, mu=2: {value}"
    )
    print(f"  (7-variable numerators: {len(na)} x {len(nb)} terms, product {len(p)} terms)")
    results.append(("param_grade8 (7-var fmpq_mpoly numerators)", timeit(lambda: na * nb)))
    report(results)


def report(results):
    print()
    for name, (mean, median, runs) in results:
        print(f"{name:45s} mean {show(mean):>12s}  median {show(median):>12s}  ({runs} runs)")


if __name__ == "__main__":
    main()
