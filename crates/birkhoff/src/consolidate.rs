//! The fast symbolic route: step 1 of the proof of Th:KAMUWV, "Consolidate parameters",
//! carried through.
//!
//! Two exact symmetries remove every denominator from the computation:
//! - *time scaling*: the normal form of `c H` is `c` times that of `H`, with the same
//!   generating functions. With `F = f1+f2`, `G = f1-f2` and `m = mu/F`, the Hamiltonian
//!   `H/F` is a polynomial in (w; F, G, m), and its frequency difference is
//!   `(omega1 - omega2)/F = 4 G^2`;
//! - *homogeneity*: scaling (f1, f2, mu) by s scales the part of degree d in w by
//!   `s^(2d+1)` (the coordinate change of step 2 is linear in F and G, H is linear in the
//!   parameters, and each Lie step preserves the weights). So `G = 1` loses nothing, and the
//!   powers of G are put back at the end.
//!
//! What is left is a normal form over Q of a polynomial in six variables (w1, w2, v3, v4, F, m)
//! whose only division is by the integer 4 — the dense product kernel's best case. The result
//! is converted to [`Param`] coefficients in (f1, f2, mu) once, at the end. Tests compare it
//! with the direct computation over [`Param`] ([`crate::normal_form::normal_form`]).

use crate::invariants::{reduce, V3, V4, W1, W2};
use crate::lie_series::{normalize, w_weights};
use crate::normal_form::{w_vars, NormalForm, MAX_ORDER};
use crate::scalar::Params;
use kamnf_poly::{Error, MPoly, Param, ParamSpace, Rat, Ring, Series, Vars};
use std::sync::Arc;

const F: usize = 4;
const M: usize = 5;

/// The variables w1, w2, v3, v4, F, m.
pub fn vars() -> Arc<Vars> {
    Vars::new(&["w1", "w2", "v3", "v4", "F", "m"]).expect("valid names")
}

fn r(s: &str) -> Rat {
    s.parse().expect("a rational literal")
}

/// `sum_k c_k p^k`, keeping w-degree at most `n`.
fn substitute(s: &Series<Rat>, p: &MPoly<Rat>, n: u32) -> MPoly<Rat> {
    let v = p.vars().clone();
    let w = w_weights(v.len());
    let mut acc = MPoly::zero(&v);
    for c in s.coeffs().iter().rev() {
        acc = acc
            .mul(p)
            .truncate_weighted(&w, n as u64)
            .add(&MPoly::constant(&v, c.clone()));
    }
    acc
}

/// `H/F` at G = 1 in (w1, w2, v3, v4, F, m), through w-degree `n`, reduced.
pub fn scaled_hamiltonian(n: u32) -> MPoly<Rat> {
    let v = vars();
    let x = |i| MPoly::<Rat>::var(&v, i);
    let wts = w_weights(v.len());
    let cut = |p: MPoly<Rat>| p.truncate_weighted(&wts, n as u64);
    let f = x(F);
    // rho, sigma, tau, lambda at G = 1 (see normal_form::rot_in_invariants)
    let rho = (x(W1) + x(W2) + x(V4)) * (&f * &f).scale(&Rat::from(8));
    let sigma = (x(W1) + x(W2) - x(V4)).scale(&Rat::from(2));
    let tau = (x(V3) * f.clone()).scale(&Rat::from(-4));
    let lambda = ((x(W2) - x(W1)) * f.clone()).scale(&Rat::from(4));
    let order = n as usize + 1;
    let one = Series::<Rat>::one(order);
    let sq = one
        .sub(&Series::var(order))
        .sqrt()
        .expect("constant term 1");
    let fs = one.add(&sq).inv().expect("constant term 2");
    let mut g = sq.coeffs().to_vec();
    g[0] = Rat::zero();
    g[1] = g[1].add(&r("1/2"));
    let ff = substitute(&fs, &rho, n);
    let kinetic = cut(sigma - cut(&ff * &lambda).scale(&Rat::from(2))
        + cut(cut(&ff * &ff) * rho.clone())
        - &tau * &tau);
    // f1 f2 rho / (2 F^2) = (F^2 - 1)(w1 + w2 + v4) at G = 1
    let pot = (&f * &f - MPoly::one(&v)) * (x(W1) + x(W2) + x(V4));
    let grav = substitute(&Series::new(g), &rho, n) * x(M);
    reduce(&(kinetic.scale(&r("1/2")) - pot + grav))
}

/// The symbolic normal form through H_{2N}, by the consolidated route.
pub fn symbolic_fast(n: u32) -> Result<NormalForm<Param>, Error> {
    if !(2..=MAX_ORDER).contains(&n) {
        return Err(Error::Parse(format!(
            "order {n} is out of range 2..={MAX_ORDER}"
        )));
    }
    let h = scaled_hamiltonian(n);
    // (omega1 - omega2)/F = 4 G^2 = 4
    let nf = normalize(&h, n, &Rat::from(4), &Rat::zero())?;
    let space = ParamSpace::standard();
    let wv = w_vars();
    let mut parts = Vec::new();
    for (d, part) in nf.h.iter().enumerate() {
        let mut terms = Vec::new();
        for (e, c) in part.terms() {
            debug_assert!(e[V3] == 0 && e[V4] == 0);
            // c w^a F^i m^j at G = 1, in H: F * c F^i (mu/F)^j G^(2d - i)
            let (i, j) = (e[F] as i64, e[M] as i64);
            let coeff = laurent(&space, c, 1 + i - j, 2 * d as i64 - i, j as u32);
            terms.push((vec![e[W1], e[W2]], coeff));
        }
        parts.push(MPoly::from_terms(&wv, terms)?);
    }
    let p = Params::symbolic();
    Ok(NormalForm {
        order: n,
        omega1: p.omega1(),
        omega2: p.omega2(),
        h: parts,
        generators: Vec::new(),
    })
}

/// `c F^a G^b mu^j` with F = f1+f2, G = f1-f2 and integer (possibly negative) a, b.
fn laurent(space: &Arc<ParamSpace>, c: &Rat, a: i64, b: i64, j: u32) -> Param {
    let mut p = Param::from_rat(c.clone()).mul(&space.param("mu").expect("mu").pow(j));
    for (k, e) in [(0usize, a), (1, b)] {
        p = if e >= 0 {
            p.mul(&space.factor(k).pow(e as u32))
        } else {
            p.div_factor(k, (-e) as u32)
        };
    }
    p
}
