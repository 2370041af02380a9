//! Step 3: the SO(2) invariants and their Poisson algebra.
//!
//! The paper's invariants are `w1 = (Q1^2+P1^2)/2`, `w2 = (Q2^2+P2^2)/2`,
//! `w3 = (Q1 Q2 - P1 P2)/sqrt2`, `w4 = (Q1 P2 + Q2 P1)/sqrt2`, with relation eq. (35)
//! `2 w1 w2 = w3^2 + w4^2` and bracket matrix eq. (33). To stay in Q, kamnf computes with
//! `v3 = sqrt2 w3 = Q1 Q2 - P1 P2` and `v4 = sqrt2 w4 = Q1 P2 + Q2 P1`; then the relation is
//! `4 w1 w2 = v3^2 + v4^2` and (33) becomes
//! `{w1,v3} = {w2,v3} = v4`, `{w1,v4} = {w2,v4} = -v3`, `{v3,v4} = -2(w1+w2)`.
//! A normal form only involves w1 and w2, which the scaling does not touch.
//!
//! Bracket convention: (33) holds for `{F,G} = sum_j dF/dP_j dG/dQ_j - dF/dQ_j dG/dP_j`, and
//! this is the bracket used throughout (`dF/dt = {F, H}`); the normal form does not depend on
//! the sign, only the generating functions do.

use kamnf_poly::{Error, Field, MPoly, Ring, Vars};
use std::sync::Arc;

/// Indices of the invariant variables.
pub const W1: usize = 0;
pub const W2: usize = 1;
pub const V3: usize = 2;
pub const V4: usize = 3;

/// The variables w1, w2, v3, v4.
pub fn vars() -> Arc<Vars> {
    Vars::new(&["w1", "w2", "v3", "v4"]).expect("valid names")
}

/// `4 w1 w2 - v3^2 - v4^2`, which vanishes on the invariants (eq. (35) scaled).
pub fn relation<R: Ring>(v: &Arc<Vars>) -> MPoly<R> {
    let x = |i| MPoly::<R>::var(v, i);
    (x(W1) * x(W2)).scale(&R::from_i64(4)) - x(V3) * x(V3) - x(V4) * x(V4)
}

/// The representative with `v4` to at most the first power, using `v4^2 = 4 w1 w2 - v3^2`.
pub fn reduce<R: Ring>(p: &MPoly<R>) -> MPoly<R> {
    if p.degree_in(V4).unwrap_or(0) <= 1 {
        return p.clone();
    }
    let v = p.vars().clone();
    let l = v.layout();
    // (4 w1 w2 - v3^2)^m for the m needed, expanded once
    let maxm = p.degree_in(V4).unwrap_or(0) / 2;
    let base = (MPoly::<R>::var(&v, W1) * MPoly::var(&v, W2)).scale(&R::from_i64(4))
        - MPoly::var(&v, V3).pow(2);
    let mut pows = vec![MPoly::one(&v)];
    for m in 1..=maxm as usize {
        let next = &pows[m - 1] * &base;
        pows.push(next);
    }
    // every expanded term into one list, sorted and collected once (adding each expansion
    // to a running sum would merge the whole sum once per term)
    let mut terms: Vec<(u64, R)> = Vec::new();
    for (e, c) in p.terms() {
        let m = (e[V4] / 2) as usize;
        let mut rest = e.clone();
        rest[V4] %= 2;
        let mono = l.pack(&rest).expect("smaller exponents fit");
        if m == 0 {
            terms.push((mono, c.clone()));
            continue;
        }
        let (pe, pc) = pows[m].raw();
        terms.extend(
            pe.iter()
                .map(|&x| l.mul_unchecked(x, mono))
                .zip(pc.iter().map(|x| x.mul(c))),
        );
    }
    MPoly::from_packed(&v, terms)
}

/// `{F, G}` of polynomials in the invariants, from the bracket matrix, reduced:
/// `v4 (S_F G_3 - F_3 S_G) - v3 (S_F G_4 - F_4 S_G) - 2 (w1 + w2)(F_3 G_4 - F_4 G_3)` with
/// `S = d/dw1 + d/dw2`.
pub fn bracket<R: Ring>(f: &MPoly<R>, g: &MPoly<R>) -> MPoly<R> {
    let v = f.vars().clone();
    let x = |i| MPoly::<R>::var(&v, i);
    let (f3, f4, g3, g4) = (
        f.derivative(V3),
        f.derivative(V4),
        g.derivative(V3),
        g.derivative(V4),
    );
    let sf = f.derivative(W1) + f.derivative(W2);
    let sg = g.derivative(W1) + g.derivative(W2);
    let a = &sf * &g3 - &f3 * &sg;
    let b = &sf * &g4 - &f4 * &sg;
    let c = &f3 * &g4 - &f4 * &g3;
    let w = (x(W1) + x(W2)).scale(&R::from_i64(-2));
    reduce(&(x(V4) * a - x(V3) * b + w * c))
}

/// The bracket matrix `{x_i, x_j}` of (w1, w2, v3, v4), from [`bracket`].
pub fn bracket_matrix<R: Ring>() -> Vec<Vec<MPoly<R>>> {
    let v = vars();
    (0..4)
        .map(|i| {
            (0..4)
                .map(|j| bracket(&MPoly::<R>::var(&v, i), &MPoly::var(&v, j)))
                .collect()
        })
        .collect()
}

/// w1, w2, v3, v4 as polynomials in (Q1, P1, Q2, P2).
pub fn qp_images<R: Field>() -> Vec<MPoly<R>> {
    let v = crate::invariant_route::linear::qp_vars();
    let x = |i| MPoly::<R>::var(&v, i);
    let half = R::from_i64(2).inv().expect("2 is invertible");
    vec![
        (x(0) * x(0) + x(1) * x(1)).scale(&half),
        (x(2) * x(2) + x(3) * x(3)).scale(&half),
        x(0) * x(2) - x(1) * x(3),
        x(0) * x(3) + x(2) * x(1),
    ]
}

/// The canonical bracket in (Q1, P1, Q2, P2) with the sign convention of the module docs.
pub fn qp_bracket<R: Ring>(f: &MPoly<R>, g: &MPoly<R>) -> MPoly<R> {
    let mut acc = MPoly::zero(f.vars());
    for j in 0..2 {
        let (q, p) = (2 * j, 2 * j + 1);
        acc = acc + f.derivative(p) * g.derivative(q) - f.derivative(q) * g.derivative(p);
    }
    acc
}

/// Rewrites a polynomial in the invariants as a polynomial in (Q1, P1, Q2, P2).
pub fn to_qp<R: Field>(p: &MPoly<R>) -> Result<MPoly<R>, Error> {
    p.compose(&qp_images::<R>())
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::Rat;

    #[test]
    fn relation_is_a_casimir() {
        let v = vars();
        let c = relation::<Rat>(&v);
        for i in 0..4 {
            assert!(
                bracket(&c, &MPoly::var(&v, i)).is_zero(),
                "with variable {i}"
            );
        }
    }

    #[test]
    #[allow(clippy::needless_range_loop)] // (i, j) index a matrix
    fn matrix_agrees_with_brackets_in_qp() {
        let m = bracket_matrix::<Rat>();
        for i in 0..4 {
            for j in 0..4 {
                let direct = qp_bracket(
                    &to_qp(&MPoly::var(&vars(), i)).unwrap(),
                    &to_qp(&MPoly::var(&vars(), j)).unwrap(),
                );
                assert_eq!(to_qp(&m[i][j]).unwrap(), direct, "entry ({i},{j})");
            }
        }
    }

    #[test]
    fn matrix_is_eq_33_after_scaling() {
        // (33): {w1,w3} = w4, {w1,w4} = -w3, {w3,w4} = -(w1+w2); with v = sqrt2 w:
        // {w1,v3} = v4, {w1,v4} = -v3, {v3,v4} = 2{w3,w4} = -2(w1+w2).
        let v = vars();
        let m = bracket_matrix::<Rat>();
        let x = |i| MPoly::<Rat>::var(&v, i);
        assert!(m[W1][W2].is_zero());
        assert_eq!(m[W1][V3], x(V4));
        assert_eq!(m[W2][V3], x(V4));
        assert_eq!(m[W1][V4], -x(V3));
        assert_eq!(m[W2][V4], -x(V3));
        assert_eq!(m[V3][V4], (x(W1) + x(W2)).scale(&Rat::from(-2)));
        assert_eq!(m[V4][V3], (x(W1) + x(W2)).scale(&Rat::from(2)));
    }

    #[test]
    fn reduction_is_exact_on_the_invariants() {
        let v = vars();
        let x = |i| MPoly::<Rat>::var(&v, i);
        let p = x(V4).pow(5) * x(W1) + x(V4).pow(2) * x(V3) - x(W2);
        let r = reduce(&p);
        assert!(r.degree_in(V4).unwrap() <= 1);
        assert_eq!(to_qp(&r).unwrap(), to_qp(&p).unwrap());
    }
}
