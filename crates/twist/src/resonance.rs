//! Stability at a resonance of two degrees of freedom, from the resonant normal form
//! (`kamnf_birkhoff::resonant_normal_form`), each verdict naming its theorem.
//!
//! Let `H2 = omega1 I1 + omega2 I2` be indefinite (`omega1 omega2 < 0`; a definite H2 is
//! Lyapunov stable by Dirichlet's theorem whatever the resonance) and `k = (k1, k2)` the
//! primitive resonance, `k . omega = 0`, of order `s = |k1| + |k2|`. In action-angle
//! variables the resonant normal form through degree s reads
//! `H2 + H4(I) + delta * prod_j I_j^{|k_j|/2} cos(k . phi + phase) + ...`, with
//! `delta = 2 |c| prod_j (2 c_j)^{|k_j|/2}` for the coefficient `c` of the resonant monomial
//! `M = prod_j z_j^{|k_j|}` in `x_j = Q_j + i P_j`, `y_j = Q_j - i P_j` and the multipliers
//! `c_j` of the normal coordinates (`|x_j|^2 = 2 c_j I_j`). The statements implemented
//! (Meyer, Hall & Offin, *Introduction to Hamiltonian Dynamical Systems and the N-Body
//! Problem*, 3rd ed., ch. 13, "Stability and KAM theory", the theorems of the 1:2 and 1:3
//! resonances; the original papers are cited with each):
//!
//! - **1:2** (`s = 3`; Markeev 1968, PMM 32; Alfriend 1970, Celest. Mech. 1): if the resonant
//!   cubic coefficient `delta != 0`, the equilibrium is **unstable**. If `delta = 0` the
//!   theorem does not apply: undecided.
//! - **1:3** (`s = 4`; Markeev 1968; Alfriend 1971, Celest. Mech. 4; Cabral & Meyer 1999,
//!   Nonlinearity 12): with `H4(I)` the non-resonant quartic part evaluated on the resonance
//!   direction `I* = (|k1|, |k2|)` (where `H2 = 0`; for the normal form
//!   `3 I1 - I2 + delta I1^{1/2} I2^{3/2} cos(...) + (A I1^2 + 2B I1 I2 + C I2^2)/2` this is
//!   `H4(1, 3) = (A + 6B + 9C)/2`), and `delta prod_j |k_j|^{|k_j|/2} = 3 sqrt(3) delta`:
//!   **stable** if `|H4(I*)| > 3 sqrt(3) |delta|` (i.e. `|A + 6B + 9C| > 6 sqrt(3) |delta|`),
//!   **unstable** if `|H4(I*)| < 3 sqrt(3) |delta|`; equality: undecided. Compared exactly as
//!   `H4(I*)^2` against `27 delta^2`.
//! - **1:1** (`s = 2`, indefinite: the 1:-1 resonance of a Hamiltonian Hopf bifurcation):
//!   no theorem is implemented here; undecided.
//! - **order `s >= 5`**: the normal form through degree 4 is a Birkhoff normal form, and
//!   Arnold's theorem (with D4, or the higher D_2k with 2k < s) decides as for non-resonant
//!   frequencies (`crate::verdict`): this module returns `None`.

use crate::verdict::{Status, Theorem, Verdict};
use kamnf_birkhoff::resonant_normal_form::resonant_monomial;
use kamnf_birkhoff::solve::ResonantPart;
use kamnf_poly::{Rat, Real, Ring, ToF64, DD};

/// Signs, exactly for exact numbers.
pub trait Sign: Ring + ToF64 + std::fmt::Display {
    fn sign(&self) -> i32;
    /// Whether the value is exact (no tolerance is needed).
    const EXACT: bool;
}
impl Sign for Rat {
    fn sign(&self) -> i32 {
        self.signum()
    }
    const EXACT: bool = true;
}
impl Sign for f64 {
    fn sign(&self) -> i32 {
        if *self > 0.0 {
            1
        } else if *self < 0.0 {
            -1
        } else {
            0
        }
    }
    const EXACT: bool = false;
}
impl Sign for DD {
    fn sign(&self) -> i32 {
        Sign::sign(&Real::to_f64(*self))
    }
    const EXACT: bool = false;
}

/// The quantities a resonance verdict rests on, for the output.
#[derive(Clone, Debug, PartialEq)]
pub struct ResonanceVerdict {
    pub verdict: Verdict,
    /// The primitive resonance.
    pub k: Vec<i64>,
    /// `delta^2` (exact where the normal form is) and `|delta|` in f64 (`None` for a detuned
    /// normal form, where no theorem is applied).
    pub delta_squared: Option<String>,
    pub delta: Option<f64>,
    /// `H4(I*)` on the resonance direction (1:3 only).
    pub h4_on_resonance: Option<String>,
}

/// The verdict at a resonance of order 2, 3 or 4 of two degrees of freedom with indefinite
/// H2, or `None` when another theorem decides (definite H2: Dirichlet; no resonance kept; a
/// resonance of order >= 5: Arnold's theorem through the Birkhoff part; a declared resonance
/// the frequencies do not have exactly). `digits`: the correct digits of a floating normal
/// form (ignored when exact); a floating comparison within `100 * 10^-digits` of equality
/// is undecided.
pub fn resonance_verdict<K: Sign>(
    omega: &[K],
    part: &ResonantPart<K>,
    digits: f64,
) -> Option<ResonanceVerdict> {
    let multipliers = &part.multipliers;
    if omega.len() != 2 || omega[0].sign() == omega[1].sign() {
        return None;
    }
    let (k, _) = part.invariants.as_ref()?;
    let s: i64 = k.iter().map(|x| x.abs()).sum();
    if s >= 5 {
        return None;
    }
    // the theorems need the exact resonance, not a nearby (detuned) one
    let kw = omega[0]
        .mul(&K::from_i64(k[0]))
        .add(&omega[1].mul(&K::from_i64(k[1])));
    let tol = 100.0
        * 10f64.powf(-digits)
        * s as f64
        * omega[0].to_f64().abs().max(omega[1].to_f64().abs());
    let exactly = if K::EXACT {
        kw.is_zero()
    } else {
        kw.to_f64().abs() <= tol
    };
    if !exactly {
        if !part.declared {
            return None;
        }
        return Some(ResonanceVerdict {
            verdict: Verdict::undecided(format!(
                    "undecided here: this is a detuned normal form (the declared resonance k = {k:?} has k . omega = {:e} != 0), which describes the dynamics near the resonance but is not a Birkhoff normal form past degree {}; the stability verdict of these frequencies is that of a run without --resonance",
                    kw.to_f64(),
                    s - 1
                )),
            k: k.clone(),
            delta_squared: None,
            delta: None,
            h4_on_resonance: None,
        });
    }
    let (re, im) = part
        .coefficient(&resonant_monomial(k))
        .unwrap_or((K::zero(), K::zero()));
    // delta^2 = 4 |c|^2 prod_j (2 c_j)^|k_j|
    let mut d2 = K::from_i64(4).mul(&re.mul(&re).add(&im.mul(&im)));
    for (kj, cj) in k.iter().zip(multipliers) {
        d2 = d2.mul(&K::from_i64(2).mul(cj).pow(kj.unsigned_abs() as u32));
    }
    let delta = d2.to_f64().abs().sqrt();
    let zero_within = |x: &K, scale: f64| -> bool {
        if K::EXACT {
            x.is_zero()
        } else {
            x.to_f64().abs() <= 100.0 * 10f64.powf(-digits) * scale
        }
    };
    let freq = format!("omega = ({}, {})", omega[0], omega[1]);
    let out = |verdict: Verdict, h4: Option<String>| {
        Some(ResonanceVerdict {
            verdict,
            k: k.clone(),
            delta_squared: Some(d2.to_string()),
            delta: Some(delta),
            h4_on_resonance: h4,
        })
    };
    match s {
        2 => out(
            Verdict::undecided(format!(
                    "undecided: {freq} is the 1:1 resonance with indefinite H2 (k = {k:?}, the 1:-1 resonance of a Hamiltonian Hopf bifurcation); no stability theorem for it is implemented"
                )),
            None,
        ),
        3 => {
            let biggest = part
                .terms
                .iter()
                .map(|t| t.2.to_f64().hypot(t.3.to_f64()))
                .fold(0.0f64, f64::max)
                .max(delta);
            if zero_within(&d2, biggest * biggest) {
                return out(
                    Verdict::undecided(format!(
                            "undecided: {freq} is the 1:2 resonance (k = {k:?}) with indefinite H2, but the resonant cubic coefficient delta vanishes{}, so {} does not apply",
                            if K::EXACT { "" } else { " to the accuracy" },
                            Theorem::Resonance12.name()
                        )),
                    None,
                );
            }
            out(
                Verdict {
                    status: Status::Unstable,
                    theorem: Some(Theorem::Resonance12),
                    uses_normal_form: true,
                    statement: format!(
                        "Lyapunov unstable by {}: {freq} is the 1:2 resonance (k = {k:?}) with indefinite H2, and the resonant cubic coefficient delta = {delta:.6e} != 0 (delta^2 = {d2})",
                        Theorem::Resonance12.name()
                    ),
                },
                None,
            )
        }
        _ => {
            // 1:3: H4 on I* = (|k1|, |k2|) against prod |k_j|^{|k_j|/2} delta
            let h4 = part.actions.get(4)?;
            let point = [K::from_i64(k[0].abs()), K::from_i64(k[1].abs())];
            let v = h4.terms().fold(K::zero(), |acc, (e, c)| {
                acc.add(&c.mul(&point[0].pow(e[0])).mul(&point[1].pow(e[1])))
            });
            let weight = k
                .iter()
                .fold(1i64, |acc, kj| acc * kj.abs().pow(kj.unsigned_abs() as u32));
            let lhs = v.mul(&v);
            let rhs = K::from_i64(weight).mul(&d2);
            let diff = lhs.sub(&rhs);
            let scale = lhs.to_f64().abs() + rhs.to_f64().abs();
            let amplitude = format!(
                "|H4(I*)| = {:.6e} on I* = ({}, {}) against {} |delta| = {:.6e} (H4(I*)^2 = {lhs} vs {weight} delta^2 = {rhs})",
                v.to_f64().abs(),
                k[0].abs(),
                k[1].abs(),
                if weight == 27 { "3 sqrt(3)".to_string() } else { format!("sqrt({weight})") },
                (weight as f64).sqrt() * delta
            );
            let h4_text = Some(v.to_string());
            if zero_within(&diff, scale) {
                return out(
                    Verdict::undecided(format!(
                            "undecided: {freq} is the 1:3 resonance (k = {k:?}) with indefinite H2 at the threshold of {}: {amplitude}",
                            Theorem::Resonance13.name()
                        )),
                    h4_text,
                );
            }
            let stable = diff.sign() > 0;
            out(
                Verdict {
                    status: if stable { Status::Stable } else { Status::Unstable },
                    theorem: Some(Theorem::Resonance13),
                    uses_normal_form: true,
                    statement: format!(
                        "Lyapunov {} by {}: {freq} is the 1:3 resonance (k = {k:?}) with indefinite H2, and {amplitude}: the non-resonant quartic part {} the resonant term",
                        if stable { "stable" } else { "unstable" },
                        Theorem::Resonance13.name(),
                        if stable { "dominates" } else { "is dominated by" }
                    ),
                },
                h4_text,
            )
        }
    }
}
