//! The exact checks of steps 2 and 3 as functions, so that tests and the report run the same
//! code: each returns whether the identity holds.

use crate::invariant_route::invariants::{
    bracket, bracket_matrix, qp_bracket, relation, to_qp, vars,
};
use crate::invariant_route::linear::{hamiltonian_qp, qp_vars, symplectic_gram};
use crate::invariant_route::scalar::Params;
use kamnf_poly::{MPoly, Param, Rat, Ring};

/// In (Q1, P1, Q2, P2) the symplectic form is `4(f1-f2)(f1+f2)` times the canonical one.
pub fn symplectic_multiplier() -> bool {
    let p = Params::symbolic();
    let g = symplectic_gram(&p);
    let m = p.multiplier();
    (0..4).all(|i| {
        (0..4).all(|j| {
            let want = match (i, j) {
                (0, 1) | (2, 3) => m.clone(),
                (1, 0) | (3, 2) => m.neg(),
                _ => Param::zero(),
            };
            g[i][j] == want
        })
    })
}

/// The quadratic part in (Q, P) is `omega1 w1 - omega2 w2`.
pub fn quadratic_part() -> bool {
    let p = Params::symbolic();
    let Ok(h) = hamiltonian_qp(&p, 1) else {
        return false;
    };
    let v = qp_vars();
    let x: Vec<MPoly<Param>> = (0..4).map(|i| MPoly::var(&v, i)).collect();
    let half = Param::from_rat("1/2".parse().expect("1/2"));
    let w1 = (&x[0] * &x[0] + &x[1] * &x[1]).scale(&half);
    let w2 = (&x[2] * &x[2] + &x[3] * &x[3]).scale(&half);
    h == w1.scale(&p.omega1()) - w2.scale(&p.omega2())
}

/// Relation (35) is a Casimir of the bracket (33).
pub fn relation_is_casimir() -> bool {
    let v = vars();
    let c = relation::<Rat>(&v);
    (0..4).all(|i| bracket(&c, &MPoly::var(&v, i)).is_zero())
}

/// The bracket matrix (33) agrees with brackets computed from the definitions of the
/// invariants in (Q1, P1, Q2, P2).
pub fn bracket_matrix_from_definitions() -> bool {
    let m = bracket_matrix::<Rat>();
    let v = vars();
    (0..4).all(|i| {
        (0..4).all(|j| {
            let (Ok(a), Ok(b), Ok(mij)) = (
                to_qp(&MPoly::var(&v, i)),
                to_qp(&MPoly::var(&v, j)),
                to_qp(&m[i][j]),
            ) else {
                return false;
            };
            mij == qp_bracket(&a, &b)
        })
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_check_holds() {
        assert!(super::symplectic_multiplier());
        assert!(super::quadratic_part());
        assert!(super::relation_is_casimir());
        assert!(super::bracket_matrix_from_definitions());
    }
}
