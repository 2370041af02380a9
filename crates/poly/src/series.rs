//! Truncated power series in one variable: `c_0 + c_1 t + ... + c_{n-1} t^{n-1} + O(t^n)`.
//!
//! Enough to Taylor-expand Hamiltonians such as eq. (HamToBeNormaled) exactly: square roots
//! and inverses of series with a unit constant term, products, composition, and substitution
//! of a polynomial for the series variable.

use crate::mpoly::MPoly;
use crate::ring::{Field, Ring};
use crate::Error;

/// A power series known modulo `t^order`.
///
/// ```
/// use kamnf_poly::{Rat, Series};
/// // 1/(1 + sqrt(1 - t)) = 1/2 + t/8 + t^2/16 + 5 t^3/128 + O(t^4)
/// let t = Series::<Rat>::var(4);
/// let s = Series::one(4).sub(&t).sqrt().unwrap();
/// let f = Series::one(4).add(&s).inv().unwrap();
/// let want: Vec<Rat> = ["1/2", "1/8", "1/16", "5/128"].iter().map(|x| x.parse().unwrap()).collect();
/// assert_eq!(f.coeffs(), &want[..]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Series<R> {
    c: Vec<R>,
}

impl<R: Ring> Series<R> {
    /// From coefficients `c_0..c_{n-1}`; the order is `c.len()`.
    pub fn new(c: Vec<R>) -> Self {
        Series { c }
    }
    pub fn zero(order: usize) -> Self {
        Series {
            c: vec![R::zero(); order],
        }
    }
    pub fn one(order: usize) -> Self {
        let mut c = vec![R::zero(); order];
        if order > 0 {
            c[0] = R::one();
        }
        Series { c }
    }
    /// The series variable `t`.
    pub fn var(order: usize) -> Self {
        let mut c = vec![R::zero(); order];
        if order > 1 {
            c[1] = R::one();
        }
        Series { c }
    }
    /// Number of known coefficients.
    pub fn order(&self) -> usize {
        self.c.len()
    }
    pub fn coeffs(&self) -> &[R] {
        &self.c
    }
    fn zip(&self, o: &Self, f: impl Fn(&R, &R) -> R) -> Self {
        let n = self.order().min(o.order());
        Series {
            c: (0..n).map(|k| f(&self.c[k], &o.c[k])).collect(),
        }
    }
    pub fn add(&self, o: &Self) -> Self {
        self.zip(o, |a, b| a.add(b))
    }
    pub fn sub(&self, o: &Self) -> Self {
        self.zip(o, |a, b| a.sub(b))
    }
    pub fn neg(&self) -> Self {
        Series {
            c: self.c.iter().map(|a| a.neg()).collect(),
        }
    }
    pub fn scale(&self, k: &R) -> Self {
        Series {
            c: self.c.iter().map(|a| a.mul(k)).collect(),
        }
    }
    /// Truncated product; the order is the smaller of the two.
    pub fn mul(&self, o: &Self) -> Self {
        let n = self.order().min(o.order());
        let mut c = vec![R::zero(); n];
        for (i, a) in self.c.iter().take(n).enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in o.c.iter().take(n - i).enumerate() {
                c[i + j].add_mul_assign(a, b);
            }
        }
        Series { c }
    }
    /// `self^e` by repeated squaring.
    pub fn pow(&self, e: u32) -> Self {
        crate::ring::pow_by_squaring(self, e, Series::one(self.order()), |a, b| a.mul(b))
    }
    /// `self(inner(t))`, for `inner` without constant term (else the result is not a
    /// truncated series); Horner's rule.
    pub fn compose(&self, inner: &Self) -> Result<Self, Error> {
        if inner.c.first().is_some_and(|c| !c.is_zero()) {
            return Err(Error::Parse(
                "compose: the inner series must have no constant term".into(),
            ));
        }
        let n = self.order().min(inner.order());
        let mut acc = Series::zero(n);
        for a in self.c.iter().take(n).rev() {
            acc = acc.mul(inner);
            acc.c[0].add_assign(a);
        }
        Ok(acc)
    }
    /// Substitutes a polynomial `p` without constant term for `t`, keeping the terms of total
    /// degree at most `max_degree`: `sum_k c_k p^k`, by Horner's rule with truncation.
    pub fn substitute(&self, p: &MPoly<R>, max_degree: u32) -> Result<MPoly<R>, Error> {
        if !p.constant_term().is_zero() {
            return Err(Error::Parse(
                "substitute: the polynomial must have no constant term".into(),
            ));
        }
        let vars = p.vars().clone();
        let mut acc = MPoly::zero(&vars);
        for a in self.c.iter().rev() {
            acc = acc
                .mul(p)
                .truncate(max_degree)
                .add(&MPoly::constant(&vars, a.clone()));
        }
        Ok(acc)
    }
}

impl<R: Field> Series<R> {
    /// `1/self`, for a series with an invertible constant term.
    pub fn inv(&self) -> Result<Self, Error> {
        let n = self.order();
        if n == 0 {
            return Ok(self.clone());
        }
        let c0 = self.c[0]
            .inv()
            .ok_or_else(|| Error::DivisionByZero("series with zero constant term".into()))?;
        let mut g: Vec<R> = vec![c0.clone()];
        for k in 1..n {
            let mut s = R::zero();
            for j in 1..=k {
                s.add_mul_assign(&self.c[j], &g[k - j]);
            }
            g.push(s.neg().mul(&c0));
        }
        Ok(Series { c: g })
    }
    /// `sqrt(self)` for a series with constant term 1 (the branch with constant term 1):
    /// from `g^2 = self`, `2 g_k = c_k - sum_{0<j<k} g_j g_{k-j}`.
    pub fn sqrt(&self) -> Result<Self, Error> {
        let n = self.order();
        if n == 0 {
            return Ok(self.clone());
        }
        if !self.c[0].is_one() {
            return Err(Error::Parse(
                "sqrt: the series must have constant term 1".into(),
            ));
        }
        let half = R::from_i64(2)
            .inv()
            .ok_or_else(|| Error::DivisionByZero("2 in this field".into()))?;
        let mut g: Vec<R> = vec![R::one()];
        for k in 1..n {
            let mut s = self.c[k].clone();
            for j in 1..k {
                s.sub_assign(&g[j].mul(&g[k - j]));
            }
            g.push(s.mul(&half));
        }
        Ok(Series { c: g })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Rat, Vars};

    fn r(s: &str) -> Rat {
        s.parse().unwrap()
    }

    #[test]
    fn sqrt_squares_back_and_matches_the_binomial_series() {
        let t = Series::<Rat>::var(12);
        let s = Series::one(12).sub(&t).sqrt().unwrap();
        assert_eq!(s.mul(&s), Series::one(12).sub(&t));
        // binom(1/2, k) (-1)^k, naive formula
        let mut b = Rat::one();
        for k in 0..12 {
            assert_eq!(s.coeffs()[k], b);
            b = b
                .mul(&r("1/2").sub(&Rat::from(k as i64)))
                .mul(&Rat::from(-1))
                .mul(&Rat::from(k as i64 + 1).inv().unwrap());
        }
    }

    #[test]
    fn inverse_of_one_plus_y_is_geometric() {
        let y = Series::<Rat>::var(9);
        let g = Series::one(9).add(&y).inv().unwrap();
        for (k, c) in g.coeffs().iter().enumerate() {
            assert_eq!(*c, Rat::from(if k % 2 == 0 { 1 } else { -1 }));
        }
        assert!(Series::<Rat>::var(3).inv().is_err());
    }

    #[test]
    fn composition_agrees_with_direct_expansion() {
        // (1/(1+y)) o (t + t^2) against 1/(1 + t + t^2) computed directly
        let t = Series::<Rat>::var(10);
        let inner = t.add(&t.mul(&t));
        let lhs = Series::one(10)
            .add(&Series::var(10))
            .inv()
            .unwrap()
            .compose(&inner)
            .unwrap();
        let rhs = Series::one(10).add(&inner).inv().unwrap();
        assert_eq!(lhs, rhs);
        assert!(lhs.compose(&Series::one(10)).is_err());
    }

    #[test]
    fn substitution_of_a_polynomial() {
        let v = Vars::new(&["q1", "q2"]).unwrap();
        let q1 = MPoly::<Rat>::var(&v, 0);
        let q2 = MPoly::<Rat>::var(&v, 1);
        let rho = &q1 * &q1 + &q2 * &q2;
        let s = Series::one(4).sub(&Series::var(4)).sqrt().unwrap(); // sqrt(1 - t)
        let p = s.substitute(&rho, 4).unwrap();
        // sqrt(1 - rho) = 1 - rho/2 - rho^2/8 + O(|q|^6)
        let want = MPoly::one(&v) - rho.scale(&r("1/2")) - rho.pow(2).scale(&r("1/8"));
        assert_eq!(p, want);
        assert!(s.substitute(&(&rho + &MPoly::one(&v)), 4).is_err());
    }
}
