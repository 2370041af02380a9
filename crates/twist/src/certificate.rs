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
    /// What the verified claims establish.
    pub conclusion: String,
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
