//! The normal form of eq. (HamToBeNormaled), by the invariant route (steps 1-4), with the
//! independent complex Birkhoff route (step 5) for cross-checks, and evaluation (step 6).

use crate::complex_birkhoff;
use crate::invariant_route::hamiltonian::hamiltonian_rot;
use crate::invariant_route::invariants::{self, reduce, V3, V4, W1, W2};
use crate::invariant_route::lie_series::normalize;
use crate::invariant_route::linear::hamiltonian_qp;
use crate::invariant_route::scalar::{Params, Scalar};
use crate::normal_form::{Generators, NormalForm};
use kamnf_poly::{Error, Gauss, MPoly, Param, Rat, Ring, Vars, C64};
use std::sync::Arc;

/// The largest order N (normal form through H_{2N}) the command line accepts; packed
/// exponents and running times are comfortable well past it.
pub const MAX_ORDER: u32 = 24;

/// The convention every output states.
pub const CONVENTION: &str = "Normal form in the coordinates (Q1,P1,Q2,P2) of the paper's linear normal form, \
treated with the canonical bracket: the symplectic multiplier 4(f1-f2)(f1+f2) is ignored, as in the paper, \
so H2 = omega1*w1 - omega2*w2 with omega_j = 4(f1-f2)(f1+f2)*f_j; w_j = (Q_j^2+P_j^2)/2.";

/// The variables w1, w2 of a normal form.
pub fn w_vars() -> Arc<Vars> {
    Vars::new(&["w1", "w2"]).expect("valid names")
}

/// rho, sigma, tau, lambda in the invariants, from the coordinate change of step 2:
/// `rho = 8F^2 (w1 + w2 + v4)`, `sigma = 2G^2 (w1 + w2 - v4)`, `tau = -4FG v3`,
/// `lambda = 4FG (w2 - w1)`, F = f1+f2, G = f1-f2.
pub fn rot_in_invariants<S: Scalar>(p: &Params<S>) -> Vec<MPoly<S>> {
    let v = invariants::vars();
    let x = |i| MPoly::<S>::var(&v, i);
    let (f, g) = (p.sum(), p.diff());
    let fg = S::from_i64(4).mul(&f).mul(&g);
    vec![
        (x(W1) + x(W2) + x(V4)).scale(&S::from_i64(8).mul(&f).mul(&f)),
        (x(W1) + x(W2) - x(V4)).scale(&S::from_i64(2).mul(&g).mul(&g)),
        x(V3).scale(&fg.neg()),
        (x(W2) - x(W1)).scale(&fg),
    ]
}

/// The Hamiltonian through degree N in (w1, w2, v3, v4), reduced.
pub fn hamiltonian_invariants<S: Scalar>(p: &Params<S>, n: u32) -> Result<MPoly<S>, Error> {
    Ok(reduce(
        &hamiltonian_rot(p, n)?.compose(&rot_in_invariants(p))?,
    ))
}

fn check_order(n: u32) -> Result<(), Error> {
    if !(2..=MAX_ORDER).contains(&n) {
        return Err(Error::Parse(format!(
            "order {n} is out of range: the normal form order N must be 2..={MAX_ORDER} (H4..H{})",
            2 * MAX_ORDER
        )));
    }
    Ok(())
}

/// The normal form through H_{2N} by the invariant route.
pub fn normal_form<S: Scalar>(p: &Params<S>, n: u32) -> Result<NormalForm<S>, Error> {
    check_order(n)?;
    let h = hamiltonian_invariants(p, n)?;
    let (o1, o2) = (p.omega1(), p.omega2());
    let nf = normalize(&h, n, &o1, &o2)?;
    let wv = w_vars();
    let h =
        nf.h.iter()
            .map(|part| {
                debug_assert!(
                    part.degree_in(V3).unwrap_or(0) == 0 && part.degree_in(V4).unwrap_or(0) == 0
                );
                MPoly::from_terms(
                    &wv,
                    part.terms().map(|(e, c)| (vec![e[W1], e[W2]], c.clone())),
                )
            })
            .collect::<Result<_, _>>()?;
    Ok(NormalForm {
        order: n,
        omega: vec![o1, o2.neg()],
        actions: wv,
        h,
        generators: Generators::Invariants(nf.g),
    })
}

/// The symbolic normal form in f1, f2, mu.
pub fn symbolic(n: u32) -> Result<NormalForm<Param>, Error> {
    normal_form(&Params::symbolic(), n)
}

/// The second route at a rational point: complex Birkhoff normal form of the Hamiltonian in
/// (Q1, P1, Q2, P2); returns H_{2k} in (w1, w2) for k = 0..=N.
pub fn second_route(p: &Params<Rat>, n: u32) -> Result<Vec<MPoly<Rat>>, Error> {
    check_order(n)?;
    let h = hamiltonian_qp(p, n)?;
    let nf =
        complex_birkhoff::normalize_strict::<Gauss>(&h, &[p.omega1(), p.omega2().neg()], 2 * n)?;
    in_w(&nf.h)
}

/// The second route in floating point.
pub fn second_route_f64(p: &Params<f64>, n: u32) -> Result<Vec<MPoly<f64>>, Error> {
    check_order(n)?;
    let h = hamiltonian_qp(p, n)?;
    let nf = complex_birkhoff::normalize_strict::<C64>(&h, &[p.omega1(), -p.omega2()], 2 * n)?;
    in_w(&nf.h)
}

/// Parts in the engine's actions (I1, I2) renamed to the paper's (w1, w2).
fn in_w<S: Ring>(parts: &[MPoly<S>]) -> Result<Vec<MPoly<S>>, Error> {
    let wv = w_vars();
    parts
        .iter()
        .map(|p| MPoly::from_terms(&wv, p.terms().map(|(e, c)| (e, c.clone()))))
        .collect()
}

/// The paper's positive frequencies `(omega1, omega2)` of a normal form of this route, whose
/// `H2 = omega1 w1 - omega2 w2` is stored as the signed `omega = [omega1, -omega2]`.
pub fn paper_omegas<S: Ring>(nf: &NormalForm<S>) -> (S, S) {
    (nf.omega[0].clone(), nf.omega[1].neg())
}
