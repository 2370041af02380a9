//! Each check of `kamnf report`, run on its own: its verdict, its detail and what it derives;
//! and the checks that compare with the normal form fail on a wrong one.

use kamnf_paper::checks::{
    complex_route, direct_route, errata, normal_form, period_table, step_2, step_3, step_4,
    Derivation, Derived, Outcome, CHECKS,
};
use kamnf_paper::Error;
use std::sync::OnceLock;

/// The derivation after the normal-form check (computed once for this file).
fn with_normal_form() -> &'static Derivation {
    static D: OnceLock<Derivation> = OnceLock::new();
    D.get_or_init(|| {
        let mut d = Derivation::default();
        d.record(normal_form(&d).unwrap().derived.unwrap());
        d
    })
}

/// A derivation whose normal form has H8 negated: right up to order 6, wrong at order 8.
fn with_wrong_h8() -> Derivation {
    let mut nf = with_normal_form().normal_form.clone().unwrap();
    nf.h[4] = nf.h[4].neg();
    Derivation {
        normal_form: Some(nf),
        ..Derivation::default()
    }
}

fn no_value(o: &Outcome) -> bool {
    o.derived.is_none()
}

#[test]
fn the_checks_are_the_eight_steps_in_order() {
    let names: Vec<&str> = CHECKS.iter().map(|c| c.name).collect();
    assert_eq!(names.len(), 8);
    assert!(names[0].starts_with("normal form H2..H8"));
    assert!(names[3].starts_with("step 2:"));
    assert!(names[4].starts_with("step 3:"));
    assert!(names[5].starts_with("step 4:"));
    assert!(names[7].starts_with("errata:"));
}

#[test]
fn normal_form_check_derives_h2_to_h8_with_14_coefficients() {
    let o = normal_form(&Derivation::default()).unwrap();
    assert!(o.ok);
    assert_eq!(o.detail, "14 coefficients");
    let Some(Derived::NormalForm(nf)) = o.derived else {
        panic!("no normal form derived")
    };
    assert_eq!(nf.order, 4);
    assert_eq!(nf.h.len(), 5);
}

#[test]
fn direct_route_agrees_and_catches_a_wrong_normal_form() {
    let o = direct_route(with_normal_form()).unwrap();
    assert!(o.ok && no_value(&o));
    assert_eq!(o.detail, "exact equality of every coefficient");
    assert!(!direct_route(&with_wrong_h8()).unwrap().ok);
}

#[test]
fn complex_route_agrees_at_three_points_and_catches_a_wrong_normal_form() {
    let o = complex_route(with_normal_form()).unwrap();
    assert!(o.ok && no_value(&o));
    assert_eq!(
        o.detail,
        "at (f1, f2, mu) = (3, 1, 1/2), (5/2, 1, -2), (7, 3, 11/5)"
    );
    assert!(!complex_route(&with_wrong_h8()).unwrap().ok);
}

#[test]
fn steps_2_and_3_are_exact_identities() {
    for o in [
        step_2(&Derivation::default()).unwrap(),
        step_3(&Derivation::default()).unwrap(),
    ] {
        assert!(o.ok && no_value(&o));
        assert_eq!(o.detail, "exact identities");
    }
}

#[test]
fn step_4_verifies_all_40_claims() {
    let o = step_4(with_normal_form()).unwrap();
    assert!(o.ok);
    assert_eq!(
        o.detail,
        "40 of 40 claims verified by the independent checker"
    );
    let Some(Derived::Twist(t, v)) = o.derived else {
        panic!("no twist proof derived")
    };
    assert_eq!(v.len(), 40);
    assert_eq!(
        t.determinants.iter().map(|d| d.index).collect::<Vec<_>>(),
        [4, 6, 8]
    );
}

#[test]
fn checks_needing_the_normal_form_say_so_before_it_is_derived() {
    let e = step_4(&Derivation::default()).err().expect("an error");
    assert!(matches!(
        e,
        Error::Missing {
            needs: "the normal form",
            ..
        }
    ));
    assert!(e
        .to_string()
        .starts_with("the check 'step 4: twist determinants"));
    assert!(direct_route(&Derivation::default()).is_err());
    assert!(complex_route(&Derivation::default()).is_err());
}

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn period_check_observes_orders_close_to_4_6_8() {
    let o = period_table(&Derivation::default()).unwrap();
    assert!(o.ok);
    assert_eq!(
        o.detail,
        "r_4 = 3.989, r_6 = 5.987, r_8 = 7.985 at the smallest eps (double-double integration)"
    );
    let Some(Derived::PeriodTable(t)) = o.derived else {
        panic!("no table derived")
    };
    assert_eq!(t.orders, [4, 6, 8]);
    assert_eq!(t.rows.len(), 5);
}

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn errata_check_collects_24_confirmed_items() {
    let o = errata(&Derivation::default()).unwrap();
    assert!(o.ok);
    assert_eq!(o.detail, "24 items, each recomputed and explained");
    let Some(Derived::Errata(l)) = o.derived else {
        panic!("no errata derived")
    };
    assert_eq!(l.len(), 24);
    assert_eq!(l[0].item, "H4 (proof of Th:KAMUWV, step 3)");
    assert_eq!(l[23].item, "Prop. prop:SO2Rred, Gamma^- and its proof");
}
