//! The full default table (Table nf-ok-table's data, orders 4, 6, 8) in f64 and in
//! double-double; the symbolic normal form is computed once outside the timing, its
//! evaluation at the point is inside.

use criterion::{criterion_group, criterion_main, Criterion};
use kamnf_periodcheck::nf_period::NfNumeric;
use kamnf_periodcheck::table::{compute, Config};
use kamnf_periodcheck::{Working, DD};
use kamnf_poly::{MPoly, Param};

fn table<R: Working>(h: &[MPoly<Param>]) -> R {
    let cfg = Config::<R>::paper();
    let nf = NfNumeric::from_symbolic(h, cfg.f1.clone(), cfg.f2.clone(), cfg.mu.clone()).unwrap();
    let t = compute(&cfg, &nf, |_, _| {}).unwrap();
    t.rows[0].t.clone()
}

fn bench(c: &mut Criterion) {
    let nf = kamnf_birkhoff::invariant_route::route::symbolic(4).unwrap();
    let mut g = c.benchmark_group("table");
    g.sample_size(20);
    g.bench_function("f64", |b| b.iter(|| table::<f64>(&nf.h)));
    g.bench_function("dd", |b| b.iter(|| table::<DD>(&nf.h)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
