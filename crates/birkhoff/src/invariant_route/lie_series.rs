//! Step 4: Lie-series normalisation in the invariants, degree by degree.
//!
//! At step k the Hamiltonian is in normal form below degree k (in w; degree 2k in (Q, P)).
//! The generating function G of degree k solves eq. (homological),
//! `H_k + {G, H_1} = N_k(w1, w2)`, and H becomes `exp(ad_G) H = H + {G,H} + {G,{G,H}}/2! + ...`,
//! truncated at the requested order: `{G, H_i}` has degree `k + i - 1`.

use crate::invariant_route::homological::solve;
use crate::invariant_route::invariants::{bracket, reduce};
use crate::invariant_route::scalar::Scalar;
use kamnf_poly::CdPoly;
use kamnf_poly::{Error, MPoly, Rat, Ring};

/// Weights giving the degree in the invariants w1, w2, v3, v4 (the first four variables);
/// further variables, if any, are parameters of weight 0.
pub fn w_weights(nvars: usize) -> Vec<u32> {
    (0..nvars).map(|i| u32::from(i < 4)).collect()
}

/// Homogeneous parts `parts[d]` (degree d in w) of a polynomial in the invariants.
pub fn split<S: Scalar>(h: &MPoly<S>, n: u32) -> Vec<MPoly<S>> {
    let w = if h.vars().names().iter().any(|x| x == "v3") {
        w_weights(h.vars().len())
    } else {
        // the even representation of crate::invariant_route::reversible: w1, w2, v4, parameters...
        (0..h.vars().len()).map(|i| u32::from(i < 3)).collect()
    };
    (0..=n).map(|d| h.weighted_part(&w, d as u64)).collect()
}

/// The result of [`normalize`].
#[derive(Clone, Debug)]
pub struct Normalized<S> {
    /// `h[k]`: the normal form part of degree k in (w1, w2) (degree 2k in (Q, P)), k = 0..=n.
    pub h: Vec<MPoly<S>>,
    /// `g[k]`: the generating function used at step k (zero for k < 2).
    pub g: Vec<MPoly<S>>,
}

/// `exp(ad_G) H = H + {G,H} + {G,{G,H}}/2! + ...` on homogeneous parts, truncated at the
/// top degree, for any bracket that maps degrees (d, deg G) to `d + shift`. Both routes use it.
pub fn lie_transform<R: Ring>(
    parts: &[MPoly<R>],
    g: &MPoly<R>,
    shift: usize,
    bracket: impl Fn(&MPoly<R>, &MPoly<R>) -> MPoly<R>,
    recip: impl Fn(i64) -> R,
) -> Vec<MPoly<R>> {
    let n = parts.len() - 1;
    let mut acc = parts.to_vec();
    let mut term = parts.to_vec();
    for j in 1i64.. {
        let mut next: Vec<MPoly<R>> = vec![MPoly::zero(g.vars()); n + 1];
        let mut any = false;
        let inv = recip(j);
        for d in 0..=n {
            if d + shift > n || term[d].is_zero() {
                continue;
            }
            let b = bracket(g, &term[d]).scale(&inv);
            if !b.is_zero() {
                any = true;
                next[d + shift] = &next[d + shift] + &b;
            }
        }
        if !any {
            break;
        }
        for d in 0..=n {
            acc[d] = &acc[d] + &next[d];
        }
        term = next;
    }
    acc
}

/// Normalises `h` (a polynomial in w1, w2, v3, v4 whose degree-1 part is
/// `omega1 w1 - omega2 w2`) through degree `n`.
///
/// A Hamiltonian even in v3 (eq. (HamToBeNormaled) is) goes through
/// [`crate::invariant_route::reversible::normalize`], with half the data and two products per bracket; the
/// result, generating functions included, is the same as [`normalize_general`]'s.
pub fn normalize<S: Scalar>(
    h: &MPoly<S>,
    n: u32,
    omega1: &S,
    omega2: &S,
) -> Result<Normalized<S>, Error> {
    let big_omega = frequency_difference(omega1, omega2)?;
    let h = reduce(h);
    let Some(he) = crate::invariant_route::reversible::to_even(&h) else {
        return normalize_general(&h, n, omega1, omega2);
    };
    let inv = S::one().div(&big_omega)?;
    let parts = split(&he, n);
    let v = h.vars().clone();
    if let Some(r) = normalize_rat(&parts, &inv, &v) {
        return Ok(r);
    }
    let (nf, gens) = crate::invariant_route::reversible::normalize(&parts, |p| p.scale(&inv));
    Ok(Normalized {
        h: nf.iter().map(|p| p.embed(&v)).collect::<Result<_, _>>()?,
        g: gens
            .iter()
            .map(|g| crate::invariant_route::reversible::odd_to_invariants(g, &v))
            .collect(),
    })
}

/// Over Q (a rational parameter point), the even route in [`CdPoly`]s: integer numerators over
/// a common denominator, so that sums and products pay no gcd per term. `None` for any other
/// coefficient ring.
fn normalize_rat<S: Scalar>(
    parts: &[MPoly<S>],
    inv_omega: &S,
    v: &std::sync::Arc<kamnf_poly::Vars>,
) -> Option<Normalized<S>> {
    use std::any::Any;
    let parts: Vec<&MPoly<Rat>> = parts
        .iter()
        .map(|p| (p as &dyn Any).downcast_ref::<MPoly<Rat>>())
        .collect::<Option<_>>()?;
    let inv = (inv_omega as &dyn Any).downcast_ref::<Rat>()?;
    let z: Vec<CdPoly> = parts.into_iter().map(CdPoly::from_rat).collect();
    let (nf, gens) = crate::invariant_route::reversible::normalize(&z, |p| p.scale_rat(inv));
    let back = |p: MPoly<Rat>| -> MPoly<S> {
        *(Box::new(p) as Box<dyn Any>)
            .downcast::<MPoly<S>>()
            .expect("S is Rat")
    };
    Some(Normalized {
        h: nf
            .iter()
            .map(|p| back(p.to_rat().embed(v).expect("a subset of the variables")))
            .collect(),
        g: gens
            .iter()
            .map(|g| {
                // over Z, one division per output term
                let num = crate::invariant_route::reversible::odd_to_invariants(g.numer(), v);
                let den = g.denom();
                back(num.map_coeffs(|c| Rat::new(c.clone(), den.clone()).expect("den > 0")))
            })
            .collect(),
    })
}

/// `omega1 - omega2`, the one divisor of the homological equation; zero is resonance.
fn frequency_difference<S: Scalar>(omega1: &S, omega2: &S) -> Result<S, Error> {
    let d = omega1.sub(omega2);
    if d.is_zero() {
        return Err(Error::DivisionByZero(
            "omega1 = omega2: the normal form is resonant".into(),
        ));
    }
    Ok(d)
}

/// [`normalize`] for any Hamiltonian in the invariants: brackets by
/// [`crate::invariant_route::invariants::bracket`], the homological equation by [`crate::invariant_route::homological::solve`].
pub fn normalize_general<S: Scalar>(
    h: &MPoly<S>,
    n: u32,
    omega1: &S,
    omega2: &S,
) -> Result<Normalized<S>, Error> {
    let big_omega = frequency_difference(omega1, omega2)?;
    let mut parts = split(&reduce(h), n);
    let mut gens = vec![MPoly::zero(h.vars()); n as usize + 1];
    for k in 2..=n {
        let (gp, _) = solve(&parts[k as usize], S::from_rat);
        // {G, H1} = Omega L G must equal N_k - H_k = -L G'
        let inv = S::one().div(&big_omega)?.neg();
        let g = gp.scale(&inv);
        parts = lie_transform(&parts, &g, k as usize - 1, bracket, |j| {
            S::from_rat(Rat::new(1.into(), j.into()).expect("j > 0"))
        });
        gens[k as usize] = g;
    }
    Ok(Normalized { h: parts, g: gens })
}
