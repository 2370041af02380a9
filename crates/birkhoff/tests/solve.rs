//! The pipeline from a problem file to its normal form, against independent results: the
//! paper's own route, closed forms of the literature for the Lagrange point L4, first-order
//! averaging for a chain of oscillators, and exact against floating runs.

use kamnf_birkhoff::invariant_route::route::normal_form as paper_route;
use kamnf_birkhoff::invariant_route::scalar::Params;
use kamnf_birkhoff::problem::Problem;
use kamnf_birkhoff::solve::{exact, float_dd, float_f64, SolveError};
use kamnf_poly::{Field, MPoly, Rat, Real, Ring, ToF64, DD};

fn example(name: &str) -> Problem {
    let path = format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"));
    Problem::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn r(s: &str) -> Rat {
    s.parse().unwrap()
}

fn coeffs<K: Ring>(p: &MPoly<K>) -> Vec<(Vec<u32>, K)> {
    p.terms().map(|(e, c)| (e, c.clone())).collect()
}

/// The paper's normal form treats its (Q, P) as canonical although their symplectic form is
/// m = 4 (f1 - f2)(f1 + f2) times the canonical one; in the true actions the normal form is
/// therefore H_2k = H^paper_2k / m^k (so omega_j = f_j, the paper's omega_j / m).
#[test]
fn the_paper_typed_as_printed_gives_the_paper_route_in_true_actions() {
    for (f1, f2, mu) in [("3", "1", "1/2"), ("5/2", "1", "-2"), ("7", "3", "11/5")] {
        let mut p = example("paper.toml");
        p.set(&format!("f1={f1},f2={f2},mu={mu}")).unwrap();
        let ours = exact(&p, 4).unwrap_or_else(|e| panic!("{e:?}"));
        let params = Params::at(r(f1), r(f2), r(mu)).unwrap();
        let paper = paper_route(&params, 4).unwrap();
        let m = r("4").mul(&r(f1).sub(&r(f2))).mul(&r(f1).add(&r(f2)));
        assert_eq!(ours.nf.omega, vec![r(f1), r(f2).neg()]);
        for k in 1..=4usize {
            let want: Vec<(Vec<u32>, Rat)> = coeffs(&paper.h[k])
                .into_iter()
                .map(|(e, c)| (e, c.div(&m.pow(k as u32)).unwrap()))
                .collect();
            assert_eq!(
                coeffs(&ours.nf.h[k]),
                want,
                "H{} at {f1}, {f2}, {mu}",
                2 * k
            );
        }
        // and the floating routes agree with the exact one to their stated digits
        let dd = float_dd(&p, 4).unwrap();
        let digits = dd.digits.unwrap();
        assert!(digits > 25.0, "{digits}");
        for k in 2..=4usize {
            let scale = coeffs(&ours.nf.h[k])
                .iter()
                .map(|(_, c)| c.to_f64().abs())
                .fold(0.0, f64::max);
            for (e, c) in coeffs(&ours.nf.h[k]) {
                let got = dd.nf.h[k].coeff(&e);
                let err = (got - <DD as Real>::from_rat(&c)).to_f64().abs() / scale;
                assert!(err < 10f64.powf(-digits + 1.0), "H{} {e:?}: {err:e}", 2 * k);
            }
        }
    }
}

/// L4's frequencies: w^2 = (1 +- sqrt(1 - 27 mu (1 - mu)))/2 (Szebehely, sec. 5.5).
fn l4_frequencies(mu: DD) -> (DD, DD, DD) {
    let one = <DD as Real>::one();
    let half = <DD as Real>::from_f64(0.5);
    let d = (one - <DD as Real>::from_i64(27) * mu * (one - mu)).sqrt();
    let w1 = (half * (one + d)).sqrt();
    let w2 = (half * (one - d)).sqrt();
    (w1, w2, w1 * w1 * w2 * w2)
}

/// H4 = (A I1^2 + 2 B I1 I2 + C I2^2)/2 at L4 with H2 = w1 I1 - w2 I2 (Deprit &
/// Deprit-Bartholome 1967; Meyer, Hall & Offin, sec. 13.4):
/// A = w2^2 (81 - 696 w1^2 + 124 w1^4) / (72 (1 - 2 w1^2)^2 (1 - 5 w1^2)),
/// B = -w1 w2 (43 + 64 w1^2 w2^2) / (6 (1 - 4 w1^2 w2^2)(4 - 25 w1^2 w2^2)),
/// C = A with w1 and w2 exchanged; so D4 = H4(w2, w1) =
/// (36 - 541 w^2 + 644 w^4) / (16 (1 - 4 w^2)(4 - 25 w^2)), w^2 = w1^2 w2^2.
fn l4_h4(mu: DD) -> [DD; 4] {
    let i = |n: i64| <DD as Real>::from_i64(n);
    let (w1, w2, w) = l4_frequencies(mu);
    let (a1, a2) = (w1 * w1, w2 * w2);
    let a = a2 * (i(81) - i(696) * a1 + i(124) * a1 * a1)
        / (i(72) * (i(1) - i(2) * a1) * (i(1) - i(2) * a1) * (i(1) - i(5) * a1));
    let b = -(w1 * w2) * (i(43) + i(64) * w) / (i(6) * (i(1) - i(4) * w) * (i(4) - i(25) * w));
    let c = a1 * (i(81) - i(696) * a2 + i(124) * a2 * a2)
        / (i(72) * (i(1) - i(2) * a2) * (i(1) - i(2) * a2) * (i(1) - i(5) * a2));
    let d4 =
        (i(36) - i(541) * w + i(644) * w * w) / (i(16) * (i(1) - i(4) * w) * (i(4) - i(25) * w));
    let half = <DD as Real>::from_f64(0.5);
    [a * half, b, c * half, d4]
}

#[test]
fn l4_h4_and_d4_are_the_closed_forms_of_the_literature() {
    for mu in ["1/1000", "1/100", "3/100"] {
        let mut p = example("l4.toml");
        p.set(&format!("mu={mu}")).unwrap();
        let s = float_dd(&p, 2).unwrap();
        let digits = s.digits.unwrap();
        assert!(digits > 25.0, "mu = {mu}: {digits}");
        let want = l4_h4(<DD as Real>::from_rat(&r(mu)));
        let h4 = &s.nf.h[2];
        let got = [h4.coeff(&[2, 0]), h4.coeff(&[1, 1]), h4.coeff(&[0, 2])];
        for (g, w) in got.iter().zip(&want[..3]) {
            let err = (*g - *w).to_f64().abs() / w.to_f64().abs();
            assert!(err < 1e-25, "mu = {mu}: {g} against {w} ({err:e})");
        }
        let (w1, w2, _) = l4_frequencies(<DD as Real>::from_rat(&r(mu)));
        assert!((s.nf.omega[0] - w1).to_f64().abs() < 1e-28);
        assert!(
            (s.nf.omega[1] + w2).to_f64().abs() < 1e-28,
            "H2 = w1 I1 - w2 I2"
        );
        let d4 = s.nf.h[2].eval(&[w2, w1]).unwrap();
        assert!((d4 - want[3]).to_f64().abs() < 1e-25 * want[3].to_f64().abs());
    }
}

#[test]
fn l4_resonances_and_routh_are_reported() {
    // the 1:2 and 1:3 mass ratios (mu (1 - mu) = 4 k^2 / (27 (1 + k^2)^2)), to 32 digits
    for (mu, k, degree) in [
        ("0.024293897142052321666222732688451", 2, 3),
        ("0.013516016022452526755575009115863", 3, 4),
    ] {
        let mut p = example("l4.toml");
        p.set(&format!("mu={mu}")).unwrap();
        let s = float_dd(&p, 3).unwrap();
        let b = s.blocked.expect("a resonant term");
        assert_eq!(b.degree, degree, "1:{k}");
        let kk: Vec<i64> = b.k.iter().map(|x| x.abs()).collect();
        assert_eq!(kk, vec![1, k], "1:{k}: {:?}", b.k);
        assert_eq!(s.nf.order as u32, (degree - 1) / 2);
    }
    // Routh's mass ratio (1 - sqrt(69)/9)/2: the frequencies collide (1:1, opposite signs)
    let mut p = example("l4.toml");
    p.set("mu=0.038520896504551397078652069727362").unwrap();
    match float_dd(&p, 2) {
        Err(SolveError::Input(m)) => assert!(m.contains("repeated"), "{m}"),
        other => panic!("{:?}", other.map(|s| s.nf.omega)),
    }
    // past it L4 is not elliptic
    p.set("mu=1/20").unwrap();
    assert!(matches!(float_dd(&p, 2), Err(SolveError::Input(m)) if m.contains("elliptic")));
}

/// Three masses between walls, quartic springs only (b (dq)^4 / 4): no cubic term, so H4 is the
/// average of the quartic part over the angles of the linear modes (first-order averaging),
/// computed here from the modes of the chain in closed form, q_i = sum_k s_ik Q_k with
/// s_ik = sin(i k pi/4)/sqrt(2), w_k = 2 sin(k pi/8), and Q_k = sqrt(2 I_k / w_k) cos(t_k), by an
/// exact quadrature over the angles (8 nodes per angle integrate a trigonometric polynomial of
/// degree 4 exactly).
#[test]
fn a_three_dof_chain_h4_is_the_average_of_its_quartic_part() {
    let mut p = example("chain3.toml");
    p.set("a=0,b=1/10").unwrap();
    let s = float_dd(&p, 2).unwrap();
    let pi = std::f64::consts::PI;
    let w: Vec<f64> = (1..=3).map(|k| 2.0 * (k as f64 * pi / 8.0).sin()).collect();
    let sik = |i: usize, k: usize| (i as f64 * k as f64 * pi / 4.0).sin() / 2f64.sqrt();
    let h4 = |act: [f64; 3]| -> f64 {
        let nodes = 8;
        let mut acc = 0.0;
        for a in 0..nodes {
            for b in 0..nodes {
                for c in 0..nodes {
                    let t = [a, b, c].map(|x| 2.0 * pi * x as f64 / nodes as f64);
                    let qk: Vec<f64> = (0..3)
                        .map(|k| (2.0 * act[k] / w[k]).sqrt() * t[k].cos())
                        .collect();
                    let q: Vec<f64> = (0..=4)
                        .map(|i| {
                            if i == 0 || i == 4 {
                                0.0
                            } else {
                                (1..=3).map(|k| sik(i, k) * qk[k - 1]).sum()
                            }
                        })
                        .collect();
                    acc += (0..4).map(|i| (q[i + 1] - q[i]).powi(4)).sum::<f64>() * 0.1 / 4.0;
                }
            }
        }
        acc / (nodes * nodes * nodes) as f64
    };
    // the engine orders the modes by decreasing frequency: mode 3, 2, 1
    for act in [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.3, 0.5, 0.7],
        [1.0, 1.0, 1.0],
    ] {
        let want = h4(act);
        let i = [act[2], act[1], act[0]].map(<DD as Real>::from_f64);
        let got = s.nf.h[2].eval(&i).unwrap().to_f64();
        assert!(
            (got - want).abs() < 1e-13 * want.abs(),
            "{act:?}: {got} against {want}"
        );
    }
    let sorted: Vec<f64> = s.nf.omega.iter().map(|x| x.to_f64()).collect();
    for (a, b) in sorted.iter().zip([w[2], w[1], w[0]]) {
        assert!((a - b).abs() < 1e-15);
    }
}

#[test]
fn f64_digits_come_from_double_double() {
    let p = example("l4.toml");
    let s = float_f64(&p, 3).unwrap();
    let d = s.digits.unwrap();
    // the stated digits must be true: compare with double-double ourselves
    let dd = float_dd(&p, 3).unwrap();
    for k in 2..=3usize {
        let scale = dd.nf.h[k]
            .terms()
            .map(|(_, c)| c.to_f64().abs())
            .fold(0.0, f64::max);
        for (e, c) in dd.nf.h[k].terms() {
            let err = (s.nf.h[k].coeff(&e) - c.to_f64()).abs() / scale;
            assert!(
                err <= 1.01 * 10f64.powf(-d),
                "H{} {e:?}: {err:e} at {d} digits",
                2 * k
            );
        }
    }
    assert!(d > 9.0 && d < 16.5, "{d}");
}

#[test]
fn bad_problems_are_input_errors() {
    let mut p = example("l4.toml");
    p.equilibrium[0] = "1/2".into();
    match float_dd(&p, 2) {
        Err(SolveError::Input(m)) => assert!(m.starts_with("not an equilibrium: dH/dx"), "{m}"),
        other => panic!("{:?}", other.map(|s| s.nf.order)),
    }
    let mut p = example("paper.toml");
    p.set("f1=1,f2=1").unwrap();
    assert!(matches!(exact(&p, 2), Err(Some(SolveError::Input(_)))));
    let p = example("l4.toml");
    assert!(matches!(exact(&p, 2), Err(None)), "sqrt(3) is not rational");
}
