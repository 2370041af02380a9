use kamnf_birkhoff::consolidate::scaled_hamiltonian;
use kamnf_birkhoff::lie_series::{normalize, split};
use kamnf_poly::{Rat, Ring};
fn main() {
    let n: u32 = std::env::args().nth(1).unwrap().parse().unwrap();
    let t = std::time::Instant::now();
    let h = scaled_hamiltonian(n);
    println!("ham {:?}", t.elapsed());
    for (d, p) in split(&h, n).iter().enumerate() {
        let bits = p
            .coeffs()
            .iter()
            .map(|c| c.numer().bits().max(c.denom().bits()))
            .max()
            .unwrap_or(0);
        println!("H d={d} terms={} bits={bits}", p.len());
    }
    let nf = normalize(&h, n, &Rat::from(4), &Rat::zero()).unwrap();
    println!("nf {:?}", t.elapsed());
    for (d, p) in nf.h.iter().enumerate() {
        let bits = p
            .coeffs()
            .iter()
            .map(|c| c.numer().bits())
            .max()
            .unwrap_or(0);
        let dbits = p
            .coeffs()
            .iter()
            .map(|c| c.denom().bits())
            .max()
            .unwrap_or(0);
        println!("N d={d} terms={} nbits={bits} dbits={dbits}", p.len());
    }
    for (d, p) in nf.g.iter().enumerate() {
        let bits = p
            .coeffs()
            .iter()
            .map(|c| c.numer().bits())
            .max()
            .unwrap_or(0);
        let dbits = p
            .coeffs()
            .iter()
            .map(|c| c.denom().bits())
            .max()
            .unwrap_or(0);
        println!("G d={d} terms={} nbits={bits} dbits={dbits}", p.len());
    }
}
