fn main() {
    let n: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(4);
    let t = std::time::Instant::now();
    let nf = kamnf_birkhoff::symbolic(n).unwrap();
    eprintln!("time {:?}", t.elapsed());
    for k in 2..=(n as usize).min(4) {
        for (e, c) in nf.h[k].terms() {
            println!("H{} w1^{} w2^{}: {}", 2 * k, e[0], e[1], c);
        }
    }
}
