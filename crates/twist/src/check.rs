//! The checker: re-verifies every claim of a [`Proof`] by exact arithmetic from the object
//! alone. It uses only ring operations of `kamnf-poly` (addition, multiplication,
//! composition, derivative, evaluation) and [`crate::modular`]'s Z/p gcd for the modular
//! claims; in particular it re-derives no gcd, Sturm sequence or eliminant with the code that
//! found them ([`crate::prove`]): it checks identities that the stored data must satisfy.

use crate::certificate::{Claim, Evidence, Proof};
use crate::modular::{gcd_mod_p, rat_mod};
use kamnf_poly::sturm::Bound;
use kamnf_poly::{Field, MPoly, Rat, Ring, UPoly, Vars};

/// The verdict for one claim: its id and `Ok` or what failed.
pub type Verdict = (String, Result<(), String>);

/// Checks every claim, in order (links may only point to earlier claims).
pub fn check(proof: &Proof) -> Vec<Verdict> {
    let mut out = Vec::new();
    for (i, c) in proof.claims.iter().enumerate() {
        let r = check_evidence(&c.evidence).and_then(|()| check_links(c, &proof.claims[..i]));
        out.push((c.id.clone(), r));
    }
    out
}

/// Whether every claim checks and ids are unique.
pub fn all_verified(proof: &Proof) -> bool {
    let mut ids: Vec<&str> = proof.claims.iter().map(|c| c.id.as_str()).collect();
    ids.sort_unstable();
    let unique = ids.windows(2).all(|w| w[0] != w[1]);
    unique && !proof.claims.is_empty() && check(proof).iter().all(|(_, r)| r.is_ok())
}

fn check_links(c: &Claim, earlier: &[Claim]) -> Result<(), String> {
    for l in &c.links {
        let mine = c
            .evidence
            .field(&l.field)
            .ok_or_else(|| format!("link: no field '{}'", l.field))?;
        let src = earlier
            .iter()
            .find(|e| e.id == l.source)
            .ok_or_else(|| format!("link: no earlier claim '{}'", l.source))?;
        let theirs = src.evidence.field(&l.source_field).ok_or_else(|| {
            format!(
                "link: claim '{}' has no field '{}'",
                l.source, l.source_field
            )
        })?;
        if mine != theirs {
            return Err(format!(
                "link: {} differs from {}.{}",
                l.field, l.source, l.source_field
            ));
        }
    }
    Ok(())
}

fn fail(msg: &str) -> Result<(), String> {
    Err(msg.to_string())
}

/// Checks one piece of evidence.
pub fn check_evidence(e: &Evidence) -> Result<(), String> {
    match e {
        Evidence::Substitution {
            h,
            h_den,
            omega1,
            omega2,
            d,
            d_den,
        } => check_substitution(h, *h_den, omega1, omega2, d, *d_den),
        Evidence::Homogeneous { poly, degree } => {
            if poly.is_zero() {
                return fail("the zero polynomial");
            }
            match poly.terms().find(|(e, _)| e.iter().sum::<u32>() != *degree) {
                Some((e, _)) => Err(format!(
                    "a term of degree {} (exponents {e:?})",
                    e.iter().sum::<u32>()
                )),
                None => Ok(()),
            }
        }
        Evidence::Restriction { poly, mu_coeffs } => check_restriction(poly, mu_coeffs),
        Evidence::Product {
            poly,
            unit,
            factors,
        } => {
            let prod = factors
                .iter()
                .fold(UPoly::constant(unit.clone()), |acc, (f, e)| {
                    acc.mul(&f.pow(*e))
                });
            if prod == *poly {
                Ok(())
            } else {
                fail("the product differs from the polynomial")
            }
        }
        Evidence::Elimination {
            c0,
            c1,
            target,
            result,
        } => {
            if target.is_empty() || target.last().is_some_and(|t| t.is_zero()) {
                return fail("the target's leading mu-coefficient is zero");
            }
            let n = target.len() - 1;
            let mut acc = UPoly::zero();
            for (j, a) in target.iter().enumerate() {
                acc = acc.add(&a.mul(&c0.neg().pow(j as u32)).mul(&c1.pow((n - j) as u32)));
            }
            if acc == *result {
                Ok(())
            } else {
                fail("sum_j target[j] (-c0)^j c1^(n-j) differs from the result")
            }
        }
        Evidence::Gcd { a, b, gcd, u, v } => {
            if gcd.is_zero() {
                return fail("a zero gcd");
            }
            if u.mul(a).add(&v.mul(b)) != *gcd {
                return fail("u a + v b differs from the gcd (Bézout identity fails)");
            }
            if !divides(gcd, a) || !divides(gcd, b) {
                return fail("the gcd does not divide both polynomials");
            }
            Ok(())
        }
        Evidence::RootCount {
            poly,
            sturm,
            quotients,
            reduced,
            lo,
            hi,
            count,
        } => check_root_count(poly, sturm, quotients, reduced, lo, hi, *count),
        Evidence::ModularGcd {
            a,
            b,
            gcd,
            prime,
            gcd_mod_p: stored,
        } => {
            let g = gcd_mod_p(a, b, *prime)
                .ok_or_else(|| format!("{prime} is not a good prime for these polynomials"))?;
            if g.coeffs != *stored {
                return fail("the stored gcd mod p is not the gcd mod p");
            }
            let l = gcd.leading().inv().ok_or("a zero rational gcd")?;
            let monic: Option<Vec<u64>> = gcd
                .scale(&l)
                .coeffs()
                .iter()
                .map(|c| rat_mod(c, *prime))
                .collect();
            if monic.as_ref() != Some(stored) {
                return fail("the rational gcd, made monic, differs from the gcd mod p");
            }
            Ok(())
        }
    }
}

/// Whether `d != 0` divides `p`: checked by long division written out here (leading terms
/// only), not by the library's division.
fn divides(d: &UPoly, p: &UPoly) -> bool {
    let Some(dd) = d.degree() else {
        return p.is_zero();
    };
    let Some(li) = d.leading().inv() else {
        return false;
    };
    let mut r = p.clone();
    while let Some(rd) = r.degree() {
        if rd < dd {
            return false;
        }
        let c = r.leading().mul(&li);
        r = r.sub(&d.mul(&UPoly::monomial(c, rd - dd)));
    }
    true
}

fn factor_powers(v: &std::sync::Arc<Vars>, den: [u32; 2]) -> MPoly<Rat> {
    let f1 = MPoly::<Rat>::var(v, 0);
    let f2 = MPoly::<Rat>::var(v, 1);
    (&f1 + &f2).pow(den[0]).mul(&(&f1 - &f2).pow(den[1]))
}

fn check_substitution(
    h: &MPoly<Rat>,
    h_den: [u32; 2],
    omega1: &MPoly<Rat>,
    omega2: &MPoly<Rat>,
    d: &MPoly<Rat>,
    d_den: [u32; 2],
) -> Result<(), String> {
    let names = |p: &MPoly<Rat>| p.vars().names().to_vec();
    if names(h) != ["f1", "f2", "mu", "w1", "w2"] {
        return fail("H must be in the variables f1, f2, mu, w1, w2");
    }
    for p in [omega1, omega2, d] {
        if names(p) != ["f1", "f2", "mu"] {
            return fail("omega1, omega2 and D must be in the variables f1, f2, mu");
        }
    }
    let v = d.vars().clone();
    let x = |i| MPoly::<Rat>::var(&v, i);
    let images = [
        x(0),
        x(1),
        x(2),
        omega2.embed(&v).map_err(|e| e.to_string())?,
        omega1.embed(&v).map_err(|e| e.to_string())?,
    ];
    let lhs = h
        .compose(&images)
        .map_err(|e| e.to_string())?
        .mul(&factor_powers(&v, d_den));
    let rhs = d.mul(&factor_powers(&v, h_den));
    if lhs == rhs {
        Ok(())
    } else {
        fail("H(w1 = omega2, w2 = omega1) differs from D")
    }
}

fn check_restriction(poly: &MPoly<Rat>, mu_coeffs: &[UPoly]) -> Result<(), String> {
    if poly.vars().names() != ["f1", "f2", "mu"] {
        return fail("the polynomial must be in f1, f2, mu");
    }
    if mu_coeffs.last().is_none_or(|c| c.is_zero()) {
        return fail("the leading mu-coefficient is missing or zero");
    }
    let v = poly.vars().clone();
    let x = |i| MPoly::<Rat>::var(&v, i);
    let at = poly
        .compose(&[x(0), MPoly::one(&v), x(2)])
        .map_err(|e| e.to_string())?;
    let mut rebuilt = MPoly::zero(&v);
    for (j, c) in mu_coeffs.iter().enumerate() {
        let cf = c.to_mpoly(&v, 0).map_err(|e| e.to_string())?;
        rebuilt = rebuilt.add(&cf.mul(&x(2).pow(j as u32)));
    }
    if at == rebuilt {
        Ok(())
    } else {
        fail("poly(f1, 1, mu) differs from sum_j mu_coeffs[j] mu^j")
    }
}

fn sign(r: &Rat) -> i32 {
    if r.is_zero() {
        0
    } else {
        r.signum()
    }
}

fn sign_changes(signs: impl Iterator<Item = i32>) -> usize {
    let mut last = 0;
    let mut n = 0;
    for s in signs.filter(|&s| s != 0) {
        if last != 0 && s != last {
            n += 1;
        }
        last = s;
    }
    n
}

/// Sign changes of the sequence at a finite point or at ±∞.
fn v_at(seq: &[UPoly], b: &Bound) -> usize {
    match b {
        Bound::PosInf => sign_changes(seq.iter().map(|p| sign(&p.leading()))),
        Bound::NegInf => sign_changes(seq.iter().map(|p| {
            let s = sign(&p.leading());
            if p.degree().unwrap_or(0) % 2 == 1 {
                -s
            } else {
                s
            }
        })),
        Bound::Open(t) | Bound::Closed(t) => sign_changes(seq.iter().map(|p| sign(&p.eval(t)))),
    }
}

fn point(b: &Bound) -> Option<&Rat> {
    match b {
        Bound::Open(t) | Bound::Closed(t) => Some(t),
        _ => None,
    }
}

#[allow(clippy::too_many_arguments)]
fn check_root_count(
    poly: &UPoly,
    sturm: &[UPoly],
    quotients: &[UPoly],
    reduced: &[UPoly],
    lo: &Bound,
    hi: &Bound,
    count: usize,
) -> Result<(), String> {
    // The interval must be a non-empty (lo, hi) with lo < hi in the extended reals.
    let ok_interval = match (lo, hi) {
        (Bound::PosInf, _) | (_, Bound::NegInf) => false,
        (Bound::NegInf, _) | (_, Bound::PosInf) => true,
        _ => matches!((point(lo), point(hi)), (Some(a), Some(b)) if a < b),
    };
    if !ok_interval {
        return fail("an empty or degenerate interval");
    }
    if poly.is_zero() || sturm.first() != Some(poly) {
        return fail("the sequence must start with the (non-zero) polynomial");
    }
    let m = sturm.len() - 1;
    if poly.degree() > Some(0) && sturm.get(1) != Some(&poly.derivative()) {
        return fail("the second entry must be the derivative");
    }
    if quotients.len() != m || reduced.len() != sturm.len() {
        return fail("wrong number of quotients or reduced entries");
    }
    for k in 1..m {
        if sturm[k + 1].degree() >= sturm[k].degree() || sturm[k + 1].is_zero() {
            return fail("the degrees must decrease");
        }
        if sturm[k - 1].add(&sturm[k + 1]) != quotients[k - 1].mul(&sturm[k]) {
            return Err(format!(
                "Sturm relation {k} fails: p{} + p{} != q p{k}",
                k - 1,
                k + 1
            ));
        }
    }
    if m >= 1 && sturm[m - 1] != quotients[m - 1].mul(&sturm[m]) {
        return fail("the last entry does not divide the one before");
    }
    let g = &sturm[m];
    for (s, r) in sturm.iter().zip(reduced) {
        if r.mul(g) != *s {
            return fail("a reduced entry times the last entry differs from the Sturm entry");
        }
    }
    if !reduced[m].is_constant() || reduced[m].is_zero() {
        return fail("the last reduced entry must be a non-zero constant");
    }
    // V(lo) - V(hi) counts the distinct roots in (lo, hi]; then adjust the end points.
    let (va, vb) = (v_at(reduced, lo), v_at(reduced, hi));
    let mut n = va
        .checked_sub(vb)
        .ok_or("sign changes increase: not a Sturm sequence")? as i64;
    if let Bound::Closed(a) = lo {
        if poly.eval(a).is_zero() {
            n += 1;
        }
    }
    if let Bound::Open(b) = hi {
        if poly.eval(b).is_zero() {
            n -= 1;
        }
    }
    if n == count as i64 {
        Ok(())
    } else {
        Err(format!(
            "Sturm's theorem gives {n} roots, the claim says {count}"
        ))
    }
}
