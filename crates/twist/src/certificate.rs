//! The proof object of step 4 ("Twist condition") of the proof of Theorem Th:KAMUWV: every
//! claim with what is needed to check it by exact arithmetic, and nothing else.
//!
//! Polynomials in (f1, f2, mu) or (f1, f2, mu, w1, w2) are [`MPoly<Rat>`]; polynomials in f1
//! alone (after setting f2 = 1) are [`UPoly`] in the variable f1. [`crate::check`] re-verifies
//! an object of this type without using the code that built it.

use kamnf_poly::sturm::Bound;
use kamnf_poly::{MPoly, Rat, UPoly};
use serde::{Deserialize, Serialize};

/// The whole proof.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Proof {
    /// N: determinants D4 .. D_{2N}.
    pub order: u32,
    pub claims: Vec<Claim>,
    /// What the verified claims establish, as data the checker can hold to them.
    pub conclusion: Conclusion,
}

impl Proof {
    /// Reads a stored proof (`kamnf twist --proof`): `NotAProof` for bytes that are not JSON or
    /// not of this schema. Whether it holds is [`crate::check::verify`]'s business.
    pub fn from_json(text: &str) -> crate::error::Result<Proof> {
        let v: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| crate::Error::NotAProof(format!("not JSON ({e})")))?;
        serde_json::from_value(v)
            .map_err(|e| crate::Error::NotAProof(format!("not a proof object ({e})")))
    }
    /// The proof as pretty JSON with a trailing newline: the same bytes for the same proof.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

/// One claim: an identifier, the statement in words, its evidence, and links saying that some
/// polynomial of this claim is the same as one of an earlier claim (so the claims form one
/// argument about the same objects).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Claim {
    pub id: String,
    pub statement: String,
    pub evidence: Evidence,
    #[serde(default)]
    pub links: Vec<Link>,
}

/// `field` of this claim equals `source_field` of the earlier claim `source`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Link {
    pub field: String,
    pub source: String,
    pub source_field: String,
}

/// The evidence for a claim, one kind per way of checking. Fields that can be linked are
/// named in [`Evidence::fields`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Evidence {
    /// `D_{2k} = H_{2k}(w1 = omega2, w2 = omega1)`: with `H_{2k} = h / ((f1+f2)^a (f1-f2)^b)`
    /// (`h` in f1, f2, mu, w1, w2; `h_den = [a, b]`) and `D = d / ((f1+f2)^c (f1-f2)^e)`
    /// (`d_den = [c, e]`): `h(f1, f2, mu, omega2, omega1) (f1+f2)^c (f1-f2)^e = d (f1+f2)^a
    /// (f1-f2)^b`. Fields: `d`.
    Substitution {
        h: MPoly<Rat>,
        h_den: [u32; 2],
        omega1: MPoly<Rat>,
        omega2: MPoly<Rat>,
        d: MPoly<Rat>,
        d_den: [u32; 2],
    },
    /// Every term of `poly` (in f1, f2, mu) has total degree `degree`. Fields: `poly`.
    Homogeneous { poly: MPoly<Rat>, degree: u32 },
    /// `poly(f1, 1, mu) = sum_j mu_coeffs[j](f1) mu^j`, the last entry non-zero. Fields:
    /// `poly`, `mu^j`.
    Restriction {
        poly: MPoly<Rat>,
        mu_coeffs: Vec<UPoly>,
    },
    /// `poly = unit * prod factors[i].0 ^ factors[i].1`. Fields: `poly`, `factor^i`.
    Product {
        poly: UPoly,
        unit: Rat,
        factors: Vec<(UPoly, u32)>,
    },
    /// `result = sum_j target[j] (-c0)^j c1^(n-j)` with `n = len(target) - 1`: the numerator
    /// of `target(mu = -c0/c1)` times `c1^n`. Fields: `c0`, `c1`, `result`, `target^j`.
    Elimination {
        c0: UPoly,
        c1: UPoly,
        target: Vec<UPoly>,
        result: UPoly,
    },
    /// `u a + v b = gcd`, and `gcd` divides `a` and `b`: so `gcd` is the gcd up to a unit.
    /// Fields: `a`, `b`, `gcd`.
    Gcd {
        a: UPoly,
        b: UPoly,
        gcd: UPoly,
        u: UPoly,
        v: UPoly,
    },
    /// `poly` has exactly `count` distinct real roots in `lo ◁ x ◁ hi`, by Sturm's theorem:
    /// `sturm[0] = poly`, `sturm[1] = poly'`, `sturm[k-1] + sturm[k+1] = quotients[k-1] *
    /// sturm[k]`, `sturm[m-1] = quotients[m-1] * sturm[m]`, `sturm[k] = reduced[k] *
    /// sturm[m]` (so `reduced[m]` is a non-zero constant), and the sign changes of `reduced`
    /// at the ends give the count. Fields: `poly`.
    RootCount {
        poly: UPoly,
        sturm: Vec<UPoly>,
        quotients: Vec<UPoly>,
        reduced: Vec<UPoly>,
        lo: Bound,
        hi: Bound,
        count: usize,
    },
    /// Modulo the prime `prime` (good: it divides no denominator and neither leading
    /// coefficient), the monic gcd of `a` and `b` is `gcd_mod_p` (coefficients, lowest degree
    /// first) and equals the rational `gcd` made monic, reduced mod p. Fields: `a`, `b`, `gcd`.
    ModularGcd {
        a: UPoly,
        b: UPoly,
        gcd: UPoly,
        prime: u64,
        gcd_mod_p: Vec<u64>,
    },
}

/// What the proof concludes, as data: the arguments, the claims each rests on and what each
/// claim must show, so that [`crate::check`] can hold the conclusion to its claims (a free-text
/// conclusion could say anything). The region is always `f1 > f2 > 0`, which homogeneity turns
/// into `f1 > 1` at `f2 = 1`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Conclusion {
    /// The determinants (by index 2k) concluded never to vanish together on the region: the
    /// set of one of `arguments`; empty when nothing is established.
    pub determinants: Vec<u32>,
    /// Determinants of the paper's route (D4, D6, D8) that the conclusion does not use.
    pub not_needed: Vec<u32>,
    /// Each argument alone shows that its determinants never vanish together on the region.
    pub arguments: Vec<Argument>,
    /// Pairs (D4, D_n) whose eliminant has roots on the region: D4 with D_n alone does not do.
    pub insufficient: Vec<Argument>,
    /// The statement in words: [`Conclusion::derive_statement`] of the fields above.
    pub statement: String,
}

/// One argument: its route, the determinants it is about, and the claims it cites.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Argument {
    pub route: Route,
    pub determinants: Vec<u32>,
    pub cites: Vec<Citation>,
}

/// How an argument goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Route {
    /// `D4 = C1 mu + C0` with C1 free of roots, solved for mu and substituted into `D_n`: the
    /// eliminant `R_n` has no root (for `insufficient`: has roots).
    Pair,
    /// The paper's: D4 with two later determinants; the gcd of the printed numerators and that
    /// of the full eliminants have no root.
    Paper,
}

/// A claim an argument rests on, and what it must show.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Citation {
    pub claim: String,
    pub shows: Shows,
}

/// What a cited claim must show; each names the kind of evidence it needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Shows {
    /// `D_n = H_n(omega2, omega1)` (substitution; `H_n` has degree n/2 in the actions).
    Definition { n: u32 },
    /// The numerator of `D_n` is homogeneous, so setting f2 = 1 loses nothing for f2 > 0.
    Homogeneous { n: u32 },
    /// `D_n` at f2 = 1 has degree `mu_degree` in mu (restriction).
    Restriction { n: u32, mu_degree: usize },
    /// `R_n = C1^m D_n(f1, 1, -C0/C1)` from the restrictions of D4 and `D_n` (elimination).
    Elimination { n: u32 },
    /// The gcd of the eliminants `R_n`, n in `of` (gcd).
    EliminantGcd { of: Vec<u32> },
    /// `R_n = unit * (factors without roots on the region) * the paper's printed numerator`,
    /// the last factor (product).
    PrintedNumerator { n: u32 },
    /// The gcd of the printed numerators of `D_n`, n in `of` (gcd).
    PrintedGcd { of: Vec<u32> },
    /// `subject` has exactly `count` distinct roots in `lo ◁ f1 ◁ hi` (root_count).
    RootCount {
        subject: Subject,
        lo: Bound,
        hi: Bound,
        count: usize,
    },
}

/// The polynomial in f1 a root count is about.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Subject {
    /// C1, the mu-coefficient of D4 at f2 = 1.
    MuCoefficient,
    /// The eliminant `R_n`.
    Eliminant(u32),
    /// The gcd of the eliminants `R_n`, n in the list.
    EliminantGcd(Vec<u32>),
    /// The gcd of the printed numerators.
    PrintedGcd(Vec<u32>),
}

impl Shows {
    /// The evidence kind (as in [`Evidence::kind`]) this needs.
    pub fn kind(&self) -> &'static str {
        match self {
            Shows::Definition { .. } => "substitution",
            Shows::Homogeneous { .. } => "homogeneous",
            Shows::Restriction { .. } => "restriction",
            Shows::Elimination { .. } => "elimination",
            Shows::EliminantGcd { .. } | Shows::PrintedGcd { .. } => "gcd",
            Shows::PrintedNumerator { .. } => "product",
            Shows::RootCount { .. } => "root_count",
        }
    }
    /// Whether the statement names the claim: the steps of the argument, not the definitions
    /// it starts from.
    fn is_step(&self) -> bool {
        matches!(
            self,
            Shows::Elimination { .. } | Shows::EliminantGcd { .. } | Shows::RootCount { .. }
        )
    }
}

fn d_list(ns: &[u32], sep: &str) -> String {
    ns.iter()
        .map(|n| format!("D{n}"))
        .collect::<Vec<_>>()
        .join(sep)
}

/// "a, b or c".
fn or_list(items: &[String], last: &str) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., tail] => format!("{} {last} {tail}", init.join(", ")),
    }
}

fn claim_ids<'a>(a: &'a Argument, pick: impl Fn(&Shows) -> bool + 'a) -> Vec<&'a str> {
    a.cites
        .iter()
        .filter(|c| pick(&c.shows))
        .map(|c| c.claim.as_str())
        .collect()
}

impl Conclusion {
    /// The statement in words, a function of the data only (`order` is the proof's N): the
    /// checker re-derives it, so the words cannot say more than the data.
    pub fn derive_statement(&self, order: u32) -> String {
        let mut s = String::new();
        let main = self
            .arguments
            .iter()
            .find(|a| a.determinants == self.determinants);
        match main {
            Some(m) if !self.determinants.is_empty() => {
                let ks: Vec<String> = m.determinants.iter().map(|n| (n / 2).to_string()).collect();
                let dets: Vec<String> = m.determinants.iter().map(|n| format!("D{n}")).collect();
                s.push_str(&format!(
                    "Verdict: for f1 > f2 > 0 and every mu, {} never vanish together (claims {}), so the twist condition D_2k != 0 holds for k = {} and the Arnold stability theorem gives Theorem Th:KAMUWV",
                    or_list(&dets, "and"),
                    claim_ids(m, Shows::is_step).join(", "),
                    or_list(&ks, "or"),
                ));
                match self.not_needed.as_slice() {
                    [] => s.push('.'),
                    [one] => s.push_str(&format!("; D{one} is not needed.")),
                    many => s.push_str(&format!("; {} are not needed.", d_list(many, ", "))),
                }
            }
            _ => s.push_str(&format!(
                "Not established: no argument shows that D4 .. D{} cannot all vanish on f1 > f2 > 0, so the twist condition is not proved.",
                2 * u64::from(order)
            )),
        }
        let paper = self.arguments.iter().find(|a| a.route == Route::Paper);
        match paper {
            Some(p) => {
                let printed = claim_ids(p, |w| matches!(w, Shows::PrintedGcd { .. }));
                let full = claim_ids(p, |w| matches!(w, Shows::EliminantGcd { .. }));
                let gcds: Vec<String> = printed
                    .iter()
                    .chain(&full)
                    .map(|i| format!("{i}*"))
                    .collect();
                let how_many = p.determinants.len().saturating_sub(1);
                s.push_str(&format!(
                    " The paper's route ({}; gcd of the {} printed numerators, claims {}) is verified too, and its printed numerators agree exactly with the engine ({}).",
                    d_list(&p.determinants, ", "),
                    if how_many == 2 { "two".to_string() } else { how_many.to_string() },
                    gcds.join(", "),
                    claim_ids(p, |w| matches!(w, Shows::PrintedNumerator { .. })).join(", ")
                ));
            }
            None if order < 4 => s.push_str(" (The paper's route through D8 needs order 4.)"),
            None => s.push_str(" The paper's route through D8 is not established."),
        }
        let pairs: Vec<u32> = self
            .arguments
            .iter()
            .filter(|a| a.route == Route::Pair)
            .filter_map(|a| a.determinants.last().copied())
            .collect();
        if !pairs.is_empty() {
            let which = if pairs.len() == 1 { "" } else { "any one of " };
            s.push_str(&format!(
                " D4 with {which}{} suffices.",
                d_list(&pairs, ", ")
            ));
        }
        for a in &self.insufficient {
            for c in &a.cites {
                if let Shows::RootCount {
                    subject: Subject::Eliminant(n),
                    count,
                    ..
                } = &c.shows
                {
                    s.push_str(&format!(
                        " D4 = D{n} = 0 has {count} solution curve(s) over f1 > 1, so D{n} alone would not do."
                    ));
                }
            }
        }
        s
    }
}

/// The statement (what a reader is told), as stored.
impl std::fmt::Display for Conclusion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.statement)
    }
}

/// A polynomial a claim is about, for links.
#[derive(Clone, Debug, PartialEq)]
pub enum Value<'a> {
    Multi(&'a MPoly<Rat>),
    Uni(&'a UPoly),
}

fn indexed<'a>(
    field: &str,
    name: &str,
    list: impl Iterator<Item = &'a UPoly>,
) -> Option<Value<'a>> {
    let j: usize = field.strip_prefix(name)?.strip_prefix('^')?.parse().ok()?;
    list.into_iter().nth(j).map(Value::Uni)
}

impl Evidence {
    /// The kind, as serialized.
    pub fn kind(&self) -> &'static str {
        match self {
            Evidence::Substitution { .. } => "substitution",
            Evidence::Homogeneous { .. } => "homogeneous",
            Evidence::Restriction { .. } => "restriction",
            Evidence::Product { .. } => "product",
            Evidence::Elimination { .. } => "elimination",
            Evidence::Gcd { .. } => "gcd",
            Evidence::RootCount { .. } => "root_count",
            Evidence::ModularGcd { .. } => "modular_gcd",
        }
    }
    /// The polynomial called `field` (see each variant), if there is one.
    pub fn field(&self, field: &str) -> Option<Value<'_>> {
        match (self, field) {
            (Evidence::Substitution { d, .. }, "d") => Some(Value::Multi(d)),
            (Evidence::Homogeneous { poly, .. }, "poly") => Some(Value::Multi(poly)),
            (Evidence::Restriction { poly, .. }, "poly") => Some(Value::Multi(poly)),
            (Evidence::Restriction { mu_coeffs, .. }, f) => indexed(f, "mu", mu_coeffs.iter()),
            (Evidence::Product { poly, .. }, "poly") => Some(Value::Uni(poly)),
            (Evidence::Product { factors, .. }, f) => {
                indexed(f, "factor", factors.iter().map(|(p, _)| p))
            }
            (Evidence::Elimination { c0, .. }, "c0") => Some(Value::Uni(c0)),
            (Evidence::Elimination { c1, .. }, "c1") => Some(Value::Uni(c1)),
            (Evidence::Elimination { result, .. }, "result") => Some(Value::Uni(result)),
            (Evidence::Elimination { target, .. }, f) => indexed(f, "target", target.iter()),
            (Evidence::Gcd { a, .. } | Evidence::ModularGcd { a, .. }, "a") => Some(Value::Uni(a)),
            (Evidence::Gcd { b, .. } | Evidence::ModularGcd { b, .. }, "b") => Some(Value::Uni(b)),
            (Evidence::Gcd { gcd, .. } | Evidence::ModularGcd { gcd, .. }, "gcd") => {
                Some(Value::Uni(gcd))
            }
            (Evidence::RootCount { poly, .. }, "poly") => Some(Value::Uni(poly)),
            _ => None,
        }
    }
}

impl Claim {
    pub fn new(id: impl Into<String>, statement: impl Into<String>, evidence: Evidence) -> Claim {
        Claim {
            id: id.into(),
            statement: statement.into(),
            evidence,
            links: Vec::new(),
        }
    }
    /// Adds the link "`field` of this claim is `source_field` of claim `source`".
    pub fn link(mut self, field: &str, source: &str, source_field: &str) -> Claim {
        self.links.push(Link {
            field: field.into(),
            source: source.into(),
            source_field: source_field.into(),
        });
        self
    }
}
