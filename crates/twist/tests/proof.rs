//! The proof object of step 4 of the proof of Theorem Th:KAMUWV: the checker accepts the
//! proof, rejects every corrupted claim (each kind), and the object survives JSON.

use kamnf_poly::sturm::Bound;
use kamnf_poly::{Rat, Ring, UPoly};
use kamnf_twist::check::{all_verified, check, check_evidence};
use kamnf_twist::{prove, Evidence, Proof};
use std::sync::OnceLock;

fn proof4() -> &'static Proof {
    static P: OnceLock<Proof> = OnceLock::new();
    P.get_or_init(|| prove(4).unwrap().proof)
}

#[test]
fn every_claim_checks_at_order_4() {
    let p = proof4();
    for (id, r) in check(p) {
        assert!(r.is_ok(), "{id}: {r:?}");
    }
    assert!(all_verified(p));
    let kinds: std::collections::BTreeSet<&str> =
        p.claims.iter().map(|c| c.evidence.kind()).collect();
    assert_eq!(
        kinds.into_iter().collect::<Vec<_>>(),
        [
            "elimination",
            "gcd",
            "homogeneous",
            "modular_gcd",
            "product",
            "restriction",
            "root_count",
            "substitution"
        ]
    );
}

#[test]
fn order_3_suffices_and_order_2_is_refused() {
    let t = prove(3).unwrap();
    assert!(all_verified(&t.proof));
    assert!(t.proof.claims.iter().any(|c| c.id == "R6.roots"));
    assert!(!t
        .proof
        .claims
        .iter()
        .any(|c| c.id.starts_with("printed.gcd")));
    assert!(prove(2).is_err());
    assert!(prove(1).is_err());
    assert!(prove(99).is_err());
}

#[test]
fn json_round_trip() {
    let p = proof4();
    let s = serde_json::to_string(p).unwrap();
    let back: Proof = serde_json::from_str(&s).unwrap();
    assert_eq!(&back, p);
    assert!(all_verified(&back));
}

/// Corrupts one piece of evidence in a way its checker must notice.
fn corrupt(e: &mut Evidence) {
    let bump = |p: &mut UPoly| *p = p.add(&UPoly::one());
    match e {
        Evidence::Substitution { d, .. } => *d = d.add(&kamnf_poly::MPoly::one(d.vars())),
        Evidence::Homogeneous { degree, .. } => *degree += 1,
        Evidence::Restriction { mu_coeffs, .. } => bump(&mut mu_coeffs[0]),
        Evidence::Product { unit, .. } => *unit = unit.add(&Rat::one()),
        Evidence::Elimination { result, .. } => bump(result),
        Evidence::Gcd { u, .. } => bump(u),
        Evidence::RootCount { count, .. } => *count += 1,
        Evidence::ModularGcd { gcd_mod_p, .. } => gcd_mod_p[0] = (gcd_mod_p[0] + 1) % 1_000_003,
    }
}

#[test]
fn each_corrupted_claim_is_rejected() {
    let p = proof4();
    let mut seen = std::collections::BTreeSet::new();
    for i in 0..p.claims.len() {
        let kind = p.claims[i].evidence.kind();
        if !seen.insert(kind) {
            continue; // one claim of each kind (the whole list is slow in debug)
        }
        let mut q = p.clone();
        corrupt(&mut q.claims[i].evidence);
        let v = check(&q);
        assert!(
            v[i].1.is_err(),
            "corrupted {} ({kind}) accepted",
            p.claims[i].id
        );
        assert!(!all_verified(&q));
    }
    assert_eq!(seen.len(), 8);
}

#[test]
fn subtler_corruptions_are_rejected() {
    let p = proof4();
    let find = |id: &str| p.claims.iter().position(|c| c.id == id).unwrap();
    // a gcd that satisfies Bézout but does not divide: u, v from gcd 1 with a wrong claimed gcd
    let i = find("D4.coefficients.gcd");
    let mut q = p.clone();
    if let Evidence::Gcd { gcd, u, v, .. } = &mut q.claims[i].evidence {
        *gcd = gcd.mul(&UPoly::from_ints(&[3, 1]));
        *u = u.mul(&UPoly::from_ints(&[3, 1]));
        *v = v.mul(&UPoly::from_ints(&[3, 1]));
    }
    assert!(check(&q)[i].1.is_err());
    // a Sturm sequence with one entry changed
    let i = find("R6.roots");
    let mut q = p.clone();
    if let Evidence::RootCount { sturm, .. } = &mut q.claims[i].evidence {
        let k = sturm.len() - 2;
        sturm[k] = sturm[k].scale(&Rat::from(-1));
    }
    assert!(check(&q)[i].1.is_err());
    // the interval widened to include f1 = 1/2 .. : the count changes, so the claim fails
    let mut q = p.clone();
    if let Evidence::RootCount { lo, .. } = &mut q.claims[i].evidence {
        *lo = Bound::Open(Rat::from(-10));
    }
    assert!(check(&q)[i].1.is_err());
    // a bad prime
    let i = find("R6R8.gcd.mod1000003");
    let mut q = p.clone();
    if let Evidence::ModularGcd { prime, .. } = &mut q.claims[i].evidence {
        *prime = 1_000_001;
    }
    assert!(check(&q)[i].1.is_err());
    // a broken link: D6's restriction replaced by D8's
    let i = find("R6.elimination");
    let j = find("R8.elimination");
    let mut q = p.clone();
    q.claims[i].evidence = p.claims[j].evidence.clone();
    assert!(check_evidence(&q.claims[i].evidence).is_ok());
    assert!(
        check(&q)[i].1.is_err(),
        "the link to D6.f2=1 must catch the swap"
    );
    // duplicate ids
    let mut q = p.clone();
    q.claims.push(q.claims[0].clone());
    assert!(!all_verified(&q));
}

/// Order 5: what D10 adds (slow in debug: the eliminant R10 has degree 64).
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn order_5_d10_adds_no_new_information_on_the_region() {
    let p = prove(5).unwrap().proof;
    assert!(all_verified(&p));
    let claim = |id: &str| p.claims.iter().find(|c| c.id == id).unwrap();
    // D4 = D10 = 0 does have a solution curve over f1 > 1
    match &claim("R10.roots").evidence {
        Evidence::RootCount { count, .. } => assert_eq!(*count, 1),
        _ => panic!("kind"),
    }
    assert!(claim("R10.factored").statement.contains(
        "(f1 - 1)^12*(f1 + 1)^39*f1^5*(921*f1^6 + 2191*f1^5 - 36133*f1^4 - 103734*f1^3 - 36133*f1^2 + 2191*f1 + 921)"
    ));
    assert!(claim("R6..R10.gcd").statement.contains("the same"));
}
