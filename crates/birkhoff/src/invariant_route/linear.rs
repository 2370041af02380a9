//! Step 2: the linear normal form.
//!
//! The paper's eigenvectors (in (q1, q2, u1, u2)), with F = f1+f2 and G = f1-f2:
//! `e1 = (2F, 0, 0, -G)`, `e2 = (0, 2F, G, 0)`, `e3 = (0, 2F, -G, 0)`, `e4 = (2F, 0, 0, G)`,
//! and `(q1, q2, u1, u2) = Q1 e1 + P1 e2 + Q2 e3 + P2 e4`. In (Q1, P1, Q2, P2) the symplectic
//! form is `4 (f1-f2)(f1+f2)` times the canonical one. Like the paper, kamnf then *ignores
//! that multiplier*: the Hamiltonian in (Q, P) is treated with the canonical bracket, which
//! rescales time by `4(f1-f2)(f1+f2)`; so `omega_j = 4(f1-f2)(f1+f2) f_j`, not `f_j`.

use crate::invariant_route::scalar::{Params, Scalar};
use kamnf_poly::{Error, MPoly, Vars};
use std::sync::Arc;

/// The variables Q1, P1, Q2, P2.
pub fn qp_vars() -> Arc<Vars> {
    Vars::new(&["Q1", "P1", "Q2", "P2"]).expect("valid names")
}

/// The columns e1..e4, each a vector in (q1, q2, u1, u2).
pub fn eigenvectors<S: Scalar>(p: &Params<S>) -> [[S; 4]; 4] {
    let (f, g) = (S::from_i64(2).mul(&p.sum()), p.diff());
    let z = S::zero();
    [
        [f.clone(), z.clone(), z.clone(), g.neg()],
        [z.clone(), f.clone(), g.clone(), z.clone()],
        [z.clone(), f.clone(), g.neg(), z.clone()],
        [f, z.clone(), z, g],
    ]
}

/// q1, q2, u1, u2 as linear polynomials in (Q1, P1, Q2, P2).
pub fn coordinate_change<S: Scalar>(p: &Params<S>) -> Vec<MPoly<S>> {
    let v = qp_vars();
    let e = eigenvectors(p);
    (0..4)
        .map(|row| {
            (0..4).fold(MPoly::zero(&v), |acc, col| {
                acc + MPoly::var(&v, col).scale(&e[col][row])
            })
        })
        .collect()
}

/// The Hamiltonian in (Q1, P1, Q2, P2): eq. (HamToBeNormaled) composed with the coordinate
/// change, all terms of degree at most `2n`.
pub fn hamiltonian_qp<S: Scalar>(p: &Params<S>, n: u32) -> Result<MPoly<S>, Error> {
    crate::invariant_route::hamiltonian::hamiltonian_qu(p, n)?.compose(&coordinate_change(p))
}

/// `E^T J E` for the canonical `J` of (q1, q2, u1, u2): the symplectic form in the new basis.
pub fn symplectic_gram<S: Scalar>(p: &Params<S>) -> [[S; 4]; 4] {
    let e = eigenvectors(p);
    // omega(x, y) = x_q . y_u - x_u . y_q
    let omega = |x: &[S; 4], y: &[S; 4]| {
        x[0].mul(&y[2])
            .add(&x[1].mul(&y[3]))
            .sub(&x[2].mul(&y[0]))
            .sub(&x[3].mul(&y[1]))
    };
    std::array::from_fn(|i| std::array::from_fn(|j| omega(&e[i], &e[j])))
}

/// The linearisation `dx/dt = A x` of eq. (HamToBeNormaled) at the origin in (q1, q2, u1,
/// u2), from the Hessian of the quadratic part: `A = J Hess(H2)`.
pub fn linearisation<S: Scalar>(p: &Params<S>) -> Result<[[S; 4]; 4], Error> {
    let h2 = crate::invariant_route::hamiltonian::hamiltonian_qu(p, 1)?;
    let hess = |i: usize, j: usize| h2.derivative(i).derivative(j).constant_term();
    // dq_i/dt = dH/du_i, du_i/dt = -dH/dq_i
    Ok(std::array::from_fn(|r| {
        std::array::from_fn(|c| {
            if r < 2 {
                hess(r + 2, c)
            } else {
                hess(r - 2, c).neg()
            }
        })
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::Ring;

    #[test]
    #[allow(clippy::needless_range_loop)] // (i, j) index a matrix
    fn symplectic_multiplier_is_4_f1_minus_f2_f1_plus_f2() {
        let p = Params::symbolic();
        let g = symplectic_gram(&p);
        let m = p.multiplier();
        // canonical form in (Q1, P1, Q2, P2): omega(e1, e2) = omega(e3, e4) = m, others 0
        for i in 0..4 {
            for j in 0..4 {
                let want = match (i, j) {
                    (0, 1) | (2, 3) => m.clone(),
                    (1, 0) | (3, 2) => m.neg(),
                    _ => kamnf_poly::Param::zero(),
                };
                assert_eq!(g[i][j], want, "entry ({i},{j})");
            }
        }
    }

    #[test]
    fn quadratic_part_is_omega1_w1_minus_omega2_w2() {
        let p = Params::symbolic();
        let h = hamiltonian_qp(&p, 1).unwrap();
        let v = qp_vars();
        let x: Vec<MPoly<_>> = (0..4).map(|i| MPoly::var(&v, i)).collect();
        let half = kamnf_poly::Param::from_rat("1/2".parse().unwrap());
        let w1 = (&x[0] * &x[0] + &x[1] * &x[1]).scale(&half);
        let w2 = (&x[2] * &x[2] + &x[3] * &x[3]).scale(&half);
        assert_eq!(h, w1.scale(&p.omega1()) - w2.scale(&p.omega2()));
    }
}
