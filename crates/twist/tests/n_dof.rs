//! Kolmogorov's and Arnold's isoenergetic determinants and the verdict for n >= 3 degrees of
//! freedom, against independent computations written here (Sarrus's rule, the bordered
//! determinant through the adjugate, the 2-DOF D4), exact and in floating point.

use kamnf_birkhoff::complex_birkhoff::normalize_real;
use kamnf_birkhoff::normal_form::Generators;
use kamnf_birkhoff::NormalForm;
use kamnf_poly::parse::parse_mpoly;
use kamnf_poly::{Field, Gauss, MPoly, Rat, Ring, ToF64, Vars, C64};
use kamnf_twist::determinants::{
    det, hessian, isoenergetic, isoenergetic_float, kolmogorov, kolmogorov_float, twist_determinant,
};
use kamnf_twist::verdict::{verdict_n, verdict_n_float, Conclusion, Nondegeneracy, Theorem};

fn r(s: &str) -> Rat {
    s.parse().unwrap()
}

fn actions(n: usize) -> std::sync::Arc<Vars> {
    let names: Vec<String> = (1..=n).map(|j| format!("I{j}")).collect();
    Vars::new(&names).unwrap()
}

fn nf3(omega: [&str; 3], h4: &str) -> NormalForm<Rat> {
    let v = actions(3);
    let omega: Vec<Rat> = omega.iter().map(|s| r(s)).collect();
    let h2 = MPoly::from_terms(
        &v,
        (0..3).map(|j| {
            let mut e = vec![0; 3];
            e[j] = 1;
            (e, omega[j].clone())
        }),
    )
    .unwrap();
    NormalForm {
        order: 2,
        omega,
        actions: v.clone(),
        h: vec![MPoly::zero(&v), h2, parse_mpoly(&v, h4).unwrap()],
        generators: Generators::None,
    }
}

/// A small deterministic generator of rationals in [-5, 5] with denominators up to 7.
fn rats(seed: &mut u64, k: usize) -> Vec<Rat> {
    (0..k)
        .map(|_| {
            *seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let num = ((*seed >> 33) % 11) as i64 - 5;
            let den = ((*seed >> 20) % 7) as i64 + 1;
            Rat::from(num).div(&Rat::from(den)).unwrap()
        })
        .collect()
}

#[test]
fn determinant_agrees_with_sarrus_and_the_hessian_with_the_coefficients() {
    let mut seed = 7;
    for _ in 0..20 {
        let a = rats(&mut seed, 9);
        let m = vec![a[0..3].to_vec(), a[3..6].to_vec(), a[6..9].to_vec()];
        let g = |i: usize, j: usize| &m[i][j];
        let sarrus = g(0, 0).mul(g(1, 1)).mul(g(2, 2))
            + g(0, 1).mul(g(1, 2)).mul(g(2, 0))
            + g(0, 2).mul(g(1, 0)).mul(g(2, 1))
            - g(0, 2).mul(g(1, 1)).mul(g(2, 0))
            - g(0, 0).mul(g(1, 2)).mul(g(2, 1))
            - g(0, 1).mul(g(1, 0)).mul(g(2, 2));
        assert_eq!(det(&m), sarrus);
    }
    // H4 = a I1^2 + b I1 I2 + ...: the Hessian has 2a on the diagonal and b off it
    let h = nf3(["1", "2", "3"], "3*I1^2 - I1*I2 + 5/2*I2*I3 + 7*I3^2");
    let hs = hessian(&h.h[2]).unwrap();
    let want = [["6", "-1", "0"], ["-1", "0", "5/2"], ["0", "5/2", "14"]];
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(hs[i][j], r(want[i][j]));
        }
    }
    assert!(hessian(&parse_mpoly(&actions(3), "I1^3").unwrap()).is_err());
}

/// For invertible A, `det [[A, w], [w^T, 0]] = -w^T adj(A) w` (Schur complement); the
/// adjugate of a 3x3 matrix from its 2x2 minors.
#[test]
fn isoenergetic_determinant_is_minus_w_adj_a_w() {
    let mut seed = 11;
    for _ in 0..20 {
        let c = rats(&mut seed, 9);
        let h4 = format!(
            "({})*I1^2 + ({})*I2^2 + ({})*I3^2 + ({})*I1*I2 + ({})*I1*I3 + ({})*I2*I3",
            c[0], c[1], c[2], c[3], c[4], c[5]
        );
        let w: Vec<Rat> = c[6..9]
            .iter()
            .map(|x| if x.is_zero() { Rat::one() } else { x.clone() })
            .collect();
        let v = actions(3);
        let p = parse_mpoly(&v, &h4).unwrap();
        let two = Rat::from(2);
        let a = [
            [c[0].mul(&two), c[3].clone(), c[4].clone()],
            [c[3].clone(), c[1].mul(&two), c[5].clone()],
            [c[4].clone(), c[5].clone(), c[2].mul(&two)],
        ];
        // adj(A)[i][j] = (-1)^(i+j) minor(j, i)
        let minor = |i: usize, j: usize| {
            let rows: Vec<usize> = (0..3).filter(|&x| x != i).collect();
            let cols: Vec<usize> = (0..3).filter(|&x| x != j).collect();
            a[rows[0]][cols[0]]
                .mul(&a[rows[1]][cols[1]])
                .sub(&a[rows[0]][cols[1]].mul(&a[rows[1]][cols[0]]))
        };
        let mut wadjw = Rat::zero();
        for i in 0..3 {
            for j in 0..3 {
                let s = if (i + j) % 2 == 0 {
                    minor(j, i)
                } else {
                    minor(j, i).neg()
                };
                wadjw = wadjw.add(&w[i].mul(&s).mul(&w[j]));
            }
        }
        assert_eq!(isoenergetic(&p, &w).unwrap(), wadjw.neg(), "{h4}");
        // Kolmogorov = det A; and A adj(A) = det(A) I checks the minors
        let k = kolmogorov(&p).unwrap();
        let row0: Rat = (0..3).fold(Rat::zero(), |acc, j| {
            let s = if j % 2 == 0 {
                minor(0, j)
            } else {
                minor(0, j).neg()
            };
            acc.add(&a[0][j].mul(&s))
        });
        assert_eq!(k, row0);
    }
}

/// n = 2: isoenergetic = -2 D4, D4 = H4(-omega2, omega1), on random data and on a normal form
/// computed by the engine.
#[test]
fn for_two_dof_the_isoenergetic_determinant_is_minus_two_d4() {
    let mut seed = 3;
    let v = actions(2);
    for _ in 0..20 {
        let c = rats(&mut seed, 5);
        let p = parse_mpoly(
            &v,
            &format!("({})*I1^2 + ({})*I1*I2 + ({})*I2^2", c[0], c[1], c[2]),
        )
        .unwrap();
        let w = [c[3].clone(), c[4].clone()];
        let d4 = twist_determinant(&p, &w).unwrap();
        assert_eq!(isoenergetic(&p, &w).unwrap(), d4.mul(&Rat::from(-2)));
    }
    let h = kamnf_birkhoff::user_hamiltonian::UserHamiltonian::parse(
        "(q1^2+p1^2)/2 - 3/5*(q2^2+p2^2)/2 + q1^3 + q1*q2^2 + q2^4",
        2,
    )
    .unwrap();
    let nf = kamnf_birkhoff::user_hamiltonian::normal_form(&h).unwrap();
    let d4 = twist_determinant(&nf.h[2], &nf.omega).unwrap();
    assert!(!d4.is_zero());
    assert_eq!(
        isoenergetic(&nf.h[2], &nf.omega).unwrap(),
        d4.mul(&Rat::from(-2))
    );
}

#[test]
fn verdicts_for_three_dof() {
    // one sign: Dirichlet, whatever H4
    let v = verdict_n(&nf3(["1", "2", "3"], "0")).unwrap();
    assert_eq!(v.conclusion, Conclusion::Stable);
    assert_eq!(v.theorem, Some(Theorem::Dirichlet));
    assert!(!v.uses_normal_form && v.statement.contains("minimum"));
    assert!(verdict_n(&nf3(["-1", "-2", "-3"], "0"))
        .unwrap()
        .statement
        .contains("maximum"));
    // mixed signs, H4 = I1^2 + I2^2 + I3^2: Kolmogorov det(2 I) = 8, isoenergetic -det(A) w^T A^-1 w = -8 * 14/2
    let v = verdict_n(&nf3(["1", "-2", "3"], "I1^2 + I2^2 + I3^2")).unwrap();
    assert_eq!(v.conclusion, Conclusion::InvariantTori);
    assert_eq!(v.nondegeneracy, Some(Nondegeneracy::Isoenergetic));
    assert_eq!(v.isoenergetic.as_deref(), Some("-56"));
    assert_eq!(v.kolmogorov.as_deref(), Some("8"));
    assert!(
        v.statement.contains("NOT Lyapunov stability"),
        "{}",
        v.statement
    );
    assert!(v.statement.contains("Arnold diffusion"));
    // w^T A^-1 w = 0 for A = 2 diag(1, 1, -1), w = (3, 4, -5): isoenergetic 0, Kolmogorov -8
    let v = verdict_n(&nf3(["3", "4", "-5"], "I1^2 + I2^2 - I3^2")).unwrap();
    assert_eq!(v.isoenergetic.as_deref(), Some("0"));
    assert_eq!(v.nondegeneracy, Some(Nondegeneracy::Kolmogorov));
    assert!(v
        .statement
        .contains("Kolmogorov's determinant det(d2H4/dI2) != 0"));
    // H4 = (I1 + I2)^2 with w = (1, -1, 2): both vanish
    let v = verdict_n(&nf3(["1", "-1", "2"], "(I1 + I2)^2")).unwrap();
    assert_eq!(v.conclusion, Conclusion::Undecided);
    assert!(
        v.statement.starts_with("undecided to order 4"),
        "{}",
        v.statement
    );
    // order 1: undecided; two degrees of freedom: refused (the 2-DOF verdict applies)
    let mut n1 = nf3(["1", "-1", "2"], "0");
    n1.order = 1;
    n1.h.truncate(2);
    assert_eq!(verdict_n(&n1).unwrap().conclusion, Conclusion::Undecided);
    let v2 = actions(2);
    let two = NormalForm {
        order: 1,
        omega: vec![r("1"), r("-1")],
        actions: v2.clone(),
        h: vec![MPoly::zero(&v2), MPoly::zero(&v2)],
        generators: Generators::None,
    };
    assert!(verdict_n(&two).is_err());
}

/// The engine's exact 3-DOF normal form and its f64 counterpart give the same verdict; the
/// floating determinants agree with the exact ones within their rounding bounds, and a
/// determinant that is exactly 0 is not declared non-zero in floating point.
#[test]
fn exact_and_floating_verdicts_agree_on_an_engine_normal_form() {
    let qp = Vars::new(&["q1", "p1", "q2", "p2", "q3", "p3"]).unwrap();
    let h = parse_mpoly(
        &qp,
        "(q1^2+p1^2)/2 - 7/5*(q2^2+p2^2)/2 + 3/11*(q3^2+p3^2)/2 + 3/2*q1*q2*q3 - 2*q1^4 + 5/3*q2^2*q3^2",
    )
    .unwrap();
    let omega = [r("1"), r("-7/5"), r("3/11")];
    let ex = normalize_real::<Gauss>(&h, &omega, &[], 4)
        .unwrap()
        .to_normal_form()
        .unwrap();
    let of: Vec<f64> = omega.iter().map(|o| o.to_f64()).collect();
    let fl = normalize_real::<C64>(&h.map_coeffs(|c| c.to_f64()), &of, &[], 4)
        .unwrap()
        .to_real()
        .unwrap();
    let ve = verdict_n(&ex).unwrap();
    let u = f64::EPSILON / 2.0;
    let vf = verdict_n_float(&fl, 1e-13, u).unwrap();
    assert_eq!(ve.conclusion, Conclusion::InvariantTori);
    assert_eq!(
        (ve.conclusion, ve.nondegeneracy),
        (vf.conclusion, vf.nondegeneracy)
    );
    for (e, f) in [
        (
            isoenergetic(&ex.h[2], &ex.omega).unwrap(),
            isoenergetic_float(&fl.h[2], &fl.omega).unwrap(),
        ),
        (
            kolmogorov(&ex.h[2]).unwrap(),
            kolmogorov_float(&fl.h[2]).unwrap(),
        ),
    ] {
        let bound = f.rounding_bound(1e-13, u);
        assert!((f.value - e.to_f64()).abs() <= bound, "{f:?} vs {e}");
        assert!(f.is_nonzero(1e-13, u));
    }
    // exactly singular: H4 = (I1 + I2)^2 with omega = (1, -1, 2) (both determinants 0),
    // entries perturbed by rounding
    let third = 1.0 / 3.0;
    let v = actions(3);
    let p = MPoly::from_terms(
        &v,
        vec![
            (vec![2, 0, 0], third * 3.0),
            (vec![1, 1, 0], 2.0 * third * 3.0),
            (vec![0, 2, 0], 0.1 * 10.0),
        ],
    )
    .unwrap();
    let w = [0.1 * 10.0, -1.0, 2.0];
    let d = isoenergetic_float(&p, &w).unwrap();
    assert!(!d.is_nonzero(1e-15, u), "{d:?}");
    let d = kolmogorov_float(&p).unwrap();
    assert!(!d.is_nonzero(1e-15, u), "{d:?}");
    // and a clear non-zero is seen: det diag(2, 2, 2) = 8 with magnitude 8
    let q = parse_mpoly(&v, "I1^2 + I2^2 + I3^2")
        .unwrap()
        .map_coeffs(|c| c.to_f64());
    let d = kolmogorov_float(&q).unwrap();
    assert_eq!((d.value, d.magnitude), (8.0, 8.0));
    assert!(d.is_nonzero(1e-3, u) && !d.is_nonzero(2.0, u));
}
