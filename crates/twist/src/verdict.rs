//! Twist determinants of a user's normal form and the stability verdict they give, each
//! clause naming the theorem it uses.
//!
//! The twist determinants are those of [`crate::determinants`] (one convention everywhere:
//! `D_2k = H_2k(I1 = -omega[1], I2 = omega[0])` for `H2 = omega[0] I1 + omega[1] I2`, the
//! paper's `H_2k(omega2, omega1)`).
//!
//! **The theorems** (hypotheses as used here):
//!
//! - *Dirichlet (Lagrange–Dirichlet).* H is C^2 near an equilibrium at which its Hessian is
//!   definite. Then the equilibrium is Lyapunov stable, forwards and backwards in time: H is
//!   conserved and has a strict local minimum (or maximum) there, so its small sub- (super-)
//!   level sets are invariant neighbourhoods shrinking to the point; the energy is a Lyapunov
//!   function. Here the Hessian is `diag(a1, a1, a2, a2)`: definite exactly when `omega1`,
//!   `omega2` have the same sign. No normal form and no KAM argument is needed.
//! - *Arnold's theorem for two degrees of freedom* (V. I. Arnold, Russian Math. Surveys 18,
//!   1963), in the form of J. Moser (Lectures on Hamiltonian Systems, Mem. AMS 81, 1968) and
//!   K. R. Meyer & D. S. Schmidt (J. Differential Equations 62, 1986; also Meyer, Hall &
//!   Offin, Introduction to Hamiltonian Dynamical Systems and the N-Body Problem). Hypotheses:
//!   (i) H is real-analytic near an equilibrium of a 2-degree-of-freedom system whose
//!   linearisation has eigenvalues `+-i omega1, +-i omega2`, `omega1 omega2 != 0`; (ii) for
//!   some k >= 2 there are real-analytic symplectic coordinates in which
//!   `H = H2 + H4(I) + ... + H_2k(I) + O(|z|^{2k+1})`, each `H_2j` homogeneous of degree j in
//!   the actions (the Birkhoff normal form through degree 2k: it exists when there is no
//!   resonance `k1 omega1 + k2 omega2 = 0` with `0 < |k1| + |k2| <= 2k`, and more generally
//!   whenever no resonant term occurs, which is what the computation and
//!   [`crate::lie_certificate`] establish here); (iii) `D_4 = ... = D_{2k-2} = 0` and
//!   `D_2k != 0` (for k = 2: `D4 != 0`, Arnold's own condition). Conclusion: the equilibrium is
//!   Lyapunov stable. (By (iii) the frequency ratio varies along the energy levels near 0, so
//!   KAM tori fill most of each three-dimensional energy surface; being two-dimensional they
//!   bound invariant regions around 0.) It is used here when `omega1 omega2 < 0`, the case
//!   that Dirichlet's theorem does not cover.
//!
//! If every computed `D_2k` vanishes the verdict is "undecided to order 2N": a higher order
//! may decide, or the equilibrium may be unstable.
//!
//! For n >= 3 degrees of freedom, [`verdict_n`] (exact) and [`verdict_n_float`]: Dirichlet as
//! above, else invariant tori of large measure by the KAM theorem when Kolmogorov's or Arnold's
//! isoenergetic determinant of H4 is non-zero, which is *not* Lyapunov stability there.

use crate::determinants::Determinant;
use kamnf_birkhoff::user_hamiltonian::Resonance;
use kamnf_birkhoff::NormalForm;
use kamnf_poly::{Rat, Ring, ToF64};

/// The theorem a verdict uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Theorem {
    /// Definite quadratic part: the energy is a Lyapunov function.
    Dirichlet,
    /// Indefinite, `D4 != 0`.
    Arnold,
    /// Indefinite, `D4 = ... = D_{2k-2} = 0`, `D_2k != 0`, k >= 3 (Moser; Meyer & Schmidt).
    ArnoldMoser,
    /// The 1:2 resonance: unstable when the resonant cubic coefficient is non-zero
    /// ([`crate::resonance`]).
    Resonance12,
    /// The 1:3 resonance: the resonant quartic coefficient against the non-resonant quartic
    /// part ([`crate::resonance`]).
    Resonance13,
}

impl Theorem {
    pub fn name(self) -> &'static str {
        match self {
            Theorem::Dirichlet => "Dirichlet's theorem",
            Theorem::Arnold => "Arnold's theorem (2 degrees of freedom)",
            Theorem::ArnoldMoser => {
                "Arnold's theorem with the first non-vanishing D_2k (Moser; Meyer & Schmidt)"
            }
            Theorem::Resonance12 => {
                "the theorem of the 1:2 resonance (Markeev 1968; Alfriend 1970)"
            }
            Theorem::Resonance13 => {
                "the theorem of the 1:3 resonance (Markeev 1968; Alfriend 1971; Cabral & Meyer 1999)"
            }
        }
    }
    /// The short identifier of the JSON output.
    pub fn id(self) -> &'static str {
        match self {
            Theorem::Dirichlet => "dirichlet",
            Theorem::Arnold => "arnold",
            Theorem::ArnoldMoser => "arnold-moser",
            Theorem::Resonance12 => "resonance-1:2",
            Theorem::Resonance13 => "resonance-1:3",
        }
    }
}

/// The theorem of a verdict decided by the determinant `indices[first]` (Arnold's for D4, its
/// higher-order form past it), and the clause naming the vanishing ones before it.
fn decisive(indices: &[u32], first: usize, sep: &str, tail: &str) -> (Theorem, String) {
    let theorem = if indices[first] == 4 {
        Theorem::Arnold
    } else {
        Theorem::ArnoldMoser
    };
    let vanishing = if first == 0 {
        String::new()
    } else {
        let names: Vec<String> = indices[..first].iter().map(|i| format!("D{i}")).collect();
        format!("{}{tail}", names.join(sep))
    };
    (theorem, vanishing)
}

/// The verdict for one degree of freedom: `H2 = omega I` with `omega != 0` is definite, so
/// Dirichlet's theorem applies whatever the higher terms (the energy is a Lyapunov function).
pub fn verdict_one_dof(omega: f64) -> Verdict {
    let kind = if omega > 0.0 { "minimum" } else { "maximum" };
    Verdict {
        status: Status::Stable,
        theorem: Some(Theorem::Dirichlet),
        uses_normal_form: false,
        statement: format!(
            "Lyapunov stable by {}: one degree of freedom with omega != 0, so the quadratic part is definite, 0 is a strict local {kind} of H and the energy is a Lyapunov function",
            Theorem::Dirichlet.name()
        ),
    }
}

/// A floating twist determinant: its value, and whether it is distinguishable from 0 at the
/// normal form's certified accuracy.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatTwist {
    pub index: u32,
    pub value: f64,
    /// `sum |c_e| |omega2|^e1 |omega1|^e2` over the terms of H_2k: every error in the value is
    /// at most the coefficients' relative error times this.
    pub magnitude: f64,
    pub nonzero: bool,
}

/// `D_4, ..., D_2N` of a floating 2-DOF normal form whose coefficients carry `digits` correct
/// significant digits (relative to the largest coefficient of each part): `D_2k` counts as
/// non-zero only when `|D_2k|` exceeds `10^-digits` times its magnitude (a hundredfold margin
/// is added, so that a determinant at the accuracy floor is never called non-zero).
pub fn float_twists<R: Ring + ToF64>(
    nf: &NormalForm<R>,
    digits: f64,
) -> crate::error::Result<Vec<FloatTwist>> {
    let dets = crate::determinants::determinants(nf)?;
    let (w1, w2) = (nf.omega[0].to_f64().abs(), nf.omega[1].to_f64().abs());
    Ok(dets
        .iter()
        .zip(nf.h.iter().skip(2))
        .map(|(d, h)| {
            let largest = h
                .terms()
                .map(|(_, c)| c.to_f64().abs())
                .fold(0.0f64, f64::max);
            let magnitude = largest
                * h.terms()
                    .map(|(e, _)| w2.powi(e[0] as i32) * w1.powi(e[1] as i32))
                    .sum::<f64>();
            let value = d.d.to_f64();
            FloatTwist {
                index: d.index,
                value,
                magnitude,
                nonzero: value.abs() > 100.0 * 10f64.powf(-digits) * magnitude,
            }
        })
        .collect())
}

/// [`verdict`] for a floating 2-DOF normal form, with the determinants of [`float_twists`];
/// `resonance` says why the normal form through the decisive degree exists (the smallest
/// divisor met).
pub fn verdict_float<R: Ring + ToF64>(
    nf: &NormalForm<R>,
    dets: &[FloatTwist],
    digits: f64,
    resonance: &str,
) -> Verdict {
    let (o1, o2) = (nf.omega[0].to_f64(), nf.omega[1].to_f64());
    if (o1 > 0.0) == (o2 > 0.0) {
        let kind = if o1 > 0.0 { "minimum" } else { "maximum" };
        return Verdict {
            status: Status::Stable,
            theorem: Some(Theorem::Dirichlet),
            uses_normal_form: false,
            statement: format!(
                "Lyapunov stable by {}: omega1 = {o1:e} and omega2 = {o2:e} have the same sign, so the quadratic part is definite, 0 is a strict local {kind} of H and the energy is a Lyapunov function; no KAM argument is needed",
                Theorem::Dirichlet.name()
            ),
        };
    }
    let Some(first) = dets.iter().position(|d| d.nonzero) else {
        return Verdict::undecided(format!(
                "undecided to order {}: omega1*omega2 < 0 and no twist determinant is distinguishable from 0 at {digits:.1} digits{}",
                2 * nf.order,
                if dets.is_empty() { " (none is computed at order 1)" } else { "" }
            ));
    };
    let d = &dets[first];
    let indices: Vec<u32> = dets.iter().map(|d| d.index).collect();
    let (theorem, vanishing) = decisive(&indices, first, ", ", " vanish to the accuracy and ");
    Verdict {
        status: Status::Stable,
        theorem: Some(theorem),
        uses_normal_form: true,
        statement: format!(
            "Lyapunov stable by {}: omega1*omega2 < 0, the normal form through H{} is a function of I1, I2 ({resonance}), and {vanishing}D{} = {:e} != 0 (its error bound at {digits:.1} digits is {:.1e})",
            theorem.name(),
            d.index,
            d.index,
            d.value,
            10f64.powf(-digits) * d.magnitude
        ),
    }
}

/// What a verdict concludes. Only the theorems at resonance ([`crate::resonance`]) prove
/// instability; a verdict that rests on an uncertified normal form is the caller's further
/// state (see `kamnf birkhoff`'s JSON `"status"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Lyapunov stable.
    Stable,
    /// Undecided at this order.
    Undecided,
    /// Lyapunov unstable.
    Unstable,
}

impl Status {
    /// The JSON value.
    pub fn id(self) -> &'static str {
        match self {
            Status::Stable => "stable",
            Status::Undecided => "undecided",
            Status::Unstable => "unstable",
        }
    }
}

/// The verdict on the equilibrium 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Verdict {
    pub status: Status,
    pub theorem: Option<Theorem>,
    /// Whether the verdict rests on the normal form, hence on its certificate (Arnold: yes;
    /// Dirichlet: no).
    pub uses_normal_form: bool,
    /// One line: the conclusion, the theorem, and the hypotheses as they hold here.
    pub statement: String,
}

impl Verdict {
    /// No theorem applies; the statement says why (a verdict read off the normal form).
    pub fn undecided(statement: String) -> Verdict {
        Verdict {
            status: Status::Undecided,
            theorem: None,
            uses_normal_form: true,
            statement,
        }
    }
}

/// The verdict for a 2-degree-of-freedom normal form through H_2N with its determinants
/// (from [`crate::determinants::determinants`]).
pub fn verdict(nf: &NormalForm<Rat>, dets: &[Determinant<Rat>]) -> Verdict {
    let (o1, o2) = (&nf.omega[0], &nf.omega[1]);
    if o1.signum() == o2.signum() {
        let kind = if o1.signum() > 0 {
            "minimum"
        } else {
            "maximum"
        };
        return Verdict {
            status: Status::Stable,
            theorem: Some(Theorem::Dirichlet),
            uses_normal_form: false,
            statement: format!(
                "Lyapunov stable by {}: omega1 = {o1} and omega2 = {o2} have the same sign, so the quadratic part is definite, 0 is a strict local {kind} of H and the energy is a Lyapunov function; no KAM argument is needed (the D_2k are not used)",
                Theorem::Dirichlet.name()
            ),
        };
    }
    let Some(first) = dets.iter().position(|d| !d.d.is_zero()) else {
        let why = if dets.is_empty() {
            "no twist determinant is computed at order 1 (try --order 2 or more)".to_string()
        } else {
            format!(
                "{} = 0, so neither Arnold's theorem nor its higher-order form applies (a larger --order may decide)",
                dets.iter()
                    .map(|d| format!("D{}", d.index))
                    .collect::<Vec<_>>()
                    .join(" = ")
            )
        };
        return Verdict::undecided(format!(
            "undecided to order {}: omega1*omega2 < 0 (the quadratic part is indefinite) and {why}",
            2 * nf.order
        ));
    };
    let d = &dets[first];
    let indices: Vec<u32> = dets.iter().map(|d| d.index).collect();
    let (theorem, vanishing) = decisive(&indices, first, " = ", " = 0 and ");
    Verdict {
        status: Status::Stable,
        theorem: Some(theorem),
        uses_normal_form: true,
        statement: format!(
            "Lyapunov stable by {}: omega1*omega2 < 0, the normal form through H{} is a function of I1, I2 ({}), and {vanishing}D{} = {} != 0",
            theorem.name(),
            d.index,
            resonance_clause(&Resonance::lowest(o1, o2), d.index, 2 * nf.order),
            d.index,
            d.d
        ),
    }
}

/// Why the normal form through degree `degree` exists: no resonance of that order, or a
/// resonance whose terms do not occur (through `computed`, the degree actually normalised).
pub fn resonance_clause(r: &Resonance, degree: u32, computed: u32) -> String {
    if r.order_at_most(degree) {
        format!(
            "the resonance {} has order {} <= {degree}, but no resonant term occurs through degree {computed}",
            r.relation(),
            r.order()
        )
    } else {
        format!(
            "no resonance of order <= {degree}: the lowest is {} of order {}",
            r.relation(),
            r.order()
        )
    }
}

/// Which determinant of H4 a KAM verdict for n >= 3 degrees of freedom rests on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Nondegeneracy {
    /// Arnold's `det [[H4'', omega], [omega^T, 0]] != 0` (tori on each energy level).
    Isoenergetic,
    /// Kolmogorov's `det H4'' != 0`.
    Kolmogorov,
}

impl Nondegeneracy {
    pub fn name(self) -> &'static str {
        match self {
            Nondegeneracy::Isoenergetic => {
                "Arnold's isoenergetic determinant det[[d2H4/dI2, omega], [omega^T, 0]]"
            }
            Nondegeneracy::Kolmogorov => "Kolmogorov's determinant det(d2H4/dI2)",
        }
    }
    pub fn id(self) -> &'static str {
        match self {
            Nondegeneracy::Isoenergetic => "isoenergetic",
            Nondegeneracy::Kolmogorov => "kolmogorov",
        }
    }
}

/// What a verdict for n degrees of freedom concludes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conclusion {
    /// Lyapunov stable (Dirichlet: definite H2).
    Stable,
    /// Invariant tori of large measure near the equilibrium (KAM); NOT Lyapunov stability for
    /// n >= 3.
    InvariantTori,
    /// Neither theorem applies at this order.
    Undecided,
}

/// The verdict on the equilibrium 0 of an n-degree-of-freedom system, n >= 3.
#[derive(Clone, Debug, PartialEq)]
pub struct VerdictN {
    pub conclusion: Conclusion,
    /// `Some(Theorem::Dirichlet)` for the definite case; `None` otherwise (see `nondegeneracy`).
    pub theorem: Option<Theorem>,
    /// The determinant a KAM verdict rests on.
    pub nondegeneracy: Option<Nondegeneracy>,
    /// The two determinants as printed (`None` when not computed: Dirichlet, or order 1).
    pub isoenergetic: Option<String>,
    pub kolmogorov: Option<String>,
    /// Whether the verdict rests on the normal form (hence on its certificate).
    pub uses_normal_form: bool,
    pub statement: String,
}

/// The clause every KAM verdict for n >= 3 carries.
pub const NOT_LYAPUNOV: &str =
    "this is NOT Lyapunov stability for n >= 3 (Arnold diffusion is not excluded)";

/// The verdict for a normal form of n >= 3 degrees of freedom (exact).
///
/// **The theorems.** *Dirichlet* as in the module documentation: all `omega_j` of one sign
/// make H2 definite and 0 Lyapunov stable, for any n. *KAM near an elliptic equilibrium*
/// (V. I. Arnold 1963; Arnold, Kozlov & Neishtadt, *Mathematical Aspects of Classical and
/// Celestial Mechanics*, sec. 6.3; Meyer, Hall & Offin): if H is real-analytic, in Birkhoff
/// normal form `omega . I + H4(I) + O(|z|^5)` (no resonant term through degree 4, which the
/// computation and its certificate establish), and Kolmogorov's `det(d^2 H4/dI^2)` or Arnold's
/// isoenergetic determinant is non-zero, then every neighbourhood of 0 contains invariant
/// n-tori filling a set whose relative measure tends to 1. For n >= 3 the tori (of dimension
/// n in a (2n-1)-dimensional energy level) do not separate it, so this is not Lyapunov
/// stability.
pub fn verdict_n(nf: &NormalForm<Rat>) -> crate::error::Result<VerdictN> {
    let (iso, kol) = if nf.order >= 2 {
        (
            Some(crate::determinants::isoenergetic(&nf.h[2], &nf.omega)?),
            Some(crate::determinants::kolmogorov(&nf.h[2])?),
        )
    } else {
        (None, None)
    };
    let signs: Vec<i32> = nf.omega.iter().map(|o| o.signum()).collect();
    decide(
        nf,
        &signs,
        iso.as_ref().map(|d| (!d.is_zero(), d.to_string())),
        kol.as_ref().map(|d| (!d.is_zero(), d.to_string())),
        "",
    )
}

/// [`verdict_n`] in floating point: a determinant counts as non-zero only when it exceeds its
/// rounding bound ([`crate::determinants::FloatDeterminant::rounding_bound`]) for entries of
/// relative error `entry_rel_error` (the caller's, from the certified digits of the normal
/// form) and arithmetic of unit roundoff `unit_roundoff`.
pub fn verdict_n_float<R: Ring + kamnf_poly::ToF64>(
    nf: &NormalForm<R>,
    entry_rel_error: f64,
    unit_roundoff: f64,
) -> crate::error::Result<VerdictN> {
    let show = |d: &crate::determinants::FloatDeterminant<R>| {
        (
            d.is_nonzero(entry_rel_error, unit_roundoff),
            format!(
                "{:e} (+- {:.1e})",
                d.value.to_f64(),
                d.rounding_bound(entry_rel_error, unit_roundoff)
            ),
        )
    };
    let (iso, kol) = if nf.order >= 2 {
        (
            Some(show(&crate::determinants::isoenergetic_float(
                &nf.h[2], &nf.omega,
            )?)),
            Some(show(&crate::determinants::kolmogorov_float(&nf.h[2])?)),
        )
    } else {
        (None, None)
    };
    let signs: Vec<i32> = nf
        .omega
        .iter()
        .map(|o| {
            let x = o.to_f64();
            if x > 0.0 {
                1
            } else if x < 0.0 {
                -1
            } else {
                0
            }
        })
        .collect();
    decide(
        nf,
        &signs,
        iso,
        kol,
        &format!(" (entries to relative error {entry_rel_error:.1e})"),
    )
}

/// The common decision: `iso`, `kol` are (non-zero?, printed value).
fn decide<R: Ring>(
    nf: &NormalForm<R>,
    signs: &[i32],
    iso: Option<(bool, String)>,
    kol: Option<(bool, String)>,
    precision: &str,
) -> crate::error::Result<VerdictN> {
    let n = nf.omega.len();
    if n < 3 {
        return Err(crate::Error::Unexpected(format!(
            "the n-degree-of-freedom verdict is for n >= 3, not {n} (use verdict for 2)"
        )));
    }
    if let Some(j) = signs.iter().position(|&s| s == 0) {
        return Err(crate::Error::Unexpected(format!(
            "omega{} = 0: not an elliptic equilibrium with non-zero frequencies",
            j + 1
        )));
    }
    if signs.iter().all(|&s| s == signs[0]) {
        let kind = if signs[0] > 0 { "minimum" } else { "maximum" };
        return Ok(VerdictN {
            conclusion: Conclusion::Stable,
            theorem: Some(Theorem::Dirichlet),
            nondegeneracy: None,
            isoenergetic: None,
            kolmogorov: None,
            uses_normal_form: false,
            statement: format!(
                "Lyapunov stable by {}: the {n} frequencies omega_j have one sign, so the quadratic part is definite, 0 is a strict local {kind} of H and the energy is a Lyapunov function; no KAM argument is needed",
                Theorem::Dirichlet.name()
            ),
        });
    }
    let (iso_s, kol_s) = (
        iso.as_ref().map(|x| x.1.clone()),
        kol.as_ref().map(|x| x.1.clone()),
    );
    let which = match (&iso, &kol) {
        (Some((true, _)), _) => Some(Nondegeneracy::Isoenergetic),
        (_, Some((true, _))) => Some(Nondegeneracy::Kolmogorov),
        _ => None,
    };
    let values = match (&iso_s, &kol_s) {
        (Some(i), Some(k)) => {
            format!("isoenergetic determinant = {i}, Kolmogorov determinant = {k}{precision}")
        }
        _ => String::new(),
    };
    let statement = match which {
        Some(d) => format!(
            "invariant tori of large measure near the equilibrium (KAM: Arnold 1963; Arnold, Kozlov & Neishtadt sec. 6.3): the frequencies have mixed signs (H2 indefinite), the normal form through H4 is a function of the actions, and {} != 0 ({values}); {NOT_LYAPUNOV}",
            d.name()
        ),
        None if nf.order < 2 => format!(
            "undecided: the frequencies have mixed signs (H2 indefinite) and no H4 is computed at order {} (ask for order 2 or more)",
            nf.order
        ),
        None => format!(
            "undecided to order {}: the frequencies have mixed signs (H2 indefinite) and neither determinant of H4 is shown non-zero ({values})",
            2 * nf.order
        ),
    };
    Ok(VerdictN {
        conclusion: if which.is_some() {
            Conclusion::InvariantTori
        } else {
            Conclusion::Undecided
        },
        theorem: None,
        nondegeneracy: which,
        isoenergetic: iso_s,
        kolmogorov: kol_s,
        uses_normal_form: true,
        statement,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::determinants::determinants;
    use kamnf_birkhoff::normal_form::Generators;
    use kamnf_birkhoff::user_hamiltonian::action_vars;
    use kamnf_poly::parse::parse_mpoly;
    use kamnf_poly::MPoly;

    pub(crate) fn nf(o1: &str, o2: &str, parts: &[&str]) -> NormalForm<Rat> {
        let v = action_vars();
        let mut h = vec![MPoly::zero(&v)];
        h.extend(parts.iter().map(|p| parse_mpoly(&v, p).unwrap()));
        NormalForm {
            order: parts.len() as u32,
            omega: vec![o1.parse().unwrap(), o2.parse().unwrap()],
            actions: v,
            h,
            generators: Generators::None,
        }
    }

    fn twist_determinants(n: &NormalForm<Rat>) -> Vec<Determinant<Rat>> {
        determinants(n).unwrap()
    }

    #[test]
    fn verdicts_name_their_theorem() {
        let v = verdict(&nf("1", "2", &["I1 + 2*I2", "0"]), &[]);
        assert_eq!(v.theorem, Some(Theorem::Dirichlet));
        assert!(
            v.status == Status::Stable && !v.uses_normal_form && v.statement.contains("minimum")
        );
        let v = verdict(&nf("-1", "-2", &["-I1 - 2*I2"]), &[]);
        assert!(v.statement.contains("maximum"));
        let n = nf("1", "-1", &["I1 - I2", "I1*I2 - I1^2", "I1^3"]);
        let v = verdict(&n, &twist_determinants(&n));
        assert_eq!(v.theorem, Some(Theorem::ArnoldMoser));
        assert!(
            v.statement.contains("D4 = 0 and D6 = 1 != 0"),
            "{}",
            v.statement
        );
        assert!(v.statement.contains("omega1 + omega2 = 0 has order 2 <= 6"));
        let n = nf("1", "-2", &["I1 - 2*I2", "I1^2"]);
        let v = verdict(&n, &twist_determinants(&n));
        assert_eq!(v.theorem, Some(Theorem::Arnold));
        assert!(v.statement.ends_with("D4 = 4 != 0"), "{}", v.statement);
        let n = nf("1", "-2", &["I1 - 2*I2", "(I1 - 2*I2)*I1", "0"]);
        let v = verdict(&n, &twist_determinants(&n));
        assert!(v.status == Status::Undecided && v.theorem.is_none());
        assert!(v.statement.starts_with("undecided to order 6"));
        assert!(v.statement.contains("D4 = D6 = 0"));
    }
}
