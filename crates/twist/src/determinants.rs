//! The twist determinants `D_{2k} = H_{2k}(omega2, omega1)` of the Arnold stability theorem,
//! as used in step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV, their
//! homogeneity in (f1, f2, mu), and their restriction to f2 = 1.

use kamnf_birkhoff::NormalForm;
use kamnf_poly::{Error, MPoly, Param, Rat, Ring, UPoly, Vars};
use std::sync::Arc;

/// Index of f1, f2, mu in the parameter space (`kamnf_birkhoff::invariant_route::scalar::paper_space`).
pub const F1: usize = 0;
pub const F2: usize = 1;
pub const MU: usize = 2;

/// One determinant `D_{2k}` (`index` = 2k).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Determinant<R> {
    pub index: u32,
    pub d: R,
}

/// The twist determinant of a normal-form part `H_2k` in the actions (I1, I2) of a normal
/// form with `H2 = omega[0] I1 + omega[1] I2`: `D_2k = H_2k(I1 = -omega[1], I2 = omega[0])`,
/// the value of `H_2k` on the direction of the line `H2 = 0` in the action plane (Arnold's
/// isoenergetic condition on the energy level `H = 0`).
///
/// This is the one convention of kamnf: for the paper's `H2 = omega1 w1 - omega2 w2`
/// (`omega = [omega1, -omega2]`, omega1, omega2 > 0) it is `H_2k(w1 = omega2, w2 = omega1)`,
/// the D of step 4 of the proof of Theorem Th:KAMUWV. Only 2 degrees of freedom have it.
pub fn twist_determinant<R: Ring>(h2k: &MPoly<R>, omega: &[R]) -> Result<R, Error> {
    match omega {
        [o1, o2] => h2k.eval(&[o2.neg(), o1.clone()]),
        _ => Err(Error::Arity(omega.len(), 2)),
    }
}

/// `D_4, D_6, ..., D_{2N}` of a 2-degree-of-freedom normal form through `H_{2N}` (none for
/// N = 1), over any coefficient ring.
pub fn determinants<R: Ring>(nf: &NormalForm<R>) -> Result<Vec<Determinant<R>>, Error> {
    (2..=nf.order as usize)
        .map(|k| {
            Ok(Determinant {
                index: 2 * k as u32,
                d: twist_determinant(&nf.h[k], &nf.omega)?,
            })
        })
        .collect()
}

/// The common total degree of every term, if `p` is non-zero and homogeneous.
pub fn homogeneous_degree(p: &MPoly<Rat>) -> Option<u32> {
    let mut degs = p.terms().map(|(e, _)| e.iter().sum::<u32>());
    let d = degs.next()?;
    degs.all(|x| x == d).then_some(d)
}

/// The degree of homogeneity of a coefficient `num / ((f1+f2)^a (f1-f2)^b)`: that of `num`
/// minus `a + b` (may be negative).
pub fn param_degree(p: &Param) -> Option<i64> {
    let n = homogeneous_degree(p.numer())? as i64;
    Some(n - p.denom_exps().iter().map(|&e| e as i64).sum::<i64>())
}

/// `p(f1, 1, mu)` as a polynomial in mu with coefficients in f1: entry `j` is the coefficient
/// of `mu^j` (empty for zero). `p` is in the variables (f1, f2, mu).
pub fn at_f2_one(p: &MPoly<Rat>) -> Vec<UPoly> {
    let mut out: Vec<Vec<Rat>> = Vec::new();
    for (e, c) in p.terms() {
        let (i, j) = (e[F1] as usize, e[MU] as usize);
        if out.len() <= j {
            out.resize(j + 1, Vec::new());
        }
        if out[j].len() <= i {
            out[j].resize(i + 1, Rat::zero());
        }
        out[j][i].add_assign(c);
    }
    let mut v: Vec<UPoly> = out.into_iter().map(UPoly::new).collect();
    while v.last().is_some_and(|p| p.is_zero()) {
        v.pop();
    }
    v
}

/// The parameter variables (f1, f2, mu) and the normal-form variables (w1, w2) together, in
/// that order: the ring of a normal-form part's numerator.
pub fn joint_vars() -> Arc<Vars> {
    Vars::new(&["f1", "f2", "mu", "w1", "w2"]).expect("valid names")
}

/// `H = h / ((f1+f2)^a (f1-f2)^b)` with `h` a polynomial in (f1, f2, mu, w1, w2) and the
/// smallest such `[a, b]`.
pub fn common_denominator(part: &MPoly<Param>) -> Result<(MPoly<Rat>, [u32; 2]), Error> {
    let v = joint_vars();
    let mut den = [0u32; 2];
    for c in part.coeffs() {
        for (k, &e) in c.denom_exps().iter().enumerate().take(2) {
            den[k] = den[k].max(e);
        }
    }
    let f1 = MPoly::<Rat>::var(&v, F1);
    let f2 = MPoly::<Rat>::var(&v, F2);
    let factors = [&f1 + &f2, &f1 - &f2];
    let mut h = MPoly::zero(&v);
    for (e, c) in part.terms() {
        let mut num = c.numer().embed(&v)?;
        for k in 0..2 {
            let have = c.denom_exps().get(k).copied().unwrap_or(0);
            num = num.mul(&factors[k].pow(den[k] - have));
        }
        let mono = MPoly::monomial(&v, &[0, 0, 0, e[0], e[1]], Rat::one())?;
        h = h.add(&num.mul(&mono));
    }
    Ok((h, den))
}

/// The numerator of a coefficient and its denominator exponents `[a, b]` of f1+f2, f1-f2.
pub fn numerator_and_den(p: &Param) -> (MPoly<Rat>, [u32; 2]) {
    let e = p.denom_exps();
    (
        p.numer().clone(),
        [
            e.first().copied().unwrap_or(0),
            e.get(1).copied().unwrap_or(0),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn homogeneity_and_restriction() {
        let v = Vars::new(&["f1", "f2", "mu"]).unwrap();
        let x = |i| MPoly::<Rat>::var(&v, i);
        let p = &(&x(F1) * &x(F2)) - &(&x(MU) * &x(F2)); // f1 f2 - mu f2
        assert_eq!(homogeneous_degree(&p), Some(2));
        assert_eq!(homogeneous_degree(&(&p + &x(F1))), None);
        let r = at_f2_one(&p);
        assert_eq!(r, vec![UPoly::from_ints(&[0, 1]), UPoly::from_ints(&[-1])]);
    }

    #[test]
    fn d4_has_the_printed_factored_shape() {
        let nf = kamnf_birkhoff::invariant_route::route::symbolic(2).unwrap();
        let d = determinants(&nf).unwrap();
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].index, 4);
        assert_eq!(param_degree(&d[0].d), Some(11));
        let s = d[0].d.to_string();
        assert!(s.starts_with("128*(f1 + f2)^5*(f1 - f2)^2*("), "{s}");
    }

    #[test]
    fn common_denominator_recombines() {
        let s = kamnf_birkhoff::invariant_route::scalar::paper_space();
        let f1 = s.param("f1").unwrap();
        let w = kamnf_birkhoff::invariant_route::route::w_vars();
        let part = MPoly::var(&w, 0).scale(&f1.div_factor(1, 2));
        let (h, den) = common_denominator(&part).unwrap();
        assert_eq!(den, [0, 2]);
        assert_eq!(h.to_string(), "f1*w1");
    }
}
