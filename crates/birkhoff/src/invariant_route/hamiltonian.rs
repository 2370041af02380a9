//! Step 1: the Hamiltonian of eq. (HamToBeNormaled), Taylor-expanded exactly.
//!
//! ```text
//! H = (f1+f2)/2 ((u1 + f q2)^2 - (q1 u1 + q2 u2)^2 + (u2 - f q1)^2)
//!     - f1 f2 / (2 (f1+f2)) |q|^2 + mu (sqrt(1 - |q|^2) + |q|^2/2),   f = 1/(1 + sqrt(1 - |q|^2))
//! ```
//! The inessential constant `mu` is dropped, so `H(0) = 0`.
//!
//! Two forms are built: the polynomial in (q1, q2, u1, u2), and the same function of the
//! rotation invariants rho = |q|^2, sigma = |u|^2, tau = q.u, lambda = q1 u2 - q2 u1, which is
//! what the invariant route of the normal form starts from. A test checks that they agree.

use crate::invariant_route::scalar::{Params, Scalar};
use kamnf_poly::{Error, MPoly, Rat, Ring, Series, Vars};
use std::sync::Arc;

/// Series of f(t) = 1/(1 + sqrt(1 - t)) and of sqrt(1 - t) - 1 + t/2, to `t^n`: the two
/// non-polynomial pieces of eq. (HamToBeNormaled), in t = |q|^2.
pub fn series<S: Scalar>(n: usize) -> (Series<S>, Series<S>) {
    let one = Series::<Rat>::one(n + 1);
    let s = one
        .sub(&Series::var(n + 1))
        .sqrt()
        .expect("constant term 1");
    let f = one.add(&s).inv().expect("constant term 2");
    let mut g = s.coeffs().to_vec();
    g[0] = Rat::zero();
    if n >= 1 {
        g[1] = g[1].add(&"1/2".parse().expect("1/2"));
    }
    let conv = |c: &[Rat]| Series::new(c.iter().map(|x| S::from_rat(x.clone())).collect());
    (conv(f.coeffs()), conv(&g))
}

/// The variables q1, q2, u1, u2.
pub fn qu_vars() -> Arc<Vars> {
    Vars::new(&["q1", "q2", "u1", "u2"]).expect("valid names")
}

/// The variables rho, sigma, tau, lambda of the invariant form.
pub fn rot_vars() -> Arc<Vars> {
    Vars::new(&["rho", "sigma", "tau", "lambda"]).expect("valid names")
}

fn scale_half<S: Scalar>(p: &MPoly<S>) -> MPoly<S> {
    p.scale(&S::from_rat("1/2".parse().expect("1/2")))
}

/// eq. (HamToBeNormaled) in (q1, q2, u1, u2), all terms of degree at most `2n`.
pub fn hamiltonian_qu<S: Scalar>(p: &Params<S>, n: u32) -> Result<MPoly<S>, Error> {
    let v = qu_vars();
    let x: Vec<MPoly<S>> = (0..4).map(|i| MPoly::var(&v, i)).collect();
    let (q1, q2, u1, u2) = (&x[0], &x[1], &x[2], &x[3]);
    let d = 2 * n;
    let rho = q1 * q1 + q2 * q2;
    let (fs, gs) = series::<S>(n as usize);
    let f = fs.substitute(&rho, d)?;
    let a = (u1 + &(&f * q2)).truncate(d);
    let b = q1 * u1 + q2 * u2;
    let c = (u2 - &(&f * q1)).truncate(d);
    let kinetic = (&a * &a - &b * &b + &c * &c).truncate(d);
    let sum = p.sum();
    let pot = rho.scale(&p.f1.mul(&p.f2).div(&S::from_i64(2).mul(&sum))?);
    let grav = gs.substitute(&rho, d)?.scale(&p.mu);
    Ok(scale_half(&kinetic).scale(&sum) - pot + grav)
}

/// The same Hamiltonian as a polynomial in rho, sigma, tau, lambda (each of degree 2 in
/// (q, u)), all terms of weight at most `n`:
/// `(f1+f2)/2 (sigma - 2 f lambda + f^2 rho - tau^2) - f1 f2/(2(f1+f2)) rho + mu(...)`.
pub fn hamiltonian_rot<S: Scalar>(p: &Params<S>, n: u32) -> Result<MPoly<S>, Error> {
    let v = rot_vars();
    let x: Vec<MPoly<S>> = (0..4).map(|i| MPoly::var(&v, i)).collect();
    let (rho, sigma, tau, lambda) = (&x[0], &x[1], &x[2], &x[3]);
    let (fs, gs) = series::<S>(n as usize);
    let f = fs.substitute(rho, n)?;
    let two = S::from_i64(2);
    let kinetic = (sigma - &(&f * lambda).scale(&two) + &(&(&f * &f).truncate(n) * rho)
        - tau * tau)
        .truncate(n);
    let sum = p.sum();
    let pot = rho.scale(&p.f1.mul(&p.f2).div(&two.mul(&sum))?);
    let grav = gs.substitute(rho, n)?.scale(&p.mu);
    Ok(scale_half(&kinetic).scale(&sum) - pot + grav)
}

/// rho, sigma, tau, lambda as polynomials in (q1, q2, u1, u2).
pub fn rot_images<S: Scalar>() -> Vec<MPoly<S>> {
    let v = qu_vars();
    let x: Vec<MPoly<S>> = (0..4).map(|i| MPoly::var(&v, i)).collect();
    vec![
        &x[0] * &x[0] + &x[1] * &x[1],
        &x[2] * &x[2] + &x[3] * &x[3],
        &x[0] * &x[2] + &x[1] * &x[3],
        &x[0] * &x[3] - &x[1] * &x[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point() -> Params<Rat> {
        Params::at(
            "3".parse().unwrap(),
            "1".parse().unwrap(),
            "1/2".parse().unwrap(),
        )
        .unwrap()
    }

    #[test]
    fn both_forms_are_the_same_function() {
        for n in 1..=5 {
            let p = point();
            let h = hamiltonian_qu(&p, n).unwrap();
            let r = hamiltonian_rot(&p, n)
                .unwrap()
                .compose(&rot_images())
                .unwrap();
            assert_eq!(h, r, "order {n}");
        }
        let s = Params::symbolic();
        let h = hamiltonian_qu(&s, 3).unwrap();
        let r = hamiltonian_rot(&s, 3)
            .unwrap()
            .compose(&rot_images())
            .unwrap();
        assert_eq!(h, r);
    }

    #[test]
    fn expansion_matches_the_closed_form_numerically() {
        // H at a small point against the formula evaluated in f64; the closed form loses ~1e-16
        // absolutely in sqrt(1 - r2) + r2/2 - 1, the truncation error is below 1e-25
        let p = Params::<f64> {
            f1: 3.0,
            f2: 1.0,
            mu: 0.5,
        };
        let h = hamiltonian_qu(&p, 8).unwrap();
        let (q1, q2, u1, u2) = (0.03, -0.02, 0.05, 0.01);
        let r2: f64 = q1 * q1 + q2 * q2;
        let f = 1.0 / (1.0 + (1.0 - r2).sqrt());
        let exact = 2.0
            * ((u1 + f * q2).powi(2) - (q1 * u1 + q2 * u2).powi(2) + (u2 - f * q1).powi(2))
            - 3.0 / 8.0 * r2
            + 0.5 * ((1.0 - r2).sqrt() + r2 / 2.0 - 1.0);
        let approx = h.eval_f64(&[q1, q2, u1, u2]).unwrap();
        assert!((exact - approx).abs() < 2e-16, "{exact} vs {approx}");
    }

    #[test]
    fn no_constant_and_no_odd_terms() {
        let h = hamiltonian_qu(&Params::symbolic(), 4).unwrap();
        assert!(h
            .terms()
            .all(|(e, _)| e.iter().sum::<u32>() % 2 == 0 && e.iter().sum::<u32>() > 0));
        assert_eq!(h.degree(), Some(8));
    }
}
