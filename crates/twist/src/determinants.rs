//! The twist determinants `D_{2k} = H_{2k}(omega2, omega1)` of the Arnold stability theorem,
//! as used in step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV, their
//! homogeneity in (f1, f2, mu), and their restriction to f2 = 1; for n degrees of freedom,
//! Kolmogorov's and Arnold's isoenergetic determinants of H4, exact (any ring) and in floating
//! point (with a non-zero test against a rounding bound).

use kamnf_birkhoff::NormalForm;
use kamnf_poly::{Error, MPoly, Param, Rat, Ring, ToF64, UPoly, Vars};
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

/// The Hessian `d^2 H4 / dI_i dI_j` of a part `H4` homogeneous of degree 2 in the n actions
/// (a constant matrix); an error if `H4` is not a quadratic form.
pub fn hessian<R: Ring>(h4: &MPoly<R>) -> crate::error::Result<Vec<Vec<R>>> {
    let n = h4.vars().len();
    if h4.terms().any(|(e, _)| e.iter().sum::<u32>() != 2) {
        return Err(crate::Error::Unexpected(
            "H4 is not homogeneous of degree 2 in the actions".into(),
        ));
    }
    Ok((0..n)
        .map(|i| {
            (0..n)
                .map(|j| h4.derivative(i).derivative(j).constant_term())
                .collect()
        })
        .collect())
}

/// The determinant of a square matrix over any ring, by cofactor expansion along the first
/// row (division-free, so it holds for parametric coefficients too; `O(m!)`, meant for the
/// m <= 5 of a normal form's action space).
pub fn det<R: Ring>(m: &[Vec<R>]) -> R {
    let n = m.len();
    match n {
        0 => R::one(),
        1 => m[0][0].clone(),
        2 => m[0][0].mul(&m[1][1]).sub(&m[0][1].mul(&m[1][0])),
        _ => {
            let mut acc = R::zero();
            for (j, a) in m[0].iter().enumerate() {
                if a.is_zero() {
                    continue;
                }
                let minor: Vec<Vec<R>> = m[1..]
                    .iter()
                    .map(|row| {
                        row.iter()
                            .enumerate()
                            .filter(|&(k, _)| k != j)
                            .map(|(_, x)| x.clone())
                            .collect()
                    })
                    .collect();
                let t = a.mul(&det(&minor));
                acc = if j % 2 == 0 { acc.add(&t) } else { acc.sub(&t) };
            }
            acc
        }
    }
}

/// The bordered matrix `[[d^2 H4/dI^2, omega], [omega^T, 0]]`.
fn bordered<R: Ring>(h4: &MPoly<R>, omega: &[R]) -> crate::error::Result<Vec<Vec<R>>> {
    let mut m = hessian(h4)?;
    if omega.len() != m.len() {
        return Err(kamnf_poly::Error::Arity(omega.len(), m.len()).into());
    }
    for (row, o) in m.iter_mut().zip(omega) {
        row.push(o.clone());
    }
    let mut last = omega.to_vec();
    last.push(R::zero());
    m.push(last);
    Ok(m)
}

/// Kolmogorov's determinant `det(d^2 H4 / dI_i dI_j)` of a normal form
/// `H = omega . I + H4(I) + ...` at an elliptic equilibrium: its non-vanishing is the
/// non-degeneracy condition of the theorem on invariant tori near an equilibrium (V. I.
/// Arnold, V. V. Kozlov & A. I. Neishtadt, *Mathematical Aspects of Classical and Celestial
/// Mechanics*, sec. 6.3 (the KAM theorem near an equilibrium, from Arnold 1963); K. R. Meyer,
/// G. R. Hall & D. Offin, *Introduction to Hamiltonian Dynamical Systems and the N-Body
/// Problem*, the chapter on stability and KAM theory).
pub fn kolmogorov<R: Ring>(h4: &MPoly<R>) -> crate::error::Result<R> {
    Ok(det(&hessian(h4)?))
}

/// Arnold's isoenergetic determinant `det [[d^2 H4/dI^2, omega], [omega^T, 0]]` (same
/// sources as [`kolmogorov`]): its non-vanishing gives invariant tori on every energy level
/// near the equilibrium.
///
/// For n = 2, with `H4 = a I1^2 + b I1 I2 + c I2^2` and `omega = (w1, w2)`, expansion gives
/// `det [[2a, b, w1], [b, 2c, w2], [w1, w2, 0]] = -2 (a w2^2 - b w1 w2 + c w1^2)`, that is
/// **isoenergetic = -2 D4** with kamnf's `D4 = H4(-omega[1], omega[0])`
/// ([`twist_determinant`]).
pub fn isoenergetic<R: Ring>(h4: &MPoly<R>, omega: &[R]) -> crate::error::Result<R> {
    Ok(det(&bordered(h4, omega)?))
}

/// A determinant computed in floating point, with what is needed to decide whether it is
/// distinguishable from 0.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatDeterminant<R> {
    pub value: R,
    /// The permanent of the matrix of `|entries|` (in f64): the sum of the absolute values of
    /// the terms of the Leibniz expansion, the scale of every error in `value`.
    pub magnitude: f64,
    /// The matrix size m.
    pub size: usize,
}

impl<R: ToF64> FloatDeterminant<R> {
    /// A bound on `|value - exact determinant|` when every entry has relative error at most
    /// `entry_rel_error` (the caller's: from the normal form's certified digits) and the
    /// arithmetic has unit roundoff `unit_roundoff`:
    /// `((1 + eps)^m - 1 + gamma_{m^2}) * magnitude`, `gamma_k = k u / (1 - k u)`. Each Leibniz
    /// term is a product of m entries (relative error `(1 + eps)^m - 1`), and the cofactor
    /// expansion rounds each term at most `m - 1 + m(m-1)/2 <= m^2` times (Higham, *Accuracy
    /// and Stability of Numerical Algorithms*, sec. 3.1).
    pub fn rounding_bound(&self, entry_rel_error: f64, unit_roundoff: f64) -> f64 {
        let m = self.size as i32;
        let k = f64::from(m * m) * unit_roundoff;
        let gamma = if k < 1.0 {
            k / (1.0 - k)
        } else {
            f64::INFINITY
        };
        ((1.0 + entry_rel_error).powi(m) - 1.0 + gamma) * self.magnitude * (1.0 + 4.0 * k)
    }
    /// Whether `|value|` exceeds [`Self::rounding_bound`]: the exact determinant is then
    /// non-zero and has the sign of `value`.
    pub fn is_nonzero(&self, entry_rel_error: f64, unit_roundoff: f64) -> bool {
        self.value.to_f64().abs() > self.rounding_bound(entry_rel_error, unit_roundoff)
    }
}

/// The permanent of `|m|` in f64.
fn permanent_abs<R: ToF64>(m: &[Vec<R>]) -> f64 {
    fn go(rows: &[Vec<f64>], used: &mut Vec<bool>) -> f64 {
        let Some((row, rest)) = rows.split_first() else {
            return 1.0;
        };
        let mut acc = 0.0;
        for j in 0..row.len() {
            if !used[j] && row[j] != 0.0 {
                used[j] = true;
                acc += row[j] * go(rest, used);
                used[j] = false;
            }
        }
        acc
    }
    let a: Vec<Vec<f64>> = m
        .iter()
        .map(|r| r.iter().map(|x| x.to_f64().abs()).collect())
        .collect();
    go(&a, &mut vec![false; m.len()])
}

fn float_det<R: Ring + ToF64>(m: Vec<Vec<R>>) -> FloatDeterminant<R> {
    FloatDeterminant {
        magnitude: permanent_abs(&m),
        value: det(&m),
        size: m.len(),
    }
}

/// [`kolmogorov`] in floating point, with its magnitude for the non-zero test.
pub fn kolmogorov_float<R: Ring + ToF64>(
    h4: &MPoly<R>,
) -> crate::error::Result<FloatDeterminant<R>> {
    Ok(float_det(hessian(h4)?))
}

/// [`isoenergetic`] in floating point, with its magnitude for the non-zero test.
pub fn isoenergetic_float<R: Ring + ToF64>(
    h4: &MPoly<R>,
    omega: &[R],
) -> crate::error::Result<FloatDeterminant<R>> {
    Ok(float_det(bordered(h4, omega)?))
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
