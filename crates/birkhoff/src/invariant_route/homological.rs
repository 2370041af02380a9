//! The homological equation eq. (homological) in the invariants.
//!
//! `{G, H2} = (omega1 - omega2) L G` with `L = -v4 d/dv3 + v3 d/dv4`, the rotation of the
//! (v3, v4) plane. On the representatives with v4 to at most the first power,
//! `P = P0(w, v3) + v4 P1(w, v3)`, one has
//! `L P = v3 P1 - (4 w1 w2 - v3^2) dP1/dv3 - v4 dP0/dv3`,
//! so `L G = R - N` is solved without linear algebra: `G0 = -integral of R1 dv3`, and the
//! coefficients `g_c` of `G1 = sum g_c v3^c` from the top down by
//! `m g_{m-1} - 4 (m+1) w1 w2 g_{m+1} = r_m`; what is left at `v3^0`, `N = r_0 + 4 w1 w2 g_1`,
//! is the part of `R` in the kernel of `L`: the normal form, a function of w1, w2 alone.

use crate::invariant_route::invariants::{V3, V4, W1, W2};
use kamnf_poly::{MPoly, Rat, Ring};

/// The operator `L = -v4 d/dv3 + v3 d/dv4`, reduced (used to check solutions).
pub fn rotation<R: Ring>(p: &MPoly<R>) -> MPoly<R> {
    let v = p.vars().clone();
    let x = |i| MPoly::<R>::var(&v, i);
    crate::invariant_route::invariants::reduce(
        &(x(V3) * p.derivative(V4) - x(V4) * p.derivative(V3)),
    )
}

/// Solves `L G = R - N` for a reduced `R`; returns `(G, N)` with `N` a polynomial in w1, w2
/// and `G` without terms in w1, w2 alone.
pub fn solve<R: Ring>(r: &MPoly<R>, from_rat: impl Fn(Rat) -> R) -> (MPoly<R>, MPoly<R>) {
    let v = r.vars().clone();
    let l = v.layout();
    let x = |i| MPoly::<R>::var(&v, i);
    let inv = |m: u32| from_rat(Rat::new(1.into(), (m as i64).into()).expect("m > 0"));
    // G0 from the v4-linear part
    let mut g0 = Vec::new();
    let top = r.degree_in(V3).unwrap_or(0) as usize;
    let mut r0: Vec<MPoly<R>> = vec![MPoly::zero(&v); top + 1];
    for (e, c) in r.terms() {
        debug_assert!(e[V4] <= 1, "solve needs a reduced right-hand side");
        if e[V4] == 1 {
            let mut ge = e.clone();
            ge[V4] = 0;
            ge[V3] += 1;
            g0.push((ge, c.mul(&inv(e[V3] + 1)).neg()));
        } else {
            let mut ce = e.clone();
            ce[V3] = 0;
            let mono = l.pack(&ce).expect("fits");
            r0[e[V3] as usize] = r0[e[V3] as usize].add(&MPoly::one(&v).mul_term(mono, c));
        }
    }
    // g_{m-1} = (r_m + 4 (m+1) w1 w2 g_{m+1}) / m, from m = top down to 1
    let w12 = (x(W1) * x(W2)).scale(&R::from_i64(4));
    let mut g: Vec<MPoly<R>> = vec![MPoly::zero(&v); top + 2];
    for m in (1..=top).rev() {
        let up = if m + 1 < g.len() {
            (&w12 * &g[m + 1]).scale(&R::from_i64(m as i64 + 1))
        } else {
            MPoly::zero(&v)
        };
        g[m - 1] = (&r0[m] + &up).scale(&inv(m as u32));
    }
    let n = if top >= 1 {
        &r0[0] + &(&w12 * &g[1])
    } else {
        r0[0].clone()
    };
    let mut gpoly = MPoly::from_terms(&v, g0).expect("same ring");
    for (c, gc) in g.iter().enumerate() {
        if !gc.is_zero() {
            gpoly = gpoly + gc * &(x(V4) * x(V3).pow(c as u32));
        }
    }
    (gpoly, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::invariant_route::invariants::{reduce, vars};

    #[test]
    fn solution_satisfies_the_equation() {
        let v = vars();
        let x = |i| MPoly::<Rat>::var(&v, i);
        // a reduced right-hand side of degree 5 with every kind of term
        let r = reduce(
            &(x(V3).pow(5) + x(W1) * x(V3).pow(3) * x(V4).scale(&Rat::from(3))
                - x(W1).pow(2) * x(W2) * x(V3).pow(2)
                + x(W2).pow(5).scale(&Rat::from(7))
                + x(W1) * x(W2) * x(V4) * x(V3).pow(2)),
        );
        let (g, n) = solve(&r, |q| q);
        assert_eq!(rotation(&g), &r - &n);
        assert!(n.degree_in(V3).unwrap_or(0) == 0 && n.degree_in(V4).unwrap_or(0) == 0);
        // N is the average of R over the rotation: for v3^2 that is (v3^2 + v4^2)/2 = 2 w1 w2
        let (_, n2) = solve(&x(V3).pow(2), |q| q);
        assert_eq!(n2, (x(W1) * x(W2)).scale(&Rat::from(2)));
    }
}
