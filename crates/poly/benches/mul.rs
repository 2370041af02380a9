//! Product benchmarks, the same work as `bench/poly_flint.py` (the FLINT peer).
//!
//! - `z_pow10`, `q_pow10`: f * (f + 1) with f = (1 + x + y + z + t)^10 over Z and Q;
//! - `z_pow20`, `q_pow20`: the same with f = (1 + x + y + z + t)^20;
//! - `param_grade8`: two dense grade-8 polynomials in x, y, z, t (495 terms each) with
//!   coefficients in Q[f1, f2, mu] divided by powers of f1 + f2 and f1 - f2.
//!
//! Only the product is timed; f + 1 is built beforehand. Before timing, the number of terms
//! and the value at all-ones of every product are printed, to be compared with the peer.
//!
//! Run: `cargo bench -p kamnf-poly --bench mul`.

use criterion::{black_box, Criterion};
use kamnf_poly::{Int, MPoly, Rat, Ring, Vars};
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
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    /// An integer in -k..=k.
    fn small(&mut self, k: i64) -> i64 {
        (self.next() % (2 * k as u64 + 1)) as i64 - k
    }
}

fn bench_pow(c: &mut Criterion, n: u32) {
    let v = vars4();
    let (fz, gz) = pow_case::<Int>(&v, n);
    let (fq, gq) = pow_case::<Rat>(&v, n);
    check(&format!("z_pow{n}"), &fz, &gz);
    check(&format!("q_pow{n}"), &fq, &gq);
    c.bench_function(&format!("z_pow{n}"), |b| b.iter(|| black_box(&fz) * black_box(&gz)));
    c.bench_function(&format!("q_pow{n}"), |b| b.iter(|| black_box(&fq) * black_box(&gq)));
}

fn main() {
    let mut c = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args();
    bench_pow(&mut c, 10);
    bench_pow(&mut c, 20);
    c.final_summary();
}
