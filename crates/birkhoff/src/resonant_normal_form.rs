//! The resonant (Birkhoff–Gustavson) normal form, n degrees of freedom, on the engine of
//! [`crate::complex_birkhoff`].
//!
//! **Method**: composition of Lie series, one per degree (Deprit 1969; Meyer, Hall & Offin,
//! *Introduction to Hamiltonian Dynamical Systems and the N-Body Problem*, ch. "Normal forms"):
//! at degree d the generator `G_d` solves `{G_d, H2} + H_d = K_d` with `K_d` the part of
//! `H_d` in the kernel of `ad H2` (the monomials of the resonance module, see
//! [`crate::resonance`]) and `G_d` in the range of `ad H2` (no kernel component), and
//! `H <- exp(ad G_d) H`. From degree 10 on, other methods (Deprit's triangle, Hori,
//! Dragt–Finn) give different but equivalent normal forms; this is the composition of Lie
//! series with range generators, and the result is that of this method.
//!
//! The normal form is kept in the complex coordinates `x_j = Q_j + i P_j`,
//! `y_j = Q_j - i P_j` and is given back in the real normal coordinates (Q, P)
//! ([`ResonantNormalForm::in_qp`]), and, for two degrees of freedom, in the invariants of the
//! resonance ([`ResonantNormalForm::invariants`]): the actions `I1, I2` and the real and
//! imaginary parts `R, S` of the resonant monomial `M = prod_j z_j^|k_j|` (`z_j = x_j` where
//! `k_j > 0`, `y_j` where `k_j < 0`), `|M|^2 = prod_j (2 c_j I_j)^|k_j|`.

use crate::complex_birkhoff::{
    action_vars_n, normalize_core, ComplexField, ComplexNormalForm, ResonantTerm, SmallestDivisor,
};
use crate::lie_certificate::complex_in_qp;
use crate::resonance::Keep;
use kamnf_poly::{Error, MPoly, Vars};
use std::sync::Arc;

/// A resonant normal form through degree `max_degree` in (Q, P).
#[derive(Clone, Debug)]
pub struct ResonantNormalForm<C> {
    /// The parts run through this degree (less than asked if a resonance outside the declared
    /// module stopped the computation).
    pub max_degree: u32,
    /// The signed frequencies (`H2 = sum omega_j I_j`).
    pub omega: Vec<C>,
    /// The multipliers `c_j` (`{Q_j, P_j} = c_j` times the canonical bracket).
    pub multipliers: Vec<C>,
    /// What was kept.
    pub keep: Keep,
    /// `parts[d]`: the normal form's part of degree d in (x1, y1, ..., xn, yn).
    pub parts: Vec<MPoly<C>>,
    /// `generators[d]`: the generating function of degree d (entries 0..=2 zero); the normal
    /// form is `exp(ad g[top]) ... exp(ad g[3]) H`.
    pub generators: Vec<MPoly<C>>,
    /// A resonance outside the declared module that stopped the computation.
    pub blocked: Option<ResonantTerm>,
    pub smallest_divisor: Option<SmallestDivisor<C>>,
    /// The distinct resonances `k != 0` of the kept monomials, in the order met.
    pub resonances: Vec<Vec<i64>>,
    pub unit_roundoff: f64,
}

/// The primitive resonance `k` of two degrees of freedom and each part in (I1, I2, R, S).
pub type Invariants<R> = (Vec<i64>, Vec<MPoly<R>>);

/// Normalises `h` (as [`crate::complex_birkhoff::normalize_n`] takes it) keeping what `keep`
/// says: [`Keep::Resonant`] for the Birkhoff–Gustavson normal form of exactly resonant
/// frequencies, [`Keep::Module`] for a detuned one.
pub fn normalize_resonant<C: ComplexField>(
    h: &MPoly<C>,
    omega: &[C],
    multipliers: &[C],
    max_degree: u32,
    keep: &Keep,
) -> Result<ResonantNormalForm<C>, Error> {
    let n = omega.len();
    if n == 0 {
        return Err(Error::Arity(0, 1));
    }
    if !multipliers.is_empty() && multipliers.len() != n {
        return Err(Error::Arity(multipliers.len(), n));
    }
    let mults = if multipliers.is_empty() || multipliers.iter().all(|c| c.is_one()) {
        None
    } else {
        Some(multipliers)
    };
    let core = normalize_core(h, omega, mults, max_degree, keep)?;
    let top = core.parts_xy.len().saturating_sub(1) as u32;
    Ok(ResonantNormalForm {
        max_degree: top,
        omega: omega.to_vec(),
        multipliers: if multipliers.is_empty() {
            vec![C::one(); n]
        } else {
            multipliers.to_vec()
        },
        keep: keep.clone(),
        parts: core.parts_xy,
        generators: core.gens,
        blocked: core.blocked,
        smallest_divisor: core.smallest,
        resonances: core.resonances,
        unit_roundoff: C::unit_roundoff(),
    })
}

/// [`normalize_resonant`] for a real Hamiltonian: `h`, `omega`, `multipliers` over the real
/// subfield.
pub fn normalize_real_resonant<C: ComplexField>(
    h: &MPoly<C::Real>,
    omega: &[C::Real],
    multipliers: &[C::Real],
    max_degree: u32,
    keep: &Keep,
) -> Result<ResonantNormalForm<C>, Error> {
    let hc = h.map_coeffs(|c| C::from_real(c));
    let o: Vec<C> = omega.iter().map(C::from_real).collect();
    let m: Vec<C> = multipliers.iter().map(C::from_real).collect();
    normalize_resonant(&hc, &o, &m, max_degree, keep)
}

/// `k = a - b` of an exponent vector `a1, b1, a2, b2, ...`.
fn k_of(e: &[u32]) -> Vec<i64> {
    e.chunks(2).map(|ab| ab[0] as i64 - ab[1] as i64).collect()
}

impl<C: ComplexField> ResonantNormalForm<C> {
    pub fn degrees_of_freedom(&self) -> usize {
        self.omega.len()
    }

    /// The lowest degree with a kept monomial that is not a function of the actions.
    pub fn first_resonant_degree(&self) -> Option<u32> {
        self.parts.iter().enumerate().find_map(|(d, p)| {
            p.terms()
                .any(|(e, _)| k_of(&e).iter().any(|&k| k != 0))
                .then_some(d as u32)
        })
    }

    /// The kept monomials that are not functions of the actions: (degree, exponents
    /// `a1, b1, ...`, coefficient), by degree, in the parts' order.
    pub fn resonant_terms(&self) -> Vec<(u32, Vec<u32>, C)> {
        self.parts
            .iter()
            .enumerate()
            .flat_map(|(d, p)| {
                p.terms()
                    .filter(|(e, _)| k_of(e).iter().any(|&k| k != 0))
                    .map(move |(e, c)| (d as u32, e, c.clone()))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// The part of each degree that is a function of the actions, in the true actions
    /// `I_j = (Q_j^2 + P_j^2) / (2 c_j)` (`x_j y_j = 2 c_j I_j`), by degree in (Q, P).
    pub fn action_parts(&self) -> Result<Vec<MPoly<C>>, Error> {
        let n = self.degrees_of_freedom();
        let actions = action_vars_n(n)?;
        let two_c: Vec<C> = self
            .multipliers
            .iter()
            .map(|c| C::from_i64(2).mul(c))
            .collect();
        self.parts
            .iter()
            .map(|p| {
                let t = p
                    .terms()
                    .filter(|(e, _)| k_of(e).iter().all(|&k| k == 0))
                    .map(|(e, c)| {
                        let a: Vec<u32> = e.chunks(2).map(|ab| ab[0]).collect();
                        let f = a
                            .iter()
                            .zip(&two_c)
                            .fold(C::one(), |acc, (&aj, tc)| acc.mul(&tc.pow(aj)));
                        (a, c.mul(&f))
                    })
                    .collect::<Vec<_>>();
                MPoly::from_terms(&actions, t)
            })
            .collect()
    }

    /// The Birkhoff normal form contained in this one: the action parts below the first
    /// resonant degree, with that degree's first resonant term as `blocked` (or the blocking
    /// term of the computation), so that the non-resonant consumers read it as before.
    pub fn birkhoff_part(&self) -> Result<ComplexNormalForm<C>, Error> {
        let first = self.first_resonant_degree();
        let blocked = match (first, &self.blocked) {
            (Some(d), b) if b.as_ref().is_none_or(|b| d < b.degree) => {
                let (e, _) = self.parts[d as usize]
                    .terms()
                    .find(|(e, _)| k_of(e).iter().any(|&k| k != 0))
                    .expect("a resonant term at the first resonant degree");
                let k = k_of(&e);
                Some(ResonantTerm {
                    degree: d,
                    exponents: e,
                    divisor_abs: self.divisor(&k).abs_f64(),
                    k,
                })
            }
            (_, b) => b.clone(),
        };
        let done = blocked
            .as_ref()
            .map_or(self.max_degree as usize + 1, |b| b.degree as usize);
        let actions = action_vars_n(self.degrees_of_freedom())?;
        let all = self.action_parts()?;
        let order = (done.saturating_sub(1) / 2) as u32;
        let h = (0..=order as usize)
            .map(|k| {
                all.get(2 * k)
                    .cloned()
                    .unwrap_or_else(|| MPoly::zero(&actions))
            })
            .collect();
        let mut generators = self.generators.clone();
        generators.truncate(done);
        Ok(ComplexNormalForm {
            order,
            omega: self.omega.clone(),
            multipliers: self.multipliers.clone(),
            actions,
            h,
            generators,
            blocked,
            smallest_divisor: self.smallest_divisor.clone(),
            unit_roundoff: self.unit_roundoff,
        })
    }

    /// `k . omega`.
    pub fn divisor(&self, k: &[i64]) -> C {
        k.iter()
            .zip(&self.omega)
            .fold(C::zero(), |acc, (&kj, w)| acc.add(&w.mul(&C::from_i64(kj))))
    }

    /// Each part in the real normal coordinates, the variables `qp` (Q1, P1, ..., in this
    /// order, any names), with `x_j = Q_j + i P_j`, `y_j = Q_j - i P_j`; an error if a
    /// coefficient is not real (to rounding).
    pub fn in_qp(&self, qp: &Arc<Vars>) -> Result<Vec<MPoly<C::Real>>, Error> {
        self.parts
            .iter()
            .map(|p| {
                let c = complex_in_qp(p, qp).map_err(|e| Error::Parse(e.to_string()))?;
                real_poly(&c, "the normal form in (Q, P)")
            })
            .collect()
    }

    /// The generating functions in the real normal coordinates `qp` (as [`Self::in_qp`]):
    /// real exactly (checked) over an exact field; in floating point the imaginary rounding
    /// is dropped (the independent Lie transform of the certificate measures what that costs).
    pub fn generators_in_qp(&self, qp: &Arc<Vars>) -> Result<Vec<MPoly<C::Real>>, Error> {
        self.generators
            .iter()
            .map(|g| {
                let c = complex_in_qp(g, qp).map_err(|e| Error::Parse(e.to_string()))?;
                if C::unit_roundoff() == 0.0 {
                    real_poly(&c, "a generating function")
                } else {
                    MPoly::from_terms(qp, c.terms().map(|(e, x)| (e, x.re())))
                }
            })
            .collect()
    }

    /// The primitive resonance of two degrees of freedom: the declared relation, or the
    /// resonance met, divided by its gcd, first non-zero entry positive. `None` if nothing
    /// resonant was kept (or n != 2).
    pub fn primitive_resonance(&self) -> Option<Vec<i64>> {
        if self.degrees_of_freedom() != 2 {
            return None;
        }
        let k = match &self.keep {
            Keep::Module(m) => m.relations().first()?.clone(),
            _ => self.resonances.first()?.clone(),
        };
        Some(primitive(&k))
    }

    /// A basis of the resonances met: each `k` made primitive (first non-zero entry positive),
    /// the independent ones in the order met; the declared relations for a detuned form.
    pub fn module_basis(&self) -> Vec<Vec<i64>> {
        if let Keep::Module(m) = &self.keep {
            return m.relations().to_vec();
        }
        let mut basis: Vec<Vec<i64>> = Vec::new();
        for k in &self.resonances {
            let k = primitive(k);
            let mut trial = basis.clone();
            trial.push(k);
            if crate::resonance::Module::new(trial.clone(), self.degrees_of_freedom()).is_ok() {
                basis = trial;
            }
        }
        basis
    }

    /// The coefficient of the resonant monomial `M` (see the module documentation) in the
    /// part of degree `|k|_1`, for the primitive resonance `k`.
    pub fn resonant_coefficient(&self, k: &[i64]) -> C {
        let d: i64 = k.iter().map(|x| x.abs()).sum();
        let e = resonant_monomial(k);
        self.parts
            .get(d as usize)
            .map_or_else(C::zero, |p| p.coeff(&e))
    }

    /// For two degrees of freedom, each part in the invariants of the primitive resonance `k`:
    /// a polynomial in (I1, I2, R, S) with `M = R + i S` (see the module documentation) and
    /// the true actions `I_j`; `None` if nothing resonant was kept.
    pub fn invariants(&self) -> Option<Result<Invariants<C::Real>, Error>> {
        let k = self.primitive_resonance()?;
        Some(self.invariants_for(&k).map(|p| (k, p)))
    }

    fn invariants_for(&self, k: &[i64]) -> Result<Vec<MPoly<C::Real>>, Error> {
        let v = Vars::new(&["I1", "I2", "R", "S"])?;
        let var = |i| MPoly::<C>::var(&v, i);
        let (r, s) = (var(2), var(3));
        let is = s.scale(&C::i());
        let m_pow = |m: i64| -> MPoly<C> {
            // M^m for m >= 0, conj(M)^|m| for m < 0
            let base = if m >= 0 { &r + &is } else { &r - &is };
            (0..m.unsigned_abs()).fold(MPoly::constant(&v, C::one()), |acc, _| &acc * &base)
        };
        let two_c: Vec<C> = self
            .multipliers
            .iter()
            .map(|c| C::from_i64(2).mul(c))
            .collect();
        let mut out = Vec::new();
        for p in &self.parts {
            let mut acc = MPoly::zero(&v);
            for (e, c) in p.terms() {
                let kk = k_of(&e);
                let j = k.iter().position(|&x| x != 0).expect("k != 0");
                let m = kk[j] / k[j];
                if kk.iter().zip(k).any(|(&a, &b)| a != m * b) {
                    return Err(Error::Parse(format!(
                        "a kept monomial with k = {kk:?}, not a multiple of the resonance {k:?}"
                    )));
                }
                let mut coeff = c.clone();
                let mut act = vec![0u32; 4];
                for jj in 0..2 {
                    let low = e[2 * jj].min(e[2 * jj + 1]);
                    act[jj] = low;
                    coeff = coeff.mul(&two_c[jj].pow(low));
                }
                let mono = MPoly::monomial(&v, &act, coeff)?;
                acc = &acc + &(&mono * &m_pow(m));
            }
            out.push(real_poly(&acc, "the normal form in the invariants")?);
        }
        Ok(out)
    }
}

/// The exponents `a1, b1, a2, b2, ...` of `M = prod_j z_j^|k_j|`.
pub fn resonant_monomial(k: &[i64]) -> Vec<u32> {
    k.iter()
        .flat_map(|&kj| {
            if kj >= 0 {
                [kj as u32, 0]
            } else {
                [0, (-kj) as u32]
            }
        })
        .collect()
}

/// `k / gcd(k)`, first non-zero entry positive.
fn primitive(k: &[i64]) -> Vec<i64> {
    fn gcd(a: i64, b: i64) -> i64 {
        if b == 0 {
            a.abs()
        } else {
            gcd(b, a % b)
        }
    }
    let g = k.iter().fold(0, |g, &x| gcd(g, x)).max(1);
    let sign = k.iter().find(|&&x| x != 0).map_or(1, |x| x.signum());
    k.iter().map(|x| x / g * sign).collect()
}

/// A polynomial over C with real coefficients (to rounding) as one over the real subfield.
pub(crate) fn real_poly<C: ComplexField>(
    p: &MPoly<C>,
    what: &str,
) -> Result<MPoly<C::Real>, Error> {
    if let Some((_, c)) = p.terms().find(|(_, c)| !c.is_real()) {
        return Err(Error::Domain(format!(
            "complex coefficient {} in {what} of a real Hamiltonian",
            c.show(kamnf_poly::Style::Text)
        )));
    }
    MPoly::from_terms(p.vars(), p.terms().map(|(e, c)| (e, c.re())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::complex_birkhoff::{bracket_with, normalize_real};
    use kamnf_poly::parse::parse_mpoly;
    use kamnf_poly::{Gauss, Rat};

    fn hh() -> MPoly<Gauss> {
        let v = Vars::new(&["Q1", "P1", "Q2", "P2"]).unwrap();
        parse_mpoly(&v, "(Q1^2+P1^2+Q2^2+P2^2)/2 + Q1^2*Q2 - Q2^3/3")
            .unwrap()
            .map_coeffs(|c| Gauss::from_rat(c.clone()))
    }

    /// Each part commutes with H2 (the kernel of ad H2) and the generators have no kernel
    /// component: the defining properties, checked with the bracket directly.
    #[test]
    fn henon_heiles_parts_are_in_the_kernel_and_generators_in_the_range() {
        let one = Gauss::from_rat(Rat::from(1));
        let nf = normalize_resonant(&hh(), &[one.clone(), one], &[], 8, &Keep::Resonant).unwrap();
        assert_eq!(nf.blocked, None);
        assert_eq!(nf.max_degree, 8);
        assert_eq!(nf.first_resonant_degree(), Some(4));
        assert_eq!(nf.primitive_resonance(), Some(vec![1, -1]));
        let h2 = nf.parts[2].clone();
        for d in 3..=8 {
            assert!(
                bracket_with(&nf.parts[d], &h2, None).is_zero(),
                "degree {d}"
            );
            let g = &nf.generators[d];
            assert!(g.terms().all(|(e, _)| { k_of(&e)[0] + k_of(&e)[1] != 0 }));
        }
        // odd degrees vanish; degree 4 has resonant terms
        assert!(nf.parts[3].is_zero() && nf.parts[5].is_zero() && nf.parts[7].is_zero());
        let (k, inv) = nf.invariants().unwrap().unwrap();
        assert_eq!(k, vec![1, -1]);
        assert!(inv[4].terms().any(|(e, _)| e[2] > 0 || e[3] > 0));
    }

    /// Non-resonant frequencies: the resonant normal form is the Birkhoff normal form.
    #[test]
    fn non_resonant_is_birkhoff() {
        let v = Vars::new(&["Q1", "P1", "Q2", "P2"]).unwrap();
        let h = parse_mpoly(
            &v,
            "(Q1^2+P1^2)/2 - 3/14*(Q2^2+P2^2) + Q1*Q2^2 + Q1^4 + P1*Q2^3",
        )
        .unwrap();
        // (the lowest resonance 3 omega1 + 7 omega2 = 0 is of degree 10)
        let om = [Rat::from(1), "-3/7".parse().unwrap()];
        let b: ComplexNormalForm<Gauss> = normalize_real(&h, &om, &[], 8).unwrap();
        let hc = h.map_coeffs(|c| Gauss::from_rat(c.clone()));
        let omc: Vec<Gauss> = om.iter().map(|c| Gauss::from_rat(c.clone())).collect();
        let r = normalize_resonant(&hc, &omc, &[], 8, &Keep::Resonant).unwrap();
        assert_eq!(r.first_resonant_degree(), None);
        assert_eq!(r.birkhoff_part().unwrap().h, b.h);
        assert_eq!(r.generators, b.generators);
    }
}
