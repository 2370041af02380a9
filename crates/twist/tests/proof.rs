//! The proof object of step 4 of the proof of Theorem Th:KAMUWV: the checker accepts the
//! proof, rejects every corrupted claim (each kind) and every conclusion its claims do not
//! carry, and the object survives JSON.

use kamnf_poly::sturm::Bound;
use kamnf_poly::{Rat, Ring, UPoly};
use kamnf_twist::certificate::{Claim, Route, Shows, Subject};
use kamnf_twist::check::{all_verified, check, check_evidence, verify};
use kamnf_twist::prove::{conclude, root_count_evidence};
use kamnf_twist::{prove, Error, Evidence, Proof};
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
    // the conclusion records it, and may not count D10 among the pairs that suffice
    let c = &p.conclusion;
    assert_eq!(c.determinants, [4, 6]);
    assert_eq!(c.insufficient.len(), 1);
    assert!(c.statement.ends_with(
        " D4 with any one of D6, D8 suffices. D4 = D10 = 0 has 1 solution curve(s) over f1 > 1, so D10 alone would not do."
    ));
    let mut q = p.clone();
    let mut a = q.conclusion.insufficient.remove(0);
    for x in &mut a.cites {
        if let Shows::RootCount { count, .. } = &mut x.shows {
            *count = 0;
        }
    }
    q.conclusion.arguments.insert(2, a.clone());
    rederive(&mut q);
    assert!(q
        .conclusion
        .statement
        .contains("D4 with any one of D6, D8, D10 suffices"));
    assert_eq!(
        conclusion_error(&q),
        "claim 'R10.roots' counts 1 root(s) on (1, +inf), not the 0 on (1, +inf) cited"
    );
    // cited honestly (count 1) among the arguments: the argument needs 0
    let mut q = p.clone();
    let a = q.conclusion.insufficient.remove(0);
    q.conclusion.arguments.insert(2, a);
    rederive(&mut q);
    assert_eq!(
        conclusion_error(&q),
        "claim 'R10.roots' counts 1 root(s) on f1 > 1; the argument needs 0"
    );
}

/// The order-4 statement, word for word as `kamnf twist` and the report print it.
const STATEMENT_4: &str = "Verdict: for f1 > f2 > 0 and every mu, D4 and D6 never vanish together (claims D4.mu_coefficient.roots, R6.elimination, R6.roots), so the twist condition D_2k != 0 holds for k = 2 or 3 and the Arnold stability theorem gives Theorem Th:KAMUWV; D8 is not needed. The paper's route (D4, D6, D8; gcd of the two printed numerators, claims printed.gcd*, R6R8.gcd*) is verified too, and its printed numerators agree exactly with the engine (R6.paper, R8.paper). D4 with any one of D6, D8 suffices.";

#[test]
fn the_conclusion_is_data_and_its_statement_is_derived() {
    let c = &proof4().conclusion;
    assert_eq!(c.determinants, [4, 6]);
    assert_eq!(c.not_needed, [8]);
    let routes: Vec<(Route, Vec<u32>)> = c
        .arguments
        .iter()
        .map(|a| (a.route, a.determinants.clone()))
        .collect();
    assert_eq!(
        routes,
        [
            (Route::Pair, vec![4, 6]),
            (Route::Pair, vec![4, 8]),
            (Route::Paper, vec![4, 6, 8])
        ]
    );
    assert!(c.insufficient.is_empty());
    assert_eq!(c.statement, STATEMENT_4);
    assert_eq!(c.derive_statement(4), STATEMENT_4);
    let r6 = c.arguments[0]
        .cites
        .iter()
        .find(|x| x.claim == "R6.roots")
        .unwrap();
    assert_eq!(
        r6.shows,
        Shows::RootCount {
            subject: Subject::Eliminant(6),
            lo: Bound::Open(Rat::one()),
            hi: Bound::PosInf,
            count: 0
        }
    );
    assert_eq!(verify(proof4()).conclusion, Ok(()));
}

/// The conclusion's error for `q`, whose claims (apart from any added one) still check.
fn conclusion_error(q: &Proof) -> String {
    let r = verify(q);
    assert!(!r.holds());
    match r.conclusion {
        Err(Error::Conclusion(m)) => m,
        other => panic!("the conclusion was not rejected: {other:?}"),
    }
}

fn pair6(q: &mut Proof) -> &mut kamnf_twist::certificate::Argument {
    &mut q.conclusion.arguments[0]
}

fn rederive(q: &mut Proof) {
    q.conclusion.statement = q.conclusion.derive_statement(q.order);
}

#[test]
fn a_conclusion_its_claims_do_not_carry_is_rejected() {
    let p = proof4();
    // a claim's evidence changed: the argument rests on a claim that does not check
    let mut q = p.clone();
    let i = q
        .claims
        .iter()
        .position(|c| c.id == "R6.elimination")
        .unwrap();
    if let Evidence::Elimination { result, .. } = &mut q.claims[i].evidence {
        *result = result.add(&UPoly::one());
    }
    assert_eq!(
        conclusion_error(&q),
        "cites claim 'R6.elimination', which does not check"
    );
    // a link pointing to the wrong field: R6.roots "about R6's c1"
    let mut q = p.clone();
    let i = q.claims.iter().position(|c| c.id == "R6.roots").unwrap();
    q.claims[i].links[0].source_field = "c1".into();
    assert!(check(&q)[i].1.is_err());
    assert_eq!(
        conclusion_error(&q),
        "cites claim 'R6.roots', which does not check"
    );
    // citing a (verified) claim whose root count is not 0: (f1 - 2) has one root in f1 > 1
    let mut q = p.clone();
    let (ev, n) = root_count_evidence(
        &UPoly::from_ints(&[-2, 1]),
        Bound::Open(Rat::one()),
        Bound::PosInf,
    )
    .unwrap();
    assert_eq!(n, 1);
    q.claims
        .push(Claim::new("extra.roots", "f1 - 2 has a root in f1 > 1", ev));
    for c in &mut pair6(&mut q).cites {
        if c.claim == "R6.roots" {
            c.claim = "extra.roots".into();
            if let Shows::RootCount { count, .. } = &mut c.shows {
                *count = 1;
            }
        }
    }
    rederive(&mut q);
    assert!(q
        .conclusion
        .statement
        .contains("claims D4.mu_coefficient.roots, R6.elimination, extra.roots"));
    assert!(check(&q).iter().all(|(_, r)| r.is_ok()));
    assert_eq!(
        conclusion_error(&q),
        "claim 'extra.roots' counts 1 root(s) on f1 > 1; the argument needs 0"
    );
    // the same claim cited with the count the conclusion needs: the claim says otherwise
    let mut q2 = q.clone();
    for c in &mut pair6(&mut q2).cites {
        if let Shows::RootCount { count, .. } = &mut c.shows {
            *count = 0;
        }
    }
    assert!(conclusion_error(&q2).starts_with("claim 'extra.roots' counts 1 root(s)"));
    // "D8 alone suffices", statement and all
    let mut q = p.clone();
    q.conclusion.determinants = vec![8];
    q.conclusion.not_needed = vec![4, 6];
    q.conclusion.arguments[1].determinants = vec![8];
    rederive(&mut q);
    assert!(q.conclusion.statement.contains("D8 never vanish together"));
    assert!(conclusion_error(&q).starts_with("an argument about [D8] is not one"));
    // D8 claimed to be the whole argument of the D6 pair: the D8 claims are not about D6
    let mut q = p.clone();
    for c in &mut pair6(&mut q).cites {
        c.claim = c.claim.replace("R6.", "R8.");
    }
    rederive(&mut q);
    assert_eq!(
        conclusion_error(&q),
        "claim 'R8.elimination' does not substitute into all of D6 at f2 = 1"
    );
    // a missing claim
    let mut q = p.clone();
    pair6(&mut q).cites.last_mut().unwrap().claim = "R6.roots.gone".into();
    rederive(&mut q);
    assert_eq!(
        conclusion_error(&q),
        "cites the missing claim 'R6.roots.gone'"
    );
    // a needed claim left out (the elimination), statement re-derived
    let mut q = p.clone();
    pair6(&mut q).cites.retain(|c| c.claim != "R6.elimination");
    rederive(&mut q);
    assert!(conclusion_error(&q).contains("cites no elimination claim"));
    // the statement edited by hand
    let mut q = p.clone();
    q.conclusion.statement = q
        .conclusion
        .statement
        .replace("D8 is not needed", "D6 is not needed");
    assert_eq!(
        conclusion_error(&q),
        "the statement is not the one its data gives"
    );
    // "D6 is not needed" while D6 is used
    let mut q = p.clone();
    q.conclusion.not_needed = vec![6, 8];
    rederive(&mut q);
    assert_eq!(
        conclusion_error(&q),
        "D6 is said not to be needed, but it is used"
    );
    // a pair whose eliminant has no root recorded as insufficient
    let mut q = p.clone();
    let a = q.conclusion.arguments.remove(1);
    q.conclusion.insufficient.push(a);
    rederive(&mut q);
    assert_eq!(
        conclusion_error(&q),
        "claim 'R8.roots' counts 0 root(s) on f1 > 1; the argument needs at least 1"
    );
}

#[test]
fn the_conclusion_follows_what_the_root_counts_found() {
    let mu = [(4, 1), (6, 2), (8, 3)];
    // as found: both pairs, the paper's route
    let c = conclude(4, &mu, &[(6, 0), (8, 0)], Some((0, 0)));
    assert_eq!(c.statement, STATEMENT_4);
    // had R6 roots on f1 > 1: D4 with D8, and D6 is what is not needed
    let c = conclude(4, &mu, &[(6, 2), (8, 0)], Some((0, 0)));
    assert_eq!(c.determinants, [4, 8]);
    assert!(c.statement.starts_with(
        "Verdict: for f1 > f2 > 0 and every mu, D4 and D8 never vanish together (claims D4.mu_coefficient.roots, R8.elimination, R8.roots), so the twist condition D_2k != 0 holds for k = 2 or 4"
    ));
    assert!(c.statement.contains("; D6 is not needed."));
    assert!(c.statement.ends_with(
        " D4 with D8 suffices. D4 = D6 = 0 has 2 solution curve(s) over f1 > 1, so D6 alone would not do."
    ));
    assert!(!c.statement.contains("D4 and D6 never vanish together"));
    // both pairs fail but the gcds have no root: all three, nothing "not needed"
    let c = conclude(4, &mu, &[(6, 1), (8, 1)], Some((0, 0)));
    assert_eq!(c.determinants, [4, 6, 8]);
    assert!(c.statement.contains(
        "D4, D6 and D8 never vanish together (claims D4.mu_coefficient.roots, R6.elimination, R8.elimination, printed.gcd.roots, R6R8.gcd, R6R8.gcd.roots), so the twist condition D_2k != 0 holds for k = 2, 3 or 4 and the Arnold stability theorem gives Theorem Th:KAMUWV. The paper's route"
    ));
    // nothing holds: nothing is concluded, and the checker refuses it
    let c = conclude(4, &mu, &[(6, 1), (8, 1)], Some((1, 1)));
    assert!(c.determinants.is_empty() && c.arguments.is_empty());
    assert!(c
        .statement
        .starts_with("Not established: no argument shows that D4 .. D8 cannot all vanish"));
    assert!(c
        .statement
        .contains("The paper's route through D8 is not established."));
    let mut q = proof4().clone();
    q.conclusion = c;
    assert_eq!(conclusion_error(&q), "it establishes no twist condition");
}

#[test]
fn stored_bytes_round_trip_and_non_proofs_are_refused() {
    let p = proof4();
    let s = p.to_json();
    assert_eq!(s, p.to_json());
    assert!(s.ends_with("}\n"));
    assert_eq!(&Proof::from_json(&s).unwrap(), p);
    assert!(
        matches!(Proof::from_json("{not json"), Err(Error::NotAProof(m)) if m.starts_with("not JSON"))
    );
    assert!(
        matches!(Proof::from_json("{\"order\": 4}"), Err(Error::NotAProof(m)) if m.contains("missing field"))
    );
}

#[test]
fn hostile_numbers_are_refused_not_panics() {
    let c = conclude(u32::MAX, &[], &[], None);
    assert!(c.statement.contains("D4 .. D8589934590 cannot all vanish"));
    let mut q = proof4().clone();
    q.order = u32::MAX;
    q.conclusion = c;
    assert_eq!(conclusion_error(&q), "it establishes no twist condition");
    let mut q = proof4().clone();
    let i = q.claims.iter().position(|c| c.id == "R6.factored").unwrap();
    if let Evidence::Product { factors, .. } = &mut q.claims[i].evidence {
        factors[0].1 = u32::MAX;
    }
    assert_eq!(
        check_evidence(&q.claims[i].evidence),
        Err(Error::Evidence("a product of too high a degree".into()))
    );
}
