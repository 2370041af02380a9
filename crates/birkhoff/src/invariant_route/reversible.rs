//! Lie-series normalisation of Hamiltonians even in v3: half the data, two products a bracket.
//!
//! eq. (HamToBeNormaled) contains `tau = q.u` only squared, and `tau` becomes `-4FG v3` in the
//! invariants, so H is even in v3. The map `v3 -> -v3` reverses the bracket of eq. (33) (every
//! bracket in [`crate::invariant_route::invariants`] changes sign), so it is a reversor: the generating
//! functions are odd and every transformed Hamiltonian is even in v3. Eliminating `v3^2` by the
//! relation (`v3^2 = 4 w1 w2 - v4^2`, instead of eliminating `v4^2`),
//! - a Hamiltonian part is a polynomial `T(w1, w2, v4)` (no v3 at all), and
//! - a generating function is `G = v3 g(w1, w2, v4)`.
//!
//! With `R = 4 w1 w2 - v4^2`, `S = d/dw1 + d/dw2` and `T_4 = dT/dv4`, eq. (33) gives
//! `{G, T} = alpha S_T - beta T_4`, `alpha = R g_4 - v4 g = L G`, `beta = R S_g + 2 (w1 + w2) g`.
//! `alpha` and `beta` depend on G alone and are formed once per step, so a bracket is two
//! products of polynomials in three invariants, where [`crate::invariant_route::invariants::bracket`] forms six
//! products in four and then reduces. `alpha` is even free: it is `(N_k - H_k)/Omega`.
//!
//! The homological equation becomes, with `g = sum_c g_c(w1, w2) v4^c` and
//! `R_k = sum_c r_c v4^c`, `L(v3 g) = sum_c (4 w1 w2 (c+1) g_{c+1} - c g_{c-1}) v4^c`: solved from
//! the top down, `g_{c-1} = (4 (c+1) w1 w2 g_{c+1} - r_c)/c`, leaving `N = r_0 - 4 w1 w2 g_1`.
//!
//! Polynomials here have the variables (w1, w2, v4, parameters...): [`W1`], [`W2`], [`V4`].

use crate::invariant_route::scalar::Scalar;
use kamnf_poly::{CdPoly, MPoly, Rat, Ring, Vars};
use std::sync::Arc;

/// Indices of the invariants in the even representation.
pub const W1: usize = 0;
pub const W2: usize = 1;
pub const V4: usize = 2;

/// The variables of the even representation of polynomials in `v` (w1, w2, v3, v4, ...):
/// the same names without v3.
pub fn even_vars(v: &Vars) -> Arc<Vars> {
    let names: Vec<&String> = v
        .names()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != crate::invariant_route::invariants::V3)
        .map(|(_, n)| n)
        .collect();
    Vars::new(&names).expect("a subset of valid names")
}

/// `(4 w1 w2 - v4^2)^k` for k = 0..=m, in the variables `v`.
fn relation_powers<R: Ring>(v: &Arc<Vars>, m: usize) -> Vec<MPoly<R>> {
    let x = |i| MPoly::<R>::var(v, i);
    let base = (x(W1) * x(W2)).scale(&R::from_i64(4)) - x(V4) * x(V4);
    let mut pows = vec![MPoly::one(v)];
    for k in 1..=m {
        let next = &pows[k - 1] * &base;
        pows.push(next);
    }
    pows
}

/// A polynomial in the invariants (w1, w2, v3, v4, ...) that is even in v3, in the even
/// representation; `None` when some power of v3 is odd.
pub fn to_even<R: Ring>(h: &MPoly<R>) -> Option<MPoly<R>> {
    use crate::invariant_route::invariants::V3;
    let ev = even_vars(h.vars());
    let maxm = h.degree_in(V3).unwrap_or(0) as usize / 2;
    let pows = relation_powers::<R>(&ev, maxm);
    let l = ev.layout();
    let mut by_power: Vec<Vec<(u64, R)>> = vec![Vec::new(); maxm + 1];
    for (e, c) in h.terms() {
        if e[V3] % 2 == 1 {
            return None;
        }
        let mut rest = e.clone();
        rest.remove(V3);
        by_power[e[V3] as usize / 2].push((l.pack(&rest).expect("same exponents"), c.clone()));
    }
    let mut out = MPoly::zero(&ev);
    for (k, terms) in by_power.into_iter().enumerate() {
        if !terms.is_empty() {
            out = out + &pows[k] * &MPoly::from_packed(&ev, terms);
        }
    }
    Some(out)
}

/// `v3 g` for `g` in the even representation, as a polynomial in the invariants `v`
/// (w1, w2, v3, v4, ...) reduced as in [`crate::invariant_route::invariants::reduce`] (v4 to at most the first
/// power).
pub fn odd_to_invariants<R: Ring>(g: &MPoly<R>, v: &Arc<Vars>) -> MPoly<R> {
    use crate::invariant_route::invariants::V3;
    let mut terms = Vec::with_capacity(g.len());
    for (mut e, c) in g.terms() {
        e.insert(V3, 1);
        terms.push((e, c.clone()));
    }
    crate::invariant_route::invariants::reduce(
        &MPoly::from_terms(v, terms).expect("same ring plus v3"),
    )
}

/// What the normalisation needs of a polynomial in the even representation; implemented by
/// [`MPoly`] over any [`Scalar`] and by [`CdPoly`] (integer numerator over a
/// common denominator).
pub trait EvenPoly: Clone + Send + Sync {
    fn zero_like(&self) -> Self;
    fn is_zero(&self) -> bool;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    /// `self * p / q` for integers `p`, `q != 0`.
    fn scale_frac(&self, p: i64, q: i64) -> Self;
    fn derivative(&self, var: usize) -> Self;
    /// `self * c * x^m` for a packed monomial `m`.
    fn mul_term(&self, m: u64, c: i64) -> Self;
    /// The coefficients of `v4^c`, c = 0..=deg, each without v4.
    fn split_v4(&self) -> Vec<Self>;
    /// `sum_c parts[c] v4^c`.
    fn join_v4(parts: &[Self]) -> Self;
    /// The packed monomial of an exponent vector.
    fn mono(&self, e: &[(usize, u32)]) -> u64;
}

impl<S: Scalar> EvenPoly for MPoly<S> {
    fn zero_like(&self) -> Self {
        MPoly::zero(self.vars())
    }
    fn is_zero(&self) -> bool {
        MPoly::is_zero(self)
    }
    fn add(&self, o: &Self) -> Self {
        MPoly::add(self, o)
    }
    fn sub(&self, o: &Self) -> Self {
        MPoly::sub(self, o)
    }
    fn mul(&self, o: &Self) -> Self {
        MPoly::mul(self, o)
    }
    fn scale_frac(&self, p: i64, q: i64) -> Self {
        self.scale(&S::from_rat(Rat::new(p.into(), q.into()).expect("q != 0")))
    }
    fn derivative(&self, var: usize) -> Self {
        MPoly::derivative(self, var)
    }
    fn mul_term(&self, m: u64, c: i64) -> Self {
        MPoly::mul_term(self, m, &S::from_i64(c))
    }
    fn split_v4(&self) -> Vec<Self> {
        split_v4(self)
    }
    fn join_v4(parts: &[Self]) -> Self {
        join_v4(parts)
    }
    fn mono(&self, e: &[(usize, u32)]) -> u64 {
        mono(self, e)
    }
}

/// The coefficients of `v4^c` of `p`, c = 0..=deg, each without v4.
pub fn split_v4<R: Ring>(p: &MPoly<R>) -> Vec<MPoly<R>> {
    let v = p.vars().clone();
    let l = v.layout();
    let top = p.degree_in(V4).unwrap_or(0) as usize;
    let one4 = l.var_pow(V4, 1).expect("exponent 1 fits");
    let mut rc: Vec<Vec<(u64, R)>> = vec![Vec::new(); top + 1];
    for (&m, c) in p.raw().0.iter().zip(p.raw().1) {
        let e = l.exp(m, V4);
        rc[e as usize].push((m - one4 * e as u64, c.clone()));
    }
    rc.into_iter().map(|t| MPoly::from_packed(&v, t)).collect()
}

/// `sum_c parts[c] v4^c`.
pub fn join_v4<R: Ring>(parts: &[MPoly<R>]) -> MPoly<R> {
    let v = parts[0].vars().clone();
    let one4 = v.layout().var_pow(V4, 1).expect("exponent 1 fits");
    let mut terms = Vec::new();
    for (c, gc) in parts.iter().enumerate() {
        let shift = one4 * c as u64;
        for (&m, x) in gc.raw().0.iter().zip(gc.raw().1) {
            terms.push((m + shift, x.clone()));
        }
    }
    MPoly::from_packed(&v, terms)
}

/// The packed monomial `prod x_i^k` in the variables of `p`.
pub fn mono<R: Ring>(p: &MPoly<R>, e: &[(usize, u32)]) -> u64 {
    let l = p.layout();
    e.iter().map(|&(i, k)| l.var_pow(i, k).expect("fits")).sum()
}

/// Solves `L(v3 g) = r - N` for `r` in the even representation; returns `(g, N)` with `N` a
/// polynomial in w1, w2 (and parameters) alone.
pub fn solve<P: EvenPoly>(r: &P) -> (P, P) {
    let rc = r.split_v4();
    let top = rc.len() - 1;
    let w12 = r.mono(&[(W1, 1), (W2, 1)]);
    let mut g: Vec<P> = vec![r.zero_like(); top + 2];
    for c in (1..=top).rev() {
        let up = g[c + 1].mul_term(w12, 4 * (c as i64 + 1));
        g[c - 1] = up.sub(&rc[c]).scale_frac(1, c as i64);
    }
    let n = if top >= 1 {
        rc[0].sub(&g[1].mul_term(w12, 4))
    } else {
        rc[0].clone()
    };
    (P::join_v4(&g), n)
}

/// `S_T = dT/dw1 + dT/dw2`.
fn s_derivative<P: EvenPoly>(t: &P) -> P {
    t.derivative(W1).add(&t.derivative(W2))
}

/// `R p = (4 w1 w2 - v4^2) p`.
fn mul_relation<P: EvenPoly>(p: &P) -> P {
    p.mul_term(p.mono(&[(W1, 1), (W2, 1)]), 4)
        .sub(&p.mul_term(p.mono(&[(V4, 2)]), 1))
}

/// What a bracket with `G = v3 g` needs: `{G, T} = alpha S_T - beta T_4`.
pub struct Bracket<P> {
    pub alpha: P,
    pub beta: P,
}

impl<P: EvenPoly> Bracket<P> {
    /// From `g`; `alpha` is given when known (it is `L G`).
    pub fn new(g: &P, alpha: Option<P>) -> Self {
        let alpha = alpha.unwrap_or_else(|| {
            mul_relation(&g.derivative(V4)).sub(&g.mul_term(g.mono(&[(V4, 1)]), 1))
        });
        let two_w = g
            .mul_term(g.mono(&[(W1, 1)]), 2)
            .add(&g.mul_term(g.mono(&[(W2, 1)]), 2));
        let beta = mul_relation(&s_derivative(g)).add(&two_w);
        Bracket { alpha, beta }
    }
    /// `{G, T}`.
    pub fn apply(&self, t: &P) -> P {
        let t4 = t.derivative(V4);
        let a = self.alpha.mul(&s_derivative(t));
        if t4.is_zero() {
            a
        } else {
            a.sub(&self.beta.mul(&t4))
        }
    }
}

/// Normalises the homogeneous parts `parts[d]` (degree d in w1, w2, v4; `parts[1]` =
/// `omega1 w1 - omega2 w2`, `Omega = omega1 - omega2`) through degree
/// `n = parts.len() - 1`. Returns the normal form parts and the `g` of `G_k = v3 g_k`.
///
/// `div_omega` divides by `Omega` (a rational at a point, `num/den` after consolidation).
pub fn normalize<P: EvenPoly>(parts: &[P], div_omega: impl Fn(&P) -> P) -> (Vec<P>, Vec<P>) {
    normalize_threads(parts, div_omega, 1)
}

/// `f(x)` for every item, in the order of the items: serially when `threads <= 1`, else on
/// rayon's pool. Each result is computed by the same exact operations on whichever thread
/// takes it, so the output does not depend on the number of threads.
pub fn map_par<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    f: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    if threads <= 1 || items.len() <= 1 {
        return items.iter().map(f).collect();
    }
    use rayon::prelude::*;
    items.par_iter().map(f).collect()
}

/// [`normalize`] with the brackets of each Lie step (one per degree) on up to `threads`
/// threads; the result is the same on any number of threads.
pub fn normalize_threads<P: EvenPoly>(
    parts: &[P],
    div_omega: impl Fn(&P) -> P,
    threads: usize,
) -> (Vec<P>, Vec<P>) {
    let n = parts.len() - 1;
    let zero = parts[0].zero_like();
    let mut parts = parts.to_vec();
    let mut gens = vec![zero.clone(); n + 1];
    for k in 2..=n {
        // L(v3 gp) = H_k - N_k; {G, H_1} = Omega L G must be N_k - H_k
        let (gp, nk) = solve(&parts[k]);
        let g = div_omega(&gp).scale_frac(-1, 1);
        let dk = nk.sub(&parts[k]);
        let br = Bracket::new(&g, Some(div_omega(&dk)));
        let shift = k - 1;
        // j = 1: {G, H_1} = N_k - H_k is known; {G, H_d} for d >= 2
        let mut term: Vec<P> = vec![zero.clone(); n + 1];
        term[k] = dk;
        let ds: Vec<usize> = (2..=n - shift).collect();
        let first = map_par(&ds, threads, |&d| br.apply(&parts[d]));
        for (d, b) in ds.into_iter().zip(first) {
            term[d + shift] = term[d + shift].add(&b);
        }
        let mut acc = std::mem::take(&mut parts);
        for j in 1i64.. {
            if j > 1 {
                let mut next: Vec<P> = vec![zero.clone(); n + 1];
                let mut any = false;
                let ds: Vec<usize> = (k..=n)
                    .filter(|&d| d + shift <= n && !term[d].is_zero())
                    .collect();
                let done = map_par(&ds, threads, |&d| br.apply(&term[d]).scale_frac(1, j));
                for (d, b) in ds.into_iter().zip(done) {
                    any |= !b.is_zero();
                    next[d + shift] = b;
                }
                if !any {
                    break;
                }
                term = next;
            }
            for d in 0..=n {
                if !term[d].is_zero() {
                    acc[d] = acc[d].add(&term[d]);
                }
            }
        }
        acc[k] = nk;
        parts = acc;
        gens[k] = g;
    }
    (parts, gens)
}

/// The even route over Q in integer numerators over one denominator (see
/// [`kamnf_poly::cdpoly`]): sums are integer merges and products integer products.
impl EvenPoly for CdPoly {
    fn zero_like(&self) -> Self {
        CdPoly::zero(self.numer())
    }
    fn is_zero(&self) -> bool {
        CdPoly::is_zero(self)
    }
    fn add(&self, o: &Self) -> Self {
        CdPoly::add(self, o)
    }
    fn sub(&self, o: &Self) -> Self {
        CdPoly::sub(self, o)
    }
    fn mul(&self, o: &Self) -> Self {
        CdPoly::mul(self, o)
    }
    fn scale_frac(&self, p: i64, q: i64) -> Self {
        CdPoly::scale_frac(self, p, q)
    }
    fn derivative(&self, var: usize) -> Self {
        CdPoly::derivative(self, var)
    }
    fn mul_term(&self, m: u64, c: i64) -> Self {
        CdPoly::mul_term(self, m, c)
    }
    fn split_v4(&self) -> Vec<Self> {
        split_v4(self.numer())
            .into_iter()
            .map(|num| CdPoly::new(num, self.denom().clone()).expect("positive denominator"))
            .collect()
    }
    fn join_v4(parts: &[Self]) -> Self {
        let (nums, den) = CdPoly::over_common_denominator(parts);
        CdPoly::new(join_v4(&nums), den)
            .expect("positive denominator")
            .reduced()
    }
    fn mono(&self, e: &[(usize, u32)]) -> u64 {
        mono(self.numer(), e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::invariant_route::invariants::{self, bracket, reduce, vars};

    fn x(i: usize) -> MPoly<Rat> {
        MPoly::var(&vars(), i)
    }

    #[test]
    fn even_round_trip_and_bracket_agree_with_the_invariants() {
        use invariants::{V3, V4 as IV4, W1 as IW1, W2 as IW2};
        let v = vars();
        let ev = even_vars(&v);
        // an even T and an odd G = v3 g, both with every kind of term
        let t = reduce(
            &(x(V3).pow(4) * x(IW1) + x(IV4).pow(3) * x(IW2).scale(&Rat::from(3))
                - x(IW1).pow(2) * x(V3).pow(2) * x(IV4)
                + x(IW2).pow(4)),
        );
        let te = to_even(&t).unwrap();
        let e = |i| MPoly::<Rat>::var(&ev, i);
        let g = e(V4).pow(2) * e(W1) - e(W2).pow(2).scale(&Rat::from(5)) + e(V4) * e(W1) * e(W2);
        let gi = odd_to_invariants(&g, &v);
        let want = to_even(&bracket(&gi, &t)).unwrap();
        assert_eq!(Bracket::new(&g, None).apply(&te), want);
        assert!(to_even(&x(V3)).is_none());
        // the even form is the same function: back through v3^2 = 4 w1 w2 - v4^2
        let back = odd_to_invariants(&(te.clone() * e(V4)), &v);
        assert_eq!(back, reduce(&(x(V3) * x(IV4) * t.clone())));
    }

    #[test]
    fn lie_series_agrees_with_the_general_one_generators_included() {
        use crate::invariant_route::lie_series::{normalize, normalize_general};
        use crate::invariant_route::route::hamiltonian_invariants;
        use crate::invariant_route::scalar::Params;
        let r = |s: &str| s.parse::<Rat>().unwrap();
        for (f1, f2, mu, n) in [
            ("3", "1", "1/2", 6),
            ("7", "3", "11/5", 5),
            ("2", "1/3", "0", 4),
        ] {
            let p = Params::at(r(f1), r(f2), r(mu)).unwrap();
            let h = hamiltonian_invariants(&p, n).unwrap();
            assert!(to_even(&h).is_some(), "eq. (HamToBeNormaled) is even in v3");
            let (o1, o2) = (p.omega1(), p.omega2());
            let a = normalize(&h, n, &o1, &o2).unwrap();
            let b = normalize_general(&h, n, &o1, &o2).unwrap();
            assert_eq!(a.h, b.h, "at ({f1}, {f2}, {mu})");
            assert_eq!(a.g, b.g, "at ({f1}, {f2}, {mu})");
        }
        // symbolically, and through the integer representation of kamnf_poly::cdpoly
        let p = Params::symbolic();
        let h = hamiltonian_invariants(&p, 4).unwrap();
        let a = normalize(&h, 4, &p.omega1(), &p.omega2()).unwrap();
        let b = normalize_general(&h, 4, &p.omega1(), &p.omega2()).unwrap();
        assert_eq!(a.h, b.h);
        assert_eq!(a.g, b.g);
        let he = crate::invariant_route::consolidate::even_hamiltonian(7);
        let parts: Vec<MPoly<Rat>> = (0..=7)
            .map(|d| he.weighted_part(&[1, 1, 1, 0, 0], d))
            .collect();
        let zparts: Vec<CdPoly> = parts.iter().map(CdPoly::from_rat).collect();
        let (qa, qg) = super::normalize(&parts, |p| p.scale(&r("1/4")));
        let (za, zg) = super::normalize(&zparts, |p| p.scale_frac(1, 4));
        for (x, y) in qa.iter().zip(&za).chain(qg.iter().zip(&zg)) {
            assert_eq!(*x, y.to_rat());
        }
    }

    #[test]
    fn consolidated_hamiltonian_is_the_even_form_of_the_invariant_one() {
        let n = 6;
        let a = crate::invariant_route::consolidate::even_hamiltonian(n);
        let b = to_even(&crate::invariant_route::consolidate::scaled_hamiltonian(n)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn solution_satisfies_the_equation() {
        let ev = even_vars(&vars());
        let e = |i| MPoly::<Rat>::var(&ev, i);
        let r = e(V4).pow(5) + e(W1) * e(V4).pow(3).scale(&Rat::from(3))
            - e(W1).pow(2) * e(W2) * e(V4).pow(2)
            + e(W2).pow(5).scale(&Rat::from(7))
            + e(W1) * e(W2).pow(3) * e(V4);
        let (g, n) = solve(&r);
        let lg = Bracket::<MPoly<Rat>>::new(&g, None).alpha;
        assert_eq!(lg, &r - &n);
        assert_eq!(n.degree_in(V4).unwrap_or(0), 0);
        // the same N as the general solver in the v4-reduced representation
        let ri = reduce(&r.embed(&vars()).unwrap());
        let (_, n2) = crate::invariant_route::homological::solve(&ri, |q| q);
        assert_eq!(n.embed(&vars()).unwrap(), n2);
    }
}
