//! The pipeline from a problem file to its normal form, against independent results.

use kamnf_birkhoff::problem::Problem;
use kamnf_birkhoff::solve::{exact, float_dd, float_f64};

fn example(name: &str) -> Problem {
    let path = format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"));
    Problem::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn scratch() {
    let p = example("paper.toml");
    let s = exact(&p, 3).unwrap_or_else(|e| panic!("{e:?}"));
    eprintln!(
        "paper omega {:?} mult {:?} krein {:?}",
        s.nf.omega.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        s.multipliers
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>(),
        s.krein
    );
    for k in 1..=s.nf.order as usize {
        eprintln!("H{} = {}", 2 * k, s.nf.h[k]);
    }
    let p = example("l4.toml");
    let s = kamnf_birkhoff::solve::float_run_pub::<f64, num_complex::Complex<f64>>(&p, 3)
        .unwrap_or_else(|e| panic!("{e:?}"));
    eprintln!("l4 f64 omega {:?}", s.nf.omega);
    for k in 1..=s.nf.order as usize {
        eprintln!("H{} = {}", 2 * k, s.nf.h[k]);
    }
    let s = float_f64(&p, 3).unwrap_or_else(|e| panic!("{e:?}"));
    eprintln!("l4 f64 digits {:?} {}", s.digits, s.check);
    let s = float_dd(&p, 3).unwrap_or_else(|e| panic!("{e:?}"));
    eprintln!(
        "l4 omega {:?} digits {:?} {}",
        s.nf.omega.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        s.digits,
        s.check
    );
    for k in 1..=s.nf.order as usize {
        eprintln!("H{} = {}", 2 * k, s.nf.h[k]);
    }
}
