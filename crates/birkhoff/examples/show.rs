//! Times the symbolic normal form by both symbolic routes: `cargo run --release --example show N`.
fn main() {
    let n: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(4);
    let t = std::time::Instant::now();
    let fast = kamnf_birkhoff::consolidate::symbolic_fast(n).unwrap();
    eprintln!("consolidated route: {:?}", t.elapsed());
    if n <= 8 {
        let t = std::time::Instant::now();
        let direct = kamnf_birkhoff::symbolic(n).unwrap();
        eprintln!(
            "direct route: {:?}; equal: {}",
            t.elapsed(),
            direct.h == fast.h
        );
    }
    let terms: usize = fast
        .h
        .iter()
        .flat_map(|p| p.coeffs().iter().map(|c| c.numer().len()))
        .sum();
    eprintln!("numerator terms in all coefficients: {terms}");
}
