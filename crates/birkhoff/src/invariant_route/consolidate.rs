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
//! What is left is a normal form over Q of a polynomial in (w1, w2, v3, v4, F, m) whose only
//! division is by the integer 4. It is even in v3, so it is built directly in the even
//! representation of [`crate::invariant_route::reversible`] (w1, w2, v4, F, m; [`even_hamiltonian`]; a test
//! checks it against [`scaled_hamiltonian`]), normalised there over integer polynomials with
//! a common denominator ([`CdPoly`]), and converted to [`Param`] coefficients in (f1, f2, mu)
//! once, at the end ([`to_param`]). Tests compare it with the direct computation over
//! [`Param`] ([`crate::invariant_route::route::symbolic`]).

use crate::invariant_route::invariants::{reduce, V3, V4, W1, W2};
use crate::invariant_route::lie_series::w_weights;
use crate::invariant_route::route::{w_vars, MAX_ORDER};
use crate::invariant_route::scalar::Params;
use crate::normal_form::{Generators, NormalForm};
use kamnf_poly::CdPoly;
use kamnf_poly::{Error, Int, MPoly, Param, Rat, Ring, Series, Vars};

use std::collections::BTreeMap;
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

/// `H/F` at G = 1 in (w1, w2, v3, v4, F, m), through w-degree `n`, reduced (the form the
/// general Lie series takes; [`even_hamiltonian`] is the one the fast route uses).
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
    let (fs, gs) = crate::invariant_route::hamiltonian::series::<Rat>(n as usize);
    let ff = substitute(&fs, &rho, n);
    let kinetic = cut(sigma - cut(&ff * &lambda).scale(&Rat::from(2))
        + cut(cut(&ff * &ff) * rho.clone())
        - &tau * &tau);
    // f1 f2 rho / (2 F^2) = (F^2 - 1)(w1 + w2 + v4) at G = 1
    let pot = (&f * &f - MPoly::one(&v)) * (x(W1) + x(W2) + x(V4));
    let grav = substitute(&gs, &rho, n) * x(M);
    reduce(&(kinetic.scale(&r("1/2")) - pot + grav))
}

/// The variables of the even representation of [`scaled_hamiltonian`]: w1, w2, v4, F, m.
pub fn even_vars() -> Arc<Vars> {
    Vars::new(&["w1", "w2", "v4", "F", "m"]).expect("valid names")
}

/// Indices of F and m in [`even_vars`].
const EF: usize = 3;
const EM: usize = 4;

/// [`scaled_hamiltonian`] in the even representation of [`crate::invariant_route::reversible`], built
/// directly: with `s = w1 + w2 + v4` and `rho = 8 F^2 s`,
/// `H/F = (w1 + w2 - v4) - lambda f(rho) + rho f(rho)^2 / 2 - 8 F^2 (4 w1 w2 - v4^2)
/// - (F^2 - 1) s + m g(rho)`, `lambda = 4F (w2 - w1)`, f and g the series of
/// [`crate::invariant_route::hamiltonian`].
pub fn even_hamiltonian(n: u32) -> MPoly<Rat> {
    let v = even_vars();
    let x = |i| MPoly::<Rat>::var(&v, i);
    let (fs, gs) = crate::invariant_route::hamiltonian::series::<Rat>(n as usize);
    let f2t = fs.mul(&fs).mul(&Series::var(n as usize + 1));
    let g = gs.coeffs();
    let (w1, w2, v4, f, m) = (
        x(W1),
        x(W2),
        x(crate::invariant_route::reversible::V4),
        x(EF),
        x(EM),
    );
    let s = &w1 + &w2 + v4.clone();
    let lambda = (&w2 - &w1).mul(&f).scale(&Rat::from(4));
    let f2 = &f * &f;
    let mut h = (&w1 + &w2 - v4.clone())
        - (&w1 * &w2)
            .scale(&Rat::from(4))
            .sub(&(&v4 * &v4))
            .mul(&f2)
            .scale(&Rat::from(8))
        - (&f2 - &MPoly::one(&v)) * s.clone();
    // rho^k = 8^k F^(2k) s^k
    let mut rho_k = MPoly::one(&v);
    let rho = s.mul(&f2).scale(&Rat::from(8));
    let half = r("1/2");
    for (k, gk) in g.iter().enumerate() {
        let mut c = MPoly::zero(&v);
        if k < n as usize {
            c = c - lambda.scale(&fs.coeffs()[k]);
        }
        c = c + MPoly::constant(&v, f2t.coeffs()[k].mul(&half)) + m.scale(gk);
        h = h + &c * &rho_k;
        rho_k = &rho_k * &rho;
    }
    h.truncate_weighted(&[1, 1, 1, 0, 0], n as u64)
}

/// The symbolic normal form through H_{2N}, by the consolidated route (without generating
/// functions: converting them to [`Param`] costs far more than the normal form itself; see
/// [`symbolic_fast_with_generators`]).
pub fn symbolic_fast(n: u32) -> Result<NormalForm<Param>, Error> {
    symbolic_fast_with(n, false, &mut |_, _| {})
}

/// [`symbolic_fast`] with the generating functions of every step, in (w1, w2, v3, v4).
pub fn symbolic_fast_with_generators(n: u32) -> Result<NormalForm<Param>, Error> {
    symbolic_fast_with(n, true, &mut |_, _| {})
}

/// The consolidated route with `on_step(k, n)` called as each order k = 1..=N of the Lie
/// series is complete (k = 1 when order 2 starts), so that a caller can show progress of a
/// run that takes minutes. Once per order, never per term: the hot loop is not touched.
pub fn symbolic_fast_with(
    n: u32,
    with_generators: bool,
    on_step: &mut dyn FnMut(u32, u32),
) -> Result<NormalForm<Param>, Error> {
    if !(2..=MAX_ORDER).contains(&n) {
        return Err(Error::Parse(format!(
            "order {n} is out of range 2..={MAX_ORDER}"
        )));
    }
    let h = even_hamiltonian(n);
    let w = [1, 1, 1, 0, 0];
    let parts: Vec<MPoly<Rat>> = (0..=n).map(|d| h.weighted_part(&w, d as u64)).collect();
    // (omega1 - omega2)/F = 4 G^2 = 4
    let parts: Vec<CdPoly> = parts.iter().map(CdPoly::from_rat).collect();
    // reversible::normalize divides by omega twice per order k = 2..=N, first for the
    // generating function, before any other work of order k: the (2j)-th division starts
    // order j + 2, so order j + 1 is complete (the test below pins this)
    let divisions = std::cell::Cell::new(0u32);
    let on_step = std::cell::RefCell::new(on_step);
    let (h, g) = crate::invariant_route::reversible::normalize_threads(
        &parts,
        |p| {
            let c = divisions.get();
            divisions.set(c + 1);
            if c.is_multiple_of(2) {
                (on_step.borrow_mut())(1 + c / 2, n);
            }
            p.scale_frac(1, 4)
        },
        threads(),
    );
    (on_step.borrow_mut())(n, n);
    let p = Params::symbolic();
    Ok(NormalForm {
        order: n,
        omega: vec![p.omega1(), p.omega2().neg()],
        actions: w_vars(),
        h: to_param(&h)?,
        generators: if with_generators {
            Generators::Invariants(generators_to_param(&g)?)
        } else {
            Generators::None
        },
    })
}

/// The threads of the consolidated route's brackets: rayon's pool (`RAYON_NUM_THREADS=1` is
/// serial), at most 2 (a Lie step has few brackets, of uneven size). The result is the same
/// on any number of threads.
pub fn threads() -> usize {
    rayon::current_num_threads().min(2)
}

/// The generating functions `G_k = v3 g_k` of the consolidated route as polynomials in
/// (w1, w2, v3, v4) with [`Param`] coefficients. Time scaling leaves generating functions
/// unchanged (those of `c H` are those of `H`), and `G_k` scales as `s^(2k-2)` when (f1, f2,
/// mu) scales by s; so the term `c w^a v3^b v4^e F^i m^j` (at G = 1, m = mu/F) is
/// `c F^(i-j) G^(2k-2-i) mu^j w^a v3^b v4^e`.
fn generators_to_param(g: &[CdPoly]) -> Result<Vec<MPoly<Param>>, Error> {
    let odd: Vec<CdPoly> = g
        .iter()
        .map(|gk| {
            CdPoly::from_rat(&crate::invariant_route::reversible::odd_to_invariants(
                &gk.to_rat(),
                &vars(),
            ))
        })
        .collect();
    to_param_with(
        &odd,
        &[W1, W2, V3, V4],
        F,
        M,
        |k, i, j| (i - j, 2 * k - 2 - i),
        &crate::invariant_route::invariants::vars(),
    )
}

/// `(exponent of F, exponent of m, coefficient)` of one term at G = 1.
type Term<'a> = (i64, i64, &'a Int);

/// The normal form parts at G = 1 (polynomials in w1, w2, F, m of the even representation)
/// as [`Param`] polynomials in (w1, w2): the term `c w^a F^i m^j` of part d is
/// `c F^(1+i-j) G^(2d-i) mu^j` in H. Each coefficient's numerator is assembled over Z, over
/// the smallest powers of F and G that clear it, and divided by the part's common
/// denominator once, so it is canonical as constructed (no cancellation is attempted beyond
/// the one check [`Param::div_factor`] makes).
pub fn to_param(h: &[CdPoly]) -> Result<Vec<MPoly<Param>>, Error> {
    to_param_with(
        h,
        &[W1, W2],
        EF,
        EM,
        |d, i, j| (1 + i - j, 2 * d - i),
        &w_vars(),
    )
}

/// [`to_param`] for any polynomials at G = 1: the exponents at `key` make the monomial in
/// `out_vars`, those at `f` and `m` the powers of F and m, and `exps(d, i, j)` gives the
/// powers of F and G of a term `F^i m^j` of entry d.
fn to_param_with(
    h: &[CdPoly],
    key: &[usize],
    f: usize,
    m: usize,
    exps: impl Fn(i64, i64, i64) -> (i64, i64),
    out_vars: &Arc<Vars>,
) -> Result<Vec<MPoly<Param>>, Error> {
    let space = crate::invariant_route::scalar::paper_space();
    let pv = space.vars().clone();
    let x = |i| MPoly::<Int>::var(&pv, i);
    let (ff, gg) = (x(0) + x(1), x(0) - x(1));
    let mut fpow = vec![MPoly::one(&pv)];
    let mut gpow = vec![MPoly::one(&pv)];
    let mut fg: std::collections::HashMap<(usize, usize), MPoly<Int>> = Default::default();
    let mut out = Vec::new();
    for (d, part) in h.iter().enumerate() {
        let den = part.denom();
        // monomial -> [(i, j, c)]
        let mut by_w: BTreeMap<Vec<u32>, Vec<Term<'_>>> = BTreeMap::new();
        for (e, c) in part.numer().terms() {
            by_w.entry(key.iter().map(|&k| e[k]).collect())
                .or_default()
                .push((e[f] as i64, e[m] as i64, c));
        }
        let mut terms = Vec::new();
        for (mono, cs) in by_w {
            let ef = |&(i, j, _): &(i64, i64, &Int)| exps(d as i64, i, j).0;
            let eg = |&(i, j, _): &(i64, i64, &Int)| exps(d as i64, i, j).1;
            let fs = cs.iter().map(ef).min().expect("a term").min(0);
            let gs = cs.iter().map(eg).min().expect("a term").min(0);
            // clear negative exponents only: multiply through by F^-fs G^-gs
            let mut num_terms: Vec<(u64, Int)> = Vec::new();
            for t in &cs {
                let (a, b) = ((ef(t) - fs) as usize, (eg(t) - gs) as usize);
                while fpow.len() <= a {
                    let next = fpow.last().expect("one").mul(&ff);
                    fpow.push(next);
                }
                while gpow.len() <= b {
                    let next = gpow.last().expect("one").mul(&gg);
                    gpow.push(next);
                }
                let p = fg.entry((a, b)).or_insert_with(|| &fpow[a] * &gpow[b]);
                let mono = pv.layout().var_pow(2, t.1 as u32)?;
                num_terms.extend(
                    p.raw()
                        .0
                        .iter()
                        .map(|&m| m + mono)
                        .zip(p.raw().1.iter().map(|k| k.mul(t.2))),
                );
            }
            let num = MPoly::from_packed(&pv, num_terms).map_coeffs(|c| {
                if den.is_one() {
                    Rat::from_int(c.clone())
                } else {
                    Rat::new(c.clone(), den.clone()).expect("positive denominator")
                }
            });
            // some term has no F (no G) left when fs < 0 (gs < 0): F, G, mu are independent,
            // so the numerator is not divisible by the factor and nothing cancels (Param has
            // no constructor that skips the check: div_factor makes one failing trial
            // division per factor it divides by)
            let mut c = Param::from_poly(&space, num);
            if fs < 0 {
                c = c.div_factor(0, (-fs) as u32);
            }
            if gs < 0 {
                c = c.div_factor(1, (-gs) as u32);
            }
            terms.push((mono, c));
        }
        out.push(MPoly::from_terms(out_vars, terms)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The route with the step callback is the route: the same H, and each order reported
    /// once, in order (a change in how often `normalize` divides would show here).
    #[test]
    fn the_step_callback_reports_each_order_once_and_changes_nothing() {
        let mut seen = Vec::new();
        let a = symbolic_fast_with(5, false, &mut |k, of| seen.push((k, of))).unwrap();
        let b = symbolic_fast(5).unwrap();
        assert_eq!(a.h, b.h);
        assert_eq!(a.omega, b.omega);
        assert_eq!(seen, vec![(1, 5), (2, 5), (3, 5), (4, 5), (5, 5)]);
        let mut none = Vec::new();
        assert!(symbolic_fast_with(1, false, &mut |k, of| none.push((k, of))).is_err());
        assert!(none.is_empty());
    }
}

#[cfg(test)]
mod thread_tests {
    use super::*;

    /// The brackets of a Lie step on one or two threads give the same numerators and
    /// denominators, generating functions included.
    #[test]
    fn one_and_two_threads_give_the_same_normal_form() {
        let n = 9;
        let h = even_hamiltonian(n);
        let parts: Vec<CdPoly> = (0..=n)
            .map(|d| CdPoly::from_rat(&h.weighted_part(&[1, 1, 1, 0, 0], d as u64)))
            .collect();
        let run = |t| {
            crate::invariant_route::reversible::normalize_threads(&parts, |p| p.scale_frac(1, 4), t)
        };
        let ((h1, g1), (h2, g2)) = (run(1), run(2));
        for (x, y) in h1.iter().zip(&h2).chain(g1.iter().zip(&g2)) {
            assert_eq!(x.numer(), y.numer());
            assert_eq!(x.denom(), y.denom());
        }
        assert!(!h1[n as usize].is_zero());
    }
}
