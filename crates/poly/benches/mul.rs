//! Product benchmarks, the same work as `bench/poly_flint.py` (the FLINT peer).
//!
//! - `z_pow10`, `q_pow10`: f * (f + 1) with f = (1 + x + y + z + t)^10 over Z and Q;
//! - `z_pow20`, `q_pow20`: the same with f = (1 + x + y + z + t)^20;
//! - `z_pow30`: the same over Z with f = (1 + x + y + z + t)^30 (sums of products pass
//!   2^127: the three-word accumulator; about 10 s an iteration, so 10 flat samples);
//! - `param_grade8`: two dense grade-8 polynomials in x, y, z, t (495 terms each) with
//!   coefficients in Q[f1, f2, mu] divided by powers of f1 + f2 and f1 - f2 ([`Param`]);
//! - `param_grade8_mul_param`: the same product through `kernel::mul_param`, which works over
//!   common denominators and cancels designated factors once per output term;
//! - `q7_grade8_numerators`: what the FLINT peer does for `param_grade8`: the product over Q
//!   in the 7 variables x, y, z, t, f1, f2, mu of the two factors' numerators over their
//!   common denominators.
//!
//! Only the product is timed; f + 1 is built beforehand. Before timing, the number of terms
//! and the value at all-ones of every product are printed, to be compared with the peer.
//!
//! Run: `cargo bench -p kamnf-poly --bench mul`.

use criterion::{black_box, Criterion};
use kamnf_poly::mpoly::kernel::mul_param;
use kamnf_poly::{Int, MPoly, Param, ParamSpace, Rat, Ring, Vars};
use std::sync::Arc;
use std::time::Duration;

fn vars4() -> Arc<Vars> {
    Vars::new(&["x", "y", "z", "t"]).expect("valid names")
}

/// (1 + x + y + z + t)^n and that plus one.
fn pow_case<R: Ring>(v: &Arc<Vars>, n: u32) -> (MPoly<R>, MPoly<R>) {
    let s = (0..4).fold(MPoly::<R>::one(v), |acc, i| acc + MPoly::var(v, i));
    let f = s.pow(n);
    let g = &f + &MPoly::one(v);
    (f, g)
}

/// Prints the checks the peer prints: terms of the product and its value at all-ones.
fn check<R: Ring + std::fmt::Display>(name: &str, f: &MPoly<R>, g: &MPoly<R>) {
    let p = f * g;
    let ones = vec![R::one(); p.vars().len()];
    let value = p.eval(&ones).expect("arity");
    println!("check {name}: terms {} value_at_ones {value}", p.len());
}

/// A small deterministic generator (64-bit LCG), so the inputs are the same on every run
/// and can be reproduced by the peer.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
}

/// One coefficient: terms `c * f1^e1 * f2^e2 * mu^e3`, divided by (f1+f2)^a (f1-f2)^b.
struct Coeff {
    terms: Vec<([u32; 3], i64)>,
    den: [u32; 2],
}

/// A dense grade-8 factor: a coefficient for every monomial of x, y, z, t of total degree at
/// most 8 (495 of them). Must match `grade8_data` in bench/poly_flint.py.
fn grade8_data(g: &mut Lcg) -> Vec<([u32; 4], Coeff)> {
    let mut out = Vec::new();
    for a in 0..9u32 {
        for b in 0..9 - a {
            for c in 0..9 - a - b {
                for d in 0..9 - a - b - c {
                    let mut terms = Vec::new();
                    for _ in 0..1 + g.next() % 3 {
                        let e1 = (g.next() % 4) as u32;
                        let e2 = (g.next() % (4 - e1 as u64)) as u32;
                        let e3 = (g.next() % (4 - e1 as u64 - e2 as u64)) as u32;
                        let k = (g.next() % 9) as i64 - 4;
                        terms.push(([e1, e2, e3], if k != 0 { k } else { 5 }));
                    }
                    let den = match g.next() % 4 {
                        2 => [1, 0],
                        3 => [0, 2],
                        _ => [0, 0],
                    };
                    out.push(([a, b, c, d], Coeff { terms, den }));
                }
            }
        }
    }
    out
}

/// The factor over the parameter ring.
fn grade8_param(v: &Arc<Vars>, s: &Arc<ParamSpace>, data: &[([u32; 4], Coeff)]) -> MPoly<Param> {
    let p = ["f1", "f2", "mu"].map(|n| s.param(n).expect("a parameter of the space"));
    let terms = data.iter().map(|(e, c)| {
        // start in the space, so that a constant coefficient can still be divided
        let mut x = Param::from_poly(s, MPoly::zero(s.vars()));
        for (f, k) in &c.terms {
            let mut t = Param::from_rat(Rat::from(*k));
            for (pi, &fi) in p.iter().zip(f) {
                t = t.mul(&pi.pow(fi));
            }
            x = x.add(&t);
        }
        for (k, &d) in c.den.iter().enumerate() {
            if d > 0 {
                x = x.div_factor(k, d);
            }
        }
        (e.to_vec(), x)
    });
    MPoly::from_terms(v, terms).expect("exponents fit")
}

/// What the FLINT peer multiplies: in x, y, z, t, f1, f2, mu, the numerator
/// sum_m x^m c_m (f1+f2)^(A-a_m) (f1-f2)^(B-b_m) over the common denominator; and (A, B).
fn grade8_numerator(v7: &Arc<Vars>, data: &[([u32; 4], Coeff)]) -> (MPoly<Rat>, [u32; 2]) {
    let big = [0, 1].map(|k| data.iter().map(|(_, c)| c.den[k]).max().unwrap_or(0));
    let f1 = MPoly::<Rat>::var(v7, 4);
    let f2 = MPoly::<Rat>::var(v7, 5);
    let fac = [&f1 + &f2, &f1 - &f2];
    let mut num = MPoly::zero(v7);
    for (e, c) in data {
        let terms = c.terms.iter().map(|(f, k)| {
            (
                vec![e[0], e[1], e[2], e[3], f[0], f[1], f[2]],
                Rat::from(*k),
            )
        });
        let mut t = MPoly::from_terms(v7, terms).expect("exponents fit");
        for k in 0..2 {
            t = &t * &fac[k].pow(big[k] - c.den[k]);
        }
        num = &num + &t;
    }
    (num, big)
}

fn bench_param(c: &mut Criterion) {
    let v = vars4();
    // the space of the FLINT peer: f1, f2, mu over powers of f1 + f2 and f1 - f2
    let s = {
        let w = Vars::new(&["f1", "f2", "mu"]).expect("valid names");
        let (f1, f2) = (MPoly::<Rat>::var(&w, 0), MPoly::<Rat>::var(&w, 1));
        ParamSpace::new(&["f1", "f2", "mu"], vec![&f1 + &f2, &f1 - &f2]).expect("valid factors")
    };
    let mut g = Lcg(42);
    let (da, db) = (grade8_data(&mut g), grade8_data(&mut g));
    let (a, b) = (grade8_param(&v, &s, &da), grade8_param(&v, &s, &db));
    let p = &a * &b;
    let ones = vec![Param::one(); 4];
    let point = [Rat::from(3), Rat::from(1), Rat::from(2)];
    let value = p
        .eval(&ones)
        .expect("arity")
        .eval(&point)
        .expect("non-zero denominators");
    println!(
        "check param_grade8: terms {} x {}, product terms in x,y,z,t {}, value at x=y=z=t=1, f1=3, f2=1, mu=2: {value}",
        a.len(),
        b.len(),
        p.len()
    );
    let v7 = Vars::new(&["x", "y", "z", "t", "f1", "f2", "mu"]).expect("valid names");
    let (na, ea) = grade8_numerator(&v7, &da);
    let (nb, eb) = grade8_numerator(&v7, &db);
    let q = &na * &nb;
    let den = Rat::from(4)
        .pow(ea[0] + eb[0])
        .mul(&Rat::from(2).pow(ea[1] + eb[1]));
    let value7 = q
        .eval(&[1, 1, 1, 1, 3, 1, 2].map(Rat::from))
        .expect("arity");
    println!(
        "  (7-variable numerators: {} x {} terms, product {} terms, value {})",
        na.len(),
        nb.len(),
        q.len(),
        kamnf_poly::Field::div(&value7, &den).expect("non-zero")
    );
    // the common-denominator kernel (`kernel::mul_param`) must give the same canonical terms
    let fast = mul_param(a.raw(), b.raw(), v.layout());
    assert!(
        fast.0 == p.raw().0 && fast.1 == p.raw().1,
        "mul_param disagrees with the generic product"
    );
    c.bench_function("param_grade8", |bch| {
        bch.iter(|| black_box(&a) * black_box(&b))
    });
    c.bench_function("param_grade8_mul_param", |bch| {
        bch.iter(|| mul_param(black_box(&a).raw(), black_box(&b).raw(), v.layout()))
    });
    c.bench_function("q7_grade8_numerators", |bch| {
        bch.iter(|| black_box(&na) * black_box(&nb))
    });
}

fn bench_pow(c: &mut Criterion, n: u32) {
    let v = vars4();
    let (fz, gz) = pow_case::<Int>(&v, n);
    let (fq, gq) = pow_case::<Rat>(&v, n);
    check(&format!("z_pow{n}"), &fz, &gz);
    check(&format!("q_pow{n}"), &fq, &gq);
    c.bench_function(&format!("z_pow{n}"), |b| {
        b.iter(|| black_box(&fz) * black_box(&gz))
    });
    c.bench_function(&format!("q_pow{n}"), |b| {
        b.iter(|| black_box(&fq) * black_box(&gq))
    });
}

/// f * (f + 1), f = (1 + x + y + z + t)^30, over Z: slow, so one iteration per sample.
fn bench_pow30(c: &mut Criterion) {
    let v = vars4();
    let (fz, gz) = pow_case::<Int>(&v, 30);
    check("z_pow30", &fz, &gz);
    let mut g = c.benchmark_group("pow30");
    g.sampling_mode(criterion::SamplingMode::Flat)
        .sample_size(10)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
    g.bench_function("z_pow30", |b| b.iter(|| black_box(&fz) * black_box(&gz)));
    g.finish();
}

/// Whether the command line's filter (criterion's positional argument, read here as
/// `|`-separated substrings) can select `name`: cases it cannot are not even set up, so that
/// filtering out `z_pow30` also skips its check product.
fn wanted(name: &str) -> bool {
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    filters.is_empty()
        || filters
            .iter()
            .any(|f| f.split('|').any(|part| name.contains(part)))
}

fn main() {
    let mut c = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args();
    for n in [10, 20] {
        if wanted(&format!("z_pow{n}")) || wanted(&format!("q_pow{n}")) {
            bench_pow(&mut c, n);
        }
    }
    if wanted("pow30/z_pow30") {
        bench_pow30(&mut c);
    }
    if [
        "param_grade8",
        "param_grade8_mul_param",
        "q7_grade8_numerators",
    ]
    .iter()
    .any(|n| wanted(n))
    {
        bench_param(&mut c);
    }
    c.final_summary();
}
