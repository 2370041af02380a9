//! Convergence study of T(eps)/T0 over the integrator settings (stages K, tolerance):
//! `cargo run --release -p kamnf-periodcheck --example convergence` (f64 and double-double
//! over a grid), or `... --example convergence -- 256 34 1e-74` (one precision, K, rtol).
use kamnf_periodcheck::{hamiltonian::Model, reduced::*, table::Config, Mp, Working, DD};
fn go<R: Working>(stages: usize, rtol: f64) {
    let c = Config::<R>::paper();
    let m = Model::new(c.f1.clone(), c.f2.clone(), c.mu.clone()).unwrap();
    let t = std::time::Instant::now();
    let mut s = format!("{} K={stages} rtol={rtol:e}:", R::NAME);
    for e in &c.eps {
        let x0 = initial_state(&m, Coords::Qu, e.clone(), c.q0.clone(), c.p0.clone());
        let p = reduced_period_with(&m, &x0, stages, rtol).unwrap();
        s += &format!(" {} ({})", (p.t / m.t0()).to_fixed(R::DIGITS), p.stats.2);
    }
    println!("{s} {:?}", t.elapsed());
}
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [p, k, rt] = &args[..] {
        let (k, rt): (usize, f64) = (k.parse().unwrap(), rt.parse().unwrap());
        match p.as_str() {
            "f64" => go::<f64>(k, rt),
            "dd" => go::<DD>(k, rt),
            "128" => go::<Mp<128>>(k, rt),
            "192" => go::<Mp<192>>(k, rt),
            "256" => go::<Mp<256>>(k, rt),
            "320" => go::<Mp<320>>(k, rt),
            "384" => go::<Mp<384>>(k, rt),
            _ => panic!("precision f64, dd, 128, 192, 256, 320 or 384"),
        }
        return;
    }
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
