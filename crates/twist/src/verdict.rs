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

use crate::determinants::Determinant;
use kamnf_birkhoff::user_hamiltonian::Resonance;
use kamnf_birkhoff::NormalForm;
use kamnf_poly::{Rat, Ring};

/// The theorem a verdict uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Theorem {
    /// Definite quadratic part: the energy is a Lyapunov function.
    Dirichlet,
    /// Indefinite, `D4 != 0`.
    Arnold,
    /// Indefinite, `D4 = ... = D_{2k-2} = 0`, `D_2k != 0`, k >= 3 (Moser; Meyer & Schmidt).
    ArnoldMoser,
}

impl Theorem {
    pub fn name(self) -> &'static str {
        match self {
            Theorem::Dirichlet => "Dirichlet's theorem",
            Theorem::Arnold => "Arnold's theorem (2 degrees of freedom)",
            Theorem::ArnoldMoser => {
                "Arnold's theorem with the first non-vanishing D_2k (Moser; Meyer & Schmidt)"
            }
        }
    }
    /// The short identifier of the JSON output.
    pub fn id(self) -> &'static str {
        match self {
            Theorem::Dirichlet => "dirichlet",
            Theorem::Arnold => "arnold",
            Theorem::ArnoldMoser => "arnold-moser",
        }
    }
}

/// What a verdict concludes. None of these theorems proves instability, so there is no
/// "unstable" here; a verdict that rests on an uncertified normal form is the caller's third
/// state (see `kamnf birkhoff`'s JSON `"status"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Lyapunov stable.
    Stable,
    /// Undecided at this order.
    Undecided,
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
        return Verdict {
            status: Status::Undecided,
            theorem: None,
            uses_normal_form: true,
            statement: format!(
                "undecided to order {}: omega1*omega2 < 0 (the quadratic part is indefinite) and {why}",
                2 * nf.order
            ),
        };
    };
    let d = &dets[first];
    let k = d.index / 2;
    let theorem = if k == 2 {
        Theorem::Arnold
    } else {
        Theorem::ArnoldMoser
    };
    let vanishing = if first == 0 {
        String::new()
    } else {
        format!(
            "{} = 0 and ",
            dets[..first]
                .iter()
                .map(|d| format!("D{}", d.index))
                .collect::<Vec<_>>()
                .join(" = ")
        )
    };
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
