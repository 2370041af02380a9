//! The second, independent route (step 5): a plain non-resonant Birkhoff normal form in
//! complex coordinates, for any 2-degree-of-freedom polynomial Hamiltonian in (Q1, P1, Q2, P2)
//! whose quadratic part is `omega1 (Q1^2+P1^2)/2 - omega2 (Q2^2+P2^2)/2`.
//!
//! With `x_j = Q_j + i P_j`, `y_j = Q_j - i P_j` the bracket of [`crate::invariant_route::invariants`] is
//! `{F, G} = 2i sum_j (dF/dx_j dG/dy_j - dF/dy_j dG/dx_j)`, and `{m, H2} = lambda(m) m` for a
//! monomial `m = x1^a y1^b x2^c y2^d` with `lambda = i (omega1 (a-b) - omega2 (c-d))`. Every
//! monomial with `lambda != 0` is removed; what remains must be a function of
//! `I_j = x_j y_j / 2`, else the Hamiltonian is resonant and an error says at which term.
//! Nothing here knows about invariants or the SO(2) symmetry.

use kamnf_poly::{Error, Field, Gauss, MPoly, Rat, Ring, Show, Vars, C64};
use std::sync::Arc;

/// A field containing `i`.
pub trait ComplexField: Field + Show {
    fn i() -> Self;
    /// Whether the imaginary part vanishes (to rounding, for floating point).
    fn is_real(&self) -> bool;
    /// Whether the element is negligible next to the largest of `reference` (exactly zero,
    /// for exact fields).
    fn negligible(&self, reference: &[Self]) -> bool;
}

impl ComplexField for Gauss {
    fn i() -> Self {
        Gauss::i()
    }
    fn is_real(&self) -> bool {
        self.im.is_zero()
    }
    fn negligible(&self, _reference: &[Self]) -> bool {
        self.is_zero()
    }
}

impl ComplexField for C64 {
    fn i() -> Self {
        C64::i()
    }
    fn is_real(&self) -> bool {
        self.im.abs() <= 1e-9 * self.re.abs().max(1.0)
    }
    fn negligible(&self, reference: &[Self]) -> bool {
        self.norm() <= 1e-12 * reference.iter().map(|c| c.norm()).fold(0.0, f64::max)
    }
}

/// The variables x1, y1, x2, y2.
pub fn xy_vars() -> Arc<Vars> {
    Vars::new(&["x1", "y1", "x2", "y2"]).expect("valid names")
}

/// `{F, G} = 2i sum_j (F_xj G_yj - F_yj G_xj)`.
pub fn bracket<C: ComplexField>(f: &MPoly<C>, g: &MPoly<C>) -> MPoly<C> {
    let mut acc = MPoly::zero(f.vars());
    for j in 0..2 {
        let (x, y) = (2 * j, 2 * j + 1);
        acc = acc + f.derivative(x) * g.derivative(y) - f.derivative(y) * g.derivative(x);
    }
    acc.scale(&C::from_i64(2).mul(&C::i()))
}

/// The normal form: `h[d]` is the part of degree d in (Q, P), as a polynomial in
/// (I1, I2) (variables "w1", "w2"); odd d give zero.
#[derive(Clone, Debug)]
pub struct BirkhoffNormalForm<C> {
    pub h: Vec<MPoly<C>>,
    /// Generating functions in (x1, y1, x2, y2), by degree.
    pub g: Vec<MPoly<C>>,
}

/// Normalises `h` (in Q1, P1, Q2, P2) through degree `max_degree`; a resonant term is an
/// error naming it (see [`normalize_until_resonance`] for where it stops).
pub fn normalize<C: ComplexField>(
    h: &MPoly<C>,
    omega1: &C,
    omega2: &C,
    max_degree: u32,
) -> Result<BirkhoffNormalForm<C>, Error> {
    let (nf, blocked) = normalize_until_resonance(h, omega1, omega2, max_degree)?;
    match blocked {
        None => Ok(nf),
        Some(r) => Err(Error::DivisionByZero(format!(
            "resonant term x1^{} y1^{} x2^{} y2^{} at degree {}",
            r.exponents[0], r.exponents[1], r.exponents[2], r.exponents[3], r.degree
        ))),
    }
}

/// The first resonant term met: the monomial `x1^a y1^b x2^c y2^d` (not a function of the
/// actions, yet with divisor `i (omega1 (a-b) - omega2 (c-d)) = 0`) that no Birkhoff
/// transformation removes, and its degree. The degrees are normalised in increasing order,
/// so every degree below is in normal form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ResonantTerm {
    pub degree: u32,
    pub exponents: [u32; 4],
}

/// Like [`normalize`], but a resonant term ends the computation instead of failing it: the
/// normal form is returned through degree `blocked.degree - 1` (parts above are not normal),
/// together with the term that blocked it.
pub fn normalize_until_resonance<C: ComplexField>(
    h: &MPoly<C>,
    omega1: &C,
    omega2: &C,
    max_degree: u32,
) -> Result<(BirkhoffNormalForm<C>, Option<ResonantTerm>), Error> {
    let xy = xy_vars();
    let half = C::from_i64(2).inv().expect("2 invertible");
    let mi = C::i().neg().mul(&half);
    let x = |k| MPoly::<C>::var(&xy, k);
    // Q = (x + y)/2, P = -i (x - y)/2
    let images = vec![
        (x(0) + x(1)).scale(&half),
        (x(0) - x(1)).scale(&mi),
        (x(2) + x(3)).scale(&half),
        (x(2) - x(3)).scale(&mi),
    ];
    let hc = h.compose(&images)?.truncate(max_degree);
    let n = max_degree as usize;
    let mut parts: Vec<MPoly<C>> = (0..=max_degree).map(|d| hc.homogeneous_part(d)).collect();
    let mut gens = vec![MPoly::zero(&xy); n + 1];
    // The quadratic part must already be omega1 I1 - omega2 I2 (up to rounding).
    let scale = [omega1.clone(), omega2.clone()];
    let mut quad = Vec::new();
    for (e, c) in parts[2].terms() {
        if e[0] == e[1] && e[2] == e[3] {
            quad.push((e, c.clone()));
        } else if !c.negligible(&scale) {
            // (the quadratic part is measured against the frequencies)
            return Err(Error::Parse(format!(
                "the quadratic part is not in normal form: term x1^{} y1^{} x2^{} y2^{}",
                e[0], e[1], e[2], e[3]
            )));
        }
    }
    parts[2] = MPoly::from_terms(&xy, quad)?;
    let mut blocked = None;
    'degrees: for d in 3..=n {
        let mut g = Vec::new();
        let mut kept = Vec::new();
        let before = parts[d].coeffs().to_vec();
        for (e, c) in parts[d].terms() {
            let lam = C::i().mul(
                &omega1
                    .mul(&C::from_i64(e[0] as i64 - e[1] as i64))
                    .sub(&omega2.mul(&C::from_i64(e[2] as i64 - e[3] as i64))),
            );
            match lam.inv() {
                Some(li) => g.push((e, c.mul(&li).neg())),
                None if e[0] == e[1] && e[2] == e[3] => kept.push((e, c.clone())),
                None => {
                    blocked = Some(ResonantTerm {
                        degree: d as u32,
                        exponents: [e[0], e[1], e[2], e[3]],
                    });
                    break 'degrees;
                }
            }
        }
        let g = MPoly::from_terms(&xy, g)?;
        parts =
            crate::invariant_route::lie_series::lie_transform(&parts, &g, d - 2, bracket, |j| {
                C::from_i64(j).inv().expect("j invertible")
            });
        // The transform leaves only the kept terms at degree d: exactly (checked), or up to
        // rounding residues of the removed ones, which are dropped.
        let kept = MPoly::from_terms(&xy, kept)?;
        let residue = &parts[d] - &kept;
        if let Some((e, _)) = residue.terms().find(|(_, c)| !c.negligible(&before)) {
            return Err(Error::Parse(format!(
                "homological equation not solved at degree {d}: term {e:?} remains"
            )));
        }
        parts[d] = kept;
        gens[d] = g;
    }
    // x1^a y1^a x2^b y2^b = (2 I1)^a (2 I2)^b
    let wv = Vars::new(&["w1", "w2"]).expect("valid names");
    let mut out = Vec::new();
    let done = blocked.as_ref().map_or(n + 1, |r| r.degree as usize);
    for p in &parts[..done] {
        let mut t = Vec::new();
        for (e, c) in p.terms() {
            if e[0] != e[1] || e[2] != e[3] {
                return Err(Error::DivisionByZero("a non-normal term survived".into()));
            }
            t.push((vec![e[0], e[2]], c.mul(&C::from_i64(2).pow(e[0] + e[2]))));
        }
        out.push(MPoly::from_terms(&wv, t)?);
    }
    gens.truncate(done);
    Ok((BirkhoffNormalForm { h: out, g: gens }, blocked))
}

/// Exact normal form at a rational point: coefficients real by construction, checked.
pub fn normalize_rational(
    h: &MPoly<Rat>,
    omega1: &Rat,
    omega2: &Rat,
    max_degree: u32,
) -> Result<Vec<MPoly<Rat>>, Error> {
    let hg = h.map_coeffs(|c| Gauss::from_rat(c.clone()));
    let nf = normalize(
        &hg,
        &Gauss::from_rat(omega1.clone()),
        &Gauss::from_rat(omega2.clone()),
        max_degree,
    )?;
    nf.h.iter()
        .map(|p| {
            if p.coeffs().iter().all(|c| c.is_real()) {
                Ok(p.map_coeffs(|c| c.re.clone()))
            } else {
                Err(Error::DivisionByZero(
                    "complex coefficient in the normal form of a real Hamiltonian".into(),
                ))
            }
        })
        .collect()
}

/// The same in floating point.
pub fn normalize_f64(
    h: &MPoly<f64>,
    omega1: f64,
    omega2: f64,
    max_degree: u32,
) -> Result<Vec<MPoly<f64>>, Error> {
    let hc = h.map_coeffs(|c| C64::new(*c, 0.0));
    let nf = normalize(
        &hc,
        &C64::new(omega1, 0.0),
        &C64::new(omega2, 0.0),
        max_degree,
    )?;
    Ok(nf.h.iter().map(|p| p.map_coeffs(|c| c.re)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::parse::parse_mpoly;

    /// omega1 = 2 omega2 with a cubic term Q1 Q2^2 - Q1 P2^2 (the real part of x1 x2^2-type
    /// terms): resonant at degree 3, so nothing beyond H2 is normal; a non-resonant Hamiltonian
    /// gives the same as the plain normalisation.
    #[test]
    fn a_resonance_stops_the_normalisation_at_its_degree() {
        let v = Vars::new(&["Q1", "P1", "Q2", "P2"]).unwrap();
        let g = |s: &str| {
            parse_mpoly(&v, s)
                .unwrap()
                .map_coeffs(|c| Gauss::from_rat(c.clone()))
        };
        let r = |s: &str| Gauss::from_rat(s.parse().unwrap());
        let h = g("(Q1^2+P1^2) - (Q2^2+P2^2)/2 + Q1*Q2^2 - Q1*P2^2");
        // H2 = 2 I1 - I2: omega1 = 2, omega2 = 1 in the engine's convention
        let (nf, blocked) = normalize_until_resonance(&h, &r("2"), &r("1"), 6).unwrap();
        assert_eq!(blocked.as_ref().map(|b| b.degree), Some(3), "{blocked:?}");
        assert_eq!(nf.h.len(), 3);
        assert!(normalize(&h, &r("2"), &r("1"), 6).is_err());
        // non-resonant through degree 6: the same as the plain normalisation
        let h = g("(Q1^2+P1^2)/2 - 3/10*(Q2^2+P2^2) + Q1*Q2^2 + Q1^4");
        let (nf, blocked) = normalize_until_resonance(&h, &r("1"), &r("3/5"), 6).unwrap();
        assert_eq!(blocked, None);
        assert_eq!(nf.h, normalize(&h, &r("1"), &r("3/5"), 6).unwrap().h);
    }
}
