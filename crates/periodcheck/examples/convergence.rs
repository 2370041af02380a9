//! Convergence study of T(eps)/T0 over the integrator settings (stages K, tolerance), f64
//! and double-double: `cargo run --release -p kamnf-periodcheck --example convergence`.
use kamnf_periodcheck::{hamiltonian::Model, reduced::*, table::Config, Working, DD};
fn go<R: Working>(stages: usize, rtol: f64) {
    let c = Config::<R>::paper();
    let m = Model::new(c.f1, c.f2, c.mu).unwrap();
    let t = std::time::Instant::now();
    let mut s = format!("{} K={stages} rtol={rtol:e}:", R::NAME);
    for &e in &c.eps {
        let x0 = initial_state(&m, Coords::Qu, e, c.q0, c.p0);
        let p = reduced_period_with(&m, &x0, stages, rtol).unwrap();
        s += &format!(" {} ({})", (p.t / m.t0()).to_fixed(R::DIGITS), p.stats.2);
    }
    println!("{s} {:?}", t.elapsed());
}
fn main() {
    for k in [6, 8, 10, 12] {
        for rt in [1e-11, 1e-12, 1e-13, 5e-14, 2e-14] {
            go::<f64>(k, rt);
        }
    }
    for k in [11, 13, 15, 17] {
        for rt in [1e-26, 1e-28, 1e-29, 1e-30] {
            go::<DD>(k, rt);
        }
    }
}
