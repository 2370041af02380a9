//! Parametric coefficients: polynomials over Q in named parameters, divided by products of
//! powers of a few designated factors.
//!
//! A normal form with symbolic parameters only ever divides by a handful of known quantities
//! (for a normal form, combinations of the frequencies such as a1+a2 and a1-a2). Keeping those as the only allowed
//! denominators keeps every coefficient exact and canonical without multivariate gcd: after each
//! operation a designated factor is cancelled as long as it divides the numerator.

use crate::mpoly::{MPoly, Show, ShowParts, Style, Vars};
use crate::rat::Rat;
use crate::ring::{Field, Ring};
use crate::Error;
use num_traits::Signed;
use std::fmt;
use std::sync::Arc;

/// The parameters and the designated denominator factors.
#[derive(Debug, PartialEq)]
pub struct ParamSpace {
    vars: Arc<Vars>,
    factors: Vec<MPoly<Rat>>,
}

impl ParamSpace {
    /// Parameters with the given names and designated factors (polynomials in them, each of
    /// positive degree and primitive, so that a factored display is unique).
    pub fn new<S: AsRef<str>>(
        params: &[S],
        factors: Vec<MPoly<Rat>>,
    ) -> Result<Arc<ParamSpace>, Error> {
        let vars = Vars::new(params)?;
        let mut fs = Vec::new();
        for f in factors {
            let f = f.embed(&vars)?;
            if f.degree().unwrap_or(0) == 0 {
                return Err(Error::NotDesignated(format!(
                    "the constant {f} (a designated factor must have positive degree)"
                )));
            }
            fs.push(f.primitive().1);
        }
        Ok(Arc::new(ParamSpace { vars, factors: fs }))
    }
    pub fn vars(&self) -> &Arc<Vars> {
        &self.vars
    }
    pub fn factors(&self) -> &[MPoly<Rat>] {
        &self.factors
    }
    /// The parameter called `name`.
    pub fn param(self: &Arc<Self>, name: &str) -> Result<Param, Error> {
        Ok(Param::from_poly(self, MPoly::var_named(&self.vars, name)?))
    }
    /// Designated factor `k` as a coefficient.
    pub fn factor(self: &Arc<Self>, k: usize) -> Param {
        Param::from_poly(self, self.factors[k].clone())
    }
}

/// `num / prod_k factor_k^den[k]`, with no designated factor of positive `den[k]` dividing
/// `num`. A value without a space is a plain rational, usable with any space.
///
/// ```
/// use kamnf_poly::{MPoly, ParamSpace, Rat, Ring, Vars};
/// let v = Vars::new(&["a1", "a2", "nu"]).unwrap();
/// let (x, y) = (MPoly::<Rat>::var(&v, 0), MPoly::<Rat>::var(&v, 1));
/// let s = ParamSpace::new(&["a1", "a2", "nu"], vec![&x + &y, &x - &y]).unwrap();
/// let (a1, a2) = (s.param("a1").unwrap(), s.param("a2").unwrap());
/// let x = a1.mul(&a1).sub(&a2.mul(&a2)).div_factor(1, 2); // (a1^2-a2^2)/(a1-a2)^2
/// assert_eq!(x.to_string(), "(a1 + a2)/(a1 - a2)");
/// ```
#[derive(Clone, Debug)]
pub struct Param {
    space: Option<Arc<ParamSpace>>,
    num: MPoly<Rat>,
    den: Vec<u32>,
}

impl PartialEq for Param {
    fn eq(&self, other: &Self) -> bool {
        // canonical forms: compare numerators and denominators, padding absent exponents
        let n = self.den.len().max(other.den.len());
        (0..n).all(|k| self.den.get(k).unwrap_or(&0) == other.den.get(k).unwrap_or(&0))
            && self.num == other.num
    }
}

impl Param {
    /// A rational constant.
    pub fn from_rat(c: Rat) -> Param {
        Param {
            space: None,
            num: MPoly::constant(&Vars::none(), c),
            den: Vec::new(),
        }
    }
    /// A polynomial in the parameters, no denominator.
    pub fn from_poly(space: &Arc<ParamSpace>, p: MPoly<Rat>) -> Param {
        let p = p.add(&MPoly::zero(&space.vars));
        Param {
            space: Some(space.clone()),
            den: vec![0; space.factors.len()],
            num: p,
        }
    }
    pub fn space(&self) -> Option<&Arc<ParamSpace>> {
        self.space.as_ref()
    }
    /// The numerator polynomial.
    pub fn numer(&self) -> &MPoly<Rat> {
        &self.num
    }
    /// Exponents of the designated factors in the denominator.
    pub fn denom_exps(&self) -> &[u32] {
        &self.den
    }
    /// The rational value, if the coefficient is constant.
    pub fn as_rat(&self) -> Option<Rat> {
        if self.num.is_constant() && self.den.iter().all(|&e| e == 0) {
            Some(self.num.constant_term())
        } else {
            None
        }
    }

    fn join_space(&self, other: &Param) -> Option<Arc<ParamSpace>> {
        match (&self.space, &other.space) {
            (Some(a), Some(b)) => {
                assert!(
                    Arc::ptr_eq(a, b) || a == b,
                    "coefficients from different parameter spaces"
                );
                Some(a.clone())
            }
            (Some(a), None) | (None, Some(a)) => Some(a.clone()),
            (None, None) => None,
        }
    }
    fn lift(&self, space: &Arc<ParamSpace>) -> (MPoly<Rat>, Vec<u32>) {
        let mut den = self.den.clone();
        den.resize(space.factors.len(), 0);
        (self.num.add(&MPoly::zero(&space.vars)), den)
    }
    /// Cancels designated factors of the denominator that divide the numerator.
    fn reduce(space: Option<Arc<ParamSpace>>, mut num: MPoly<Rat>, mut den: Vec<u32>) -> Param {
        if let Some(s) = &space {
            if num.is_zero() {
                den.iter_mut().for_each(|e| *e = 0);
            }
            for (k, f) in s.factors.iter().enumerate() {
                while den[k] > 0 {
                    match num.div_exact(f) {
                        Some(q) => {
                            num = q;
                            den[k] -= 1;
                        }
                        None => break,
                    }
                }
            }
        }
        Param { space, num, den }
    }
    /// `self / factor_k^e`.
    pub fn div_factor(&self, k: usize, e: u32) -> Param {
        let space = self
            .space
            .clone()
            .expect("div_factor needs a parameter space");
        assert!(k < space.factors.len(), "no designated factor {k}");
        let (num, mut den) = self.lift(&space);
        den[k] += e;
        Param::reduce(Some(space), num, den)
    }
    /// `self / d`, allowed when `d` is a non-zero rational times a product of designated
    /// factors; otherwise [`Error::NotDesignated`].
    pub fn div(&self, d: &Param) -> Result<Param, Error> {
        let space = self.join_space(d);
        if d.is_zero() {
            return Err(Error::DivisionByZero("a zero coefficient".into()));
        }
        let Some(space) = space else {
            let q = self
                .num
                .constant_term()
                .div(&d.num.constant_term())
                .expect("non-zero");
            return Ok(Param::from_rat(q));
        };
        let (mut dn, dd) = d.lift(&space);
        let mut mult = vec![0u32; space.factors.len()];
        for (k, f) in space.factors.iter().enumerate() {
            while let Some(q) = dn.div_exact(f) {
                if dn.is_constant() {
                    break;
                }
                dn = q;
                mult[k] += 1;
            }
        }
        if !dn.is_constant() {
            return Err(Error::NotDesignated(d.show(Style::Text)));
        }
        let c = dn.constant_term().inv().expect("non-zero constant");
        let (num, mut den) = self.lift(&space);
        // self / (c * prod f^mult / prod f^dd) = self * prod f^dd / (c prod f^mult)
        let mut num = num.scale(&c);
        for (k, f) in space.factors.iter().enumerate() {
            num = num.mul(&f.pow(dd[k]));
            den[k] += mult[k];
        }
        Ok(Param::reduce(Some(space), num, den))
    }
    /// Exact value at a rational point (one value per parameter, in the space's order).
    pub fn eval(&self, point: &[Rat]) -> Result<Rat, Error> {
        let Some(space) = &self.space else {
            return Ok(self.num.constant_term());
        };
        let n = self.num.eval(point)?;
        let mut d = Rat::one();
        for (k, f) in space.factors.iter().enumerate() {
            if self.den[k] > 0 {
                let v = f.eval(point)?;
                if v.is_zero() {
                    return Err(Error::DivisionByZero(format!("{f} vanishes at this point")));
                }
                d = d.mul(&v.pow(self.den[k]));
            }
        }
        Ok(n.div(&d).expect("non-zero denominator"))
    }
    /// Value in floating point at a point given in `f64`.
    pub fn eval_f64(&self, point: &[f64]) -> Result<f64, Error> {
        let Some(space) = &self.space else {
            return Ok(crate::ToF64::to_f64(&self.num.constant_term()));
        };
        let mut v = self.num.eval_f64(point)?;
        for (k, f) in space.factors.iter().enumerate() {
            if self.den[k] > 0 {
                v /= f.eval_f64(point)?.powi(self.den[k] as i32);
            }
        }
        Ok(v)
    }

    /// The factored form `c * prod f_k^{a_k} * rest / prod f_k^{b_k}`: rational content `c`,
    /// designated factors pulled out of the numerator, `rest` primitive.
    /// The largest common factor of `coeffs` that is a rational times a product of powers of
    /// designated factors: `c = common * inner_c` for every `c`, the inner contents coprime
    /// integers, no designated factor left in every inner numerator, and no designated
    /// denominator in any. Negative when every coefficient's content is (so that a sum
    /// pulled out of it starts with a plus). One for no non-zero coefficients.
    pub fn common_factor(coeffs: &[Param]) -> Param {
        let Some(space) = coeffs.iter().find_map(|c| c.space().cloned()) else {
            return Param::one();
        };
        let fs: Vec<_> = coeffs
            .iter()
            .filter(|c| !c.is_zero())
            .map(|c| c.factored())
            .collect();
        if fs.is_empty() {
            return Param::one();
        }
        let mut content = fs[0].content.abs();
        for f in &fs[1..] {
            content = content.gcd(&f.content);
        }
        if fs.iter().all(|f| f.content.is_negative()) {
            content = content.neg();
        }
        let mut common = Param::from_rat(content);
        for j in 0..space.factors().len() {
            let up = fs
                .iter()
                .map(|f| f.up.get(j).copied().unwrap_or(0))
                .min()
                .unwrap_or(0);
            let down = fs
                .iter()
                .map(|f| f.down.get(j).copied().unwrap_or(0))
                .max()
                .unwrap_or(0);
            common = common.mul(&space.factor(j).pow(up)).div_factor(j, down);
        }
        common
    }
    pub fn factored(&self) -> Factored {
        let (c, mut rest) = self.num.primitive();
        let mut up = Vec::new();
        if let Some(s) = &self.space {
            for f in &s.factors {
                let mut a = 0;
                if let Some(r) = binomial_root(f) {
                    // a factor x_i + c x_j: every power at once, line by line
                    let (k, q) = div_binomial_power(&rest, r);
                    rest = q;
                    up.push(k);
                    continue;
                }
                while !rest.is_constant() {
                    match rest.div_exact(f) {
                        Some(q) => {
                            rest = q;
                            a += 1;
                        }
                        None => break,
                    }
                }
                up.push(a);
            }
        }
        let (c2, rest) = rest.primitive();
        Factored {
            content: c.mul(&c2),
            up,
            rest,
            down: self.den.clone(),
        }
    }
}

/// `(i, j, c)` when `f = x_i + c x_j` with `c = ±1` (as the paper's factors f1 ± f2 are).
fn binomial_root(f: &MPoly<Rat>) -> Option<(usize, usize, i64)> {
    let terms: Vec<(Vec<u32>, &Rat)> = f.terms().collect();
    let [(e0, c0), (e1, c1)] = terms.as_slice() else {
        return None;
    };
    let single = |e: &[u32]| {
        (e.iter().sum::<u32>() == 1).then(|| e.iter().position(|&k| k == 1).expect("one"))
    };
    let (i, j) = (single(e0)?, single(e1)?);
    let unit = |c: &Rat| (c.abs() == Rat::one()).then(|| if c.is_negative() { -1 } else { 1 });
    let (u0, u1) = (unit(c0)?, unit(c1)?);
    Some((i, j, u0 * u1))
}

/// The largest `k` with `(x_i + c x_j)^k | p` (0 for a constant `p`), and `p / (x_i + c x_j)^k`.
/// On each line of monomials with the same other exponents and the same `e_i + e_j = s`,
/// `p` is a binary form `sum_t P[t] x_i^t x_j^(s-t)`, and dividing by the factor is the
/// synthetic division `Q[t-1] = P[t] - c Q[t]` from the top, exact when it ends with
/// `P[0] = c Q[0]`; `k` is the least number of exact divisions over the lines.
fn div_binomial_power(p: &MPoly<Rat>, (i, j, c): (usize, usize, i64)) -> (u32, MPoly<Rat>) {
    use std::collections::BTreeMap;
    let mut lines: BTreeMap<(Vec<u32>, u32), Vec<Rat>> = BTreeMap::new();
    for (mut e, q) in p.terms() {
        let t = std::mem::take(&mut e[i]);
        let s = t + std::mem::take(&mut e[j]);
        let line = lines
            .entry((e, s))
            .or_insert_with(|| vec![Rat::zero(); s as usize + 1]);
        line[t as usize] = q.clone();
    }
    let once = |pl: &[Rat]| -> Option<Vec<Rat>> {
        let s = pl.len() - 1;
        if s == 0 {
            return None;
        }
        let mut ql = vec![Rat::zero(); s];
        ql[s - 1] = pl[s].clone();
        for t in (1..s).rev() {
            ql[t - 1] = if c > 0 {
                pl[t].sub(&ql[t])
            } else {
                pl[t].add(&ql[t])
            };
        }
        let last = if c > 0 { ql[0].clone() } else { ql[0].neg() };
        (pl[0] == last).then_some(ql)
    };
    let mut k = u32::MAX;
    // per line: its key and the quotients after 0, 1, ... exact divisions
    type Divided = ((Vec<u32>, u32), Vec<Vec<Rat>>);
    let mut quotients: Vec<Divided> = Vec::with_capacity(lines.len());
    for (key, line) in lines {
        let mut seq = vec![line];
        while (seq.len() as u32) <= k {
            match once(seq.last().expect("one")) {
                Some(q) => seq.push(q),
                None => break,
            }
        }
        k = k.min(seq.len() as u32 - 1);
        quotients.push((key, seq));
    }
    if k == 0 || quotients.is_empty() {
        return (0, p.clone());
    }
    let mut out: Vec<(Vec<u32>, Rat)> = Vec::with_capacity(p.len());
    for ((e, s), mut seq) in quotients {
        let ql = seq.swap_remove(k as usize);
        for (t, q) in ql.into_iter().enumerate() {
            if !q.is_zero() {
                let mut x = e.clone();
                x[i] = t as u32;
                x[j] = s - k - t as u32;
                out.push((x, q));
            }
        }
    }
    (
        k,
        MPoly::from_terms(p.vars(), out).expect("smaller exponents"),
    )
}

/// See [`Param::factored`].
pub struct Factored {
    pub content: Rat,
    pub up: Vec<u32>,
    pub rest: MPoly<Rat>,
    pub down: Vec<u32>,
}

fn power(base: &str, e: u32, style: Style) -> String {
    match (e, style) {
        (1, _) => format!("({base})"),
        (_, Style::Latex) => format!("({base})^{{{e}}}"),
        _ => format!("({base})^{e}"),
    }
}

impl Show for Param {
    fn show_parts(&self, style: Style) -> ShowParts {
        let Some(space) = &self.space else {
            return self.num.constant_term().show_parts(style);
        };
        if self.num.is_zero() {
            return ShowParts {
                negative: false,
                body: "0".into(),
                atom: true,
            };
        }
        let f = self.factored();
        let names = |k: usize| space.factors[k].show_as(style);
        let mut factors: Vec<String> = Vec::new();
        let (cn, cd) = (f.content.numer().abs(), f.content.denom());
        let mut dens: Vec<String> = Vec::new();
        if !cd.is_one() {
            dens.push(cd.to_string());
        }
        for (k, &e) in f.up.iter().enumerate() {
            if e > 0 {
                factors.push(power(&names(k), e, style));
            }
        }
        if !f.rest.is_constant() {
            factors.push(if f.rest.len() == 1 {
                f.rest.show_as(style)
            } else {
                format!("({})", f.rest.show_as(style))
            });
        }
        for (k, &e) in f.down.iter().enumerate() {
            if e > 0 {
                dens.push(power(&names(k), e, style));
            }
        }
        let sep = if style == Style::Latex { " " } else { "*" };
        if !cn.is_one() || factors.is_empty() {
            factors.insert(0, cn.to_string());
        }
        let top = factors.join(sep);
        let body = match (dens.is_empty(), style) {
            (true, _) => top,
            (false, Style::Latex) => format!("\\frac{{{top}}}{{{}}}", dens.join(" ")),
            (false, _) if dens.len() == 1 => format!("{top}/{}", dens[0]),
            (false, _) => format!("{top}/({})", dens.join("*")),
        };
        // A product with no denominator can stand as a factor; a quotient gets parentheses in
        // text so that `(a/b)*w1` is not misread.
        let atom = dens.is_empty() || style == Style::Latex;
        ShowParts {
            negative: f.content.is_negative(),
            body,
            atom,
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.show(Style::Text))
    }
}

impl Ring for Param {
    fn zero() -> Self {
        Param::from_rat(Rat::zero())
    }
    fn one() -> Self {
        Param::from_rat(Rat::one())
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn from_i64(n: i64) -> Self {
        Param::from_rat(Rat::from(n))
    }
    fn add(&self, rhs: &Self) -> Self {
        let Some(space) = self.join_space(rhs) else {
            return Param::from_rat(self.num.constant_term().add(&rhs.num.constant_term()));
        };
        let (a, da) = self.lift(&space);
        let (b, db) = rhs.lift(&space);
        if da == db {
            return Param::reduce(Some(space), a.add(&b), da);
        }
        let mut a = a;
        let mut b = b;
        let mut den = da.clone();
        for (k, f) in space.factors.iter().enumerate() {
            let m = da[k].max(db[k]);
            if da[k] < m {
                a = a.mul(&f.pow(m - da[k]));
            }
            if db[k] < m {
                b = b.mul(&f.pow(m - db[k]));
            }
            den[k] = m;
        }
        Param::reduce(Some(space), a.add(&b), den)
    }
    fn sub(&self, rhs: &Self) -> Self {
        self.add(&rhs.neg())
    }
    fn mul(&self, rhs: &Self) -> Self {
        let Some(space) = self.join_space(rhs) else {
            return Param::from_rat(self.num.constant_term().mul(&rhs.num.constant_term()));
        };
        let (a, da) = self.lift(&space);
        let (b, db) = rhs.lift(&space);
        let den: Vec<u32> = da.iter().zip(&db).map(|(x, y)| x + y).collect();
        let cancel = da.iter().zip(&db).any(|(x, y)| x + y > 0);
        let num = a.mul(&b);
        if cancel {
            Param::reduce(Some(space), num, den)
        } else {
            Param {
                space: Some(space),
                num,
                den,
            }
        }
    }
    fn neg(&self) -> Self {
        Param {
            space: self.space.clone(),
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    fn poly_mul(
        a: crate::mpoly::TermsRef<'_, Self>,
        b: crate::mpoly::TermsRef<'_, Self>,
        layout: &crate::mpoly::Layout,
    ) -> crate::mpoly::Terms<Self> {
        crate::mpoly::kernel::mul_param(a, b, layout)
    }
}

crate::ring_ops!(Param);

/// Parameters a1, a2, nu with designated factors a1 + a2 and a1 - a2: the shape of a
/// two-frequency normal form, for the tests of this crate.
#[cfg(test)]
pub(crate) fn test_space() -> Arc<ParamSpace> {
    let vars = Vars::new(&["a1", "a2", "nu"]).expect("valid names");
    let a1 = MPoly::<Rat>::var(&vars, 0);
    let a2 = MPoly::<Rat>::var(&vars, 1);
    ParamSpace::new(&["a1", "a2", "nu"], vec![&a1 + &a2, &a1 - &a2]).expect("valid factors")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s() -> Arc<ParamSpace> {
        test_space()
    }

    #[test]
    fn factors_cancel_after_operations() {
        let s = s();
        let (a1, a2) = (s.param("a1").unwrap(), s.param("a2").unwrap());
        let a = a1.clone().div_factor(0, 1); // a1/(a1+a2)
        let b = a2.clone().div_factor(0, 1); // a2/(a1+a2)
        assert_eq!(a.add(&b), Param::one());
        let c = a1.sub(&a2).div_factor(1, 3);
        assert_eq!(c.denom_exps(), &[0, 2]);
        assert_eq!(c.mul(&s.factor(1)).mul(&s.factor(1)), Param::one());
    }

    #[test]
    fn division_only_by_designated_products() {
        let s = s();
        let (a1, a2, nu) = (
            s.param("a1").unwrap(),
            s.param("a2").unwrap(),
            s.param("nu").unwrap(),
        );
        let d = a1.add(&a2).mul(&a1.sub(&a2)).mul(&Param::from_i64(-3));
        let q = nu.div(&d).unwrap();
        assert_eq!(q.mul(&d), nu);
        assert!(matches!(nu.div(&a1), Err(Error::NotDesignated(_))));
        assert!(matches!(
            nu.div(&Param::zero()),
            Err(Error::DivisionByZero(_))
        ));
    }

    #[test]
    fn evaluation_and_vanishing_denominators() {
        let s = s();
        let a1 = s.param("a1").unwrap();
        let x = a1.div_factor(1, 2);
        let v = x.eval(&[Rat::from(3), Rat::from(1), Rat::from(0)]).unwrap();
        assert_eq!(v, "3/4".parse().unwrap());
        assert!(matches!(
            x.eval(&[Rat::from(1), Rat::from(1), Rat::from(0)]),
            Err(Error::DivisionByZero(_))
        ));
        assert!((x.eval_f64(&[3.0, 1.0, 0.0]).unwrap() - 0.75).abs() < 1e-15);
    }

    #[test]
    fn common_factor_is_the_largest() {
        let s = s();
        let p = |t: &str| crate::parse::parse_param(&s, t).unwrap();
        let cs = [
            p("6*(a1 + a2)^3*nu/(a1 - a2)"),
            p("-9/2*(a1 + a2)^2*(a1 - a2)*a1"),
            Param::zero(),
            p("15*(a1 + a2)^4/(a1 - a2)^2"),
        ];
        let common = Param::common_factor(&cs);
        assert_eq!(common, p("3/2*(a1 + a2)^2/(a1 - a2)^2"));
        // naive check of maximality: every quotient has no designated denominator, the
        // integer contents of the quotients are coprime, and no factor divides them all
        let qs: Vec<Param> = cs.iter().map(|c| c.div(&common).unwrap()).collect();
        assert!(qs.iter().all(|q| q.denom_exps().iter().all(|&e| e == 0)));
        let g = qs
            .iter()
            .filter(|q| !q.is_zero())
            .fold(Rat::zero(), |g, q| g.gcd(&q.factored().content));
        assert_eq!(g, Rat::one());
        for j in 0..2 {
            assert!(qs.iter().any(|q| !q.is_zero() && q.factored().up[j] == 0));
        }
        // all negative: the sign is pulled out too
        let neg = [cs[0].neg(), cs[1].clone(), cs[3].neg()];
        assert_eq!(Param::common_factor(&neg), common.neg());
        assert_eq!(Param::common_factor(&[Param::zero()]), Param::one());
        assert_eq!(Param::common_factor(&[]), Param::one());
    }

    #[test]
    fn rational_gcd_against_the_definition() {
        let r = |t: &str| t.parse::<Rat>().unwrap();
        for (a, b, g) in [
            ("4/9", "-10/3", "2/9"),
            ("0", "-5/7", "5/7"),
            ("3", "5", "1"),
        ] {
            let got = r(a).gcd(&r(b));
            assert_eq!(got, r(g), "{a} {b}");
            // the quotients are coprime integers
            let (qa, qb) = (r(a).div(&got).unwrap(), r(b).div(&got).unwrap());
            assert!(qa.denom().is_one() && qb.denom().is_one());
            assert!(qa.numer().gcd(&qb.numer()).is_one());
        }
    }

    /// The line-by-line division agrees with the general one for both designated factors, at
    /// every multiplicity 0..=3 of each.
    #[test]
    fn vanishing_test_agrees_with_division() {
        let s = s();
        let v = s.vars().clone();
        let x = |i| MPoly::<Rat>::var(&v, i);
        let base = x(0).pow(3).scale(&Rat::from(5)) - &x(1) * &x(2) + x(0) * x(1).pow(2)
            - MPoly::constant(&v, Rat::from(7));
        for (k, f) in s.factors().iter().enumerate() {
            let root = binomial_root(f).expect("a1 + a2 and a1 - a2 are binomials");
            let other = &s.factors()[1 - k];
            for a in 0..=3u32 {
                for b in 0..=2u32 {
                    let p = &(&base * &f.pow(a)) * &other.pow(b);
                    let (m, q) = div_binomial_power(&p, root);
                    assert_eq!(m, a, "{k} {a} {b}");
                    assert_eq!(q, &base * &other.pow(b));
                    let q = Param::from_poly(&s, p);
                    assert_eq!(q.factored().up[k], a, "multiplicity of factor {k}");
                }
            }
        }
        assert!(binomial_root(&(x(0) + x(1).scale(&Rat::from(2)))).is_none());
        assert!(binomial_root(&(x(0) * x(1) + x(2))).is_none());
    }

    #[test]
    fn factored_display() {
        let s = s();
        let (a1, a2, nu) = (
            s.param("a1").unwrap(),
            s.param("a2").unwrap(),
            s.param("nu").unwrap(),
        );
        let p = s
            .factor(0)
            .pow(5)
            .mul(&s.factor(1).pow(2))
            .mul(&Param::from_i64(128))
            .mul(&nu.sub(&a1.mul(&a2)));
        // nu - a1*a2 = -(a1*a2 - nu): the primitive part leads with a positive coefficient
        assert_eq!(
            p.show(Style::Text),
            "-128*(a1 + a2)^5*(a1 - a2)^2*(a1*a2 - nu)"
        );
        let q = p.neg().div_factor(1, 4);
        assert_eq!(
            q.show(Style::Text),
            "128*(a1 + a2)^5*(a1*a2 - nu)/(a1 - a2)^2"
        );
        assert_eq!(
            q.show(Style::Latex),
            "\\frac{128 (a_{1} + a_{2})^{5} (a_{1} a_{2} - \\nu)}{(a_{1} - a_{2})^{2}}"
        );
        assert_eq!(
            Param::from_rat("-3/4".parse().unwrap()).show(Style::Text),
            "-3/4"
        );
    }
}

/// Serialized with its parameter space, so that it reads back on its own:
/// `{"params": [...], "factors": ["a1 + a2", ...], "numerator": <MPoly>, "denominator": [e, ...]}`.
impl serde::Serialize for Param {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let (params, factors): (Vec<String>, Vec<String>) = match &self.space {
            Some(sp) => (
                sp.vars.names().to_vec(),
                sp.factors.iter().map(|f| f.to_cas()).collect(),
            ),
            None => (Vec::new(), Vec::new()),
        };
        let mut st = s.serialize_struct("Param", 4)?;
        st.serialize_field("params", &params)?;
        st.serialize_field("factors", &factors)?;
        st.serialize_field("numerator", &self.num)?;
        st.serialize_field("denominator", &self.den)?;
        st.end()
    }
}

impl<'de> serde::Deserialize<'de> for Param {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error as _;
        #[derive(serde::Deserialize)]
        struct Raw {
            params: Vec<String>,
            factors: Vec<String>,
            numerator: MPoly<Rat>,
            denominator: Vec<u32>,
        }
        let r = Raw::deserialize(d)?;
        if r.params.is_empty() {
            if !r.numerator.is_constant() || r.denominator.iter().any(|&e| e > 0) {
                return Err(D::Error::custom(
                    "a Param without parameters must be a rational constant",
                ));
            }
            return Ok(Param::from_rat(r.numerator.constant_term()));
        }
        let vars = Vars::new(&r.params).map_err(D::Error::custom)?;
        let factors = r
            .factors
            .iter()
            .map(|f| crate::parse::parse_mpoly(&vars, f))
            .collect::<Result<Vec<_>, _>>()
            .map_err(D::Error::custom)?;
        if r.denominator.len() != factors.len() {
            return Err(D::Error::custom(
                "one denominator exponent per designated factor",
            ));
        }
        let space = ParamSpace::new(&r.params, factors).map_err(D::Error::custom)?;
        let num = r.numerator.embed(space.vars()).map_err(D::Error::custom)?;
        Ok(Param::reduce(Some(space), num, r.denominator))
    }
}

#[cfg(test)]
mod serde_tests {
    use super::*;

    #[test]
    fn json_round_trip_keeps_value_and_space() {
        let s = test_space();
        let p = s
            .param("nu")
            .unwrap()
            .sub(&s.param("a1").unwrap())
            .div_factor(1, 3)
            .mul(&Param::from_i64(7));
        let j = serde_json::to_string(&p).unwrap();
        let q: Param = serde_json::from_str(&j).unwrap();
        assert_eq!(q.to_string(), p.to_string());
        assert_eq!(q.space().unwrap().factors(), s.factors());
        let c: Param =
            serde_json::from_str(&serde_json::to_string(&Param::from_i64(-3)).unwrap()).unwrap();
        assert_eq!(c, Param::from_i64(-3));
        assert!(serde_json::from_str::<Param>(r#"{"params":["a"],"factors":["a"],"numerator":{"vars":["a"],"terms":[]},"denominator":[]}"#).is_err());
    }
}
