//! A user's own Hamiltonian: analytic cases, resonance refusals, the certificate (which must
//! accept the engine's output and reject corrupted data), and agreement with the paper's
//! route on eq. (HamToBeNormaled).

use kamnf_birkhoff::invariant_route::linear::hamiltonian_qp;
use kamnf_birkhoff::invariant_route::route::paper_omegas;
use kamnf_birkhoff::invariant_route::scalar::Params;
use kamnf_birkhoff::lie_certificate::{certify, Rejection};
use kamnf_birkhoff::user_hamiltonian::{
    action_vars, normal_form, qp_vars, UserError, UserHamiltonian,
};
use kamnf_birkhoff::NormalForm;
use kamnf_poly::parse::parse_mpoly;
use kamnf_poly::{Gauss, MPoly, Rat};
use kamnf_twist::determinants::{determinants, Determinant};
use kamnf_twist::verdict::{verdict, Status, Theorem};

fn r(s: &str) -> Rat {
    s.parse().unwrap()
}

fn actions(s: &str) -> MPoly<Rat> {
    parse_mpoly(&action_vars(), s).unwrap()
}

fn run(expr: &str, order: u32) -> (UserHamiltonian, NormalForm<Rat>) {
    let h = UserHamiltonian::parse(expr, order).unwrap();
    let nf = normal_form(&h).unwrap();
    certify(&h.h, nf.complex_generators(), &nf.h, 2 * order).expect("the certificate holds");
    (h, nf)
}

fn twist_determinants(nf: &NormalForm<Rat>) -> Vec<Determinant<Rat>> {
    determinants(nf).unwrap()
}

/// `I_j = (q_j^2 + p_j^2)/2` written out, for expressions in the actions.
fn in_qp(s: &str) -> String {
    s.replace("I1", "((q1^2 + p1^2)/2)")
        .replace("I2", "((q2^2 + p2^2)/2)")
}

#[test]
fn a_function_of_the_actions_comes_back_unchanged() {
    // 1:-1 frequencies are resonant of order 2, but no resonant term can occur
    let parts = [
        "I1 - I2",
        "2*I1^2 - I1*I2",
        "3*I2^3 - 1/7*I1^2*I2",
        "-I1^2*I2^2 + 5/3*I1^4",
    ];
    let (_, nf) = run(&in_qp(&parts.join(" + ")), 4);
    for (k, p) in parts.iter().enumerate() {
        assert_eq!(nf.h[k + 1], actions(p), "H{}", 2 * k + 2);
    }
    assert!(nf.complex_generators().iter().all(|g| g.is_zero()));
    // D4 = H4(-omega2, omega1) = H4(1, 1) = 2 - 1
    assert_eq!(twist_determinants(&nf)[0].d, Rat::from(1));
}

#[test]
fn quartic_oscillator_h4_is_the_average_of_q1_to_the_fourth() {
    // q1^4 = 4 I1^2 cos^4, whose average is (3/2) I1^2; at the next order the Duffing
    // oscillator q'' + q + eps q^3 = 0 has K = I + 3/8 eps I^2 - 17/64 eps^2 I^3 (here eps = 4)
    let (h, nf) = run("(q1^2+p1^2)/2 - 3/5*(q2^2+p2^2)/2 + q1^4", 3);
    assert_eq!((h.omega1.clone(), h.omega2.clone()), (r("1"), r("-3/5")));
    assert_eq!(nf.h[1], actions("I1 - 3/5*I2"));
    assert_eq!(nf.h[2], actions("3/2*I1^2"));
    assert_eq!(nf.h[3], actions("-17/4*I1^3"));
    let d = twist_determinants(&nf);
    // D4 = 3/2 * (3/5)^2, D6 = -17/4 * (3/5)^3
    assert_eq!(d[0].d, r("27/50"));
    assert_eq!(d[1].d, r("-459/500"));
    let v = verdict(&nf, &d);
    assert_eq!(v.theorem, Some(Theorem::Arnold));
    assert!(v.status == Status::Stable && v.uses_normal_form);
    // decimals are read exactly: the same Hamiltonian
    let (_, nf2) = run("0.5*(q1^2+p1^2) - 0.3*(q2^2+p2^2) + q1^4", 3);
    assert_eq!(nf2.h, nf.h);
}

#[test]
fn the_resonance_3_5_of_order_8_does_not_block_an_uncoupled_quartic() {
    let (_, nf) = run("(q1^2+p1^2)/2 - 3/5*(q2^2+p2^2)/2 + q1^4", 4);
    assert_eq!(nf.h[4], actions("375/16*I1^4"));
}

#[test]
fn henon_heiles_is_refused_at_its_1_1_resonance() {
    let e = UserHamiltonian::parse("(q1^2+p1^2+q2^2+p2^2)/2 + q1^2*q2 - q2^3/3", 4)
        .and_then(|h| normal_form(&h))
        .unwrap_err();
    let UserError::Resonance {
        resonance,
        degree,
        max_order,
    } = &e
    else {
        panic!("{e:?}");
    };
    assert_eq!(resonance.relation(), "omega1 - omega2 = 0");
    // the cubic terms are removable (odd); resonant quartic terms appear
    assert_eq!((*degree, *max_order), (4, 1));
    assert_eq!(
        e.to_string(),
        "the resonance omega1 - omega2 = 0 (order 2) blocks the normal form: a resonant term, which no Birkhoff transformation removes, appears at degree 4; the largest possible order is --order 1 (through H2)"
    );
    // at the order it allows, Dirichlet decides
    let (_, nf) = run("(q1^2+p1^2+q2^2+p2^2)/2 + q1^2*q2 - q2^3/3", 1);
    let v = verdict(&nf, &twist_determinants(&nf));
    assert_eq!(v.theorem, Some(Theorem::Dirichlet));
    assert!(v.status == Status::Stable && !v.uses_normal_form);
}

#[test]
fn resonances_name_the_relation_and_the_largest_order() {
    let refuse = |expr: &str, order| {
        let h = UserHamiltonian::parse(expr, order).unwrap();
        match normal_form(&h) {
            Err(UserError::Resonance {
                resonance,
                degree,
                max_order,
            }) => (resonance.relation(), degree, max_order),
            other => panic!("{expr}: {other:?}"),
        }
    };
    // omega1 = 2 omega2 with a cubic term: x1 y2^2 is resonant at once
    assert_eq!(
        refuse("(q1^2+p1^2) + (q2^2+p2^2)/2 + q1*q2^2", 4),
        ("omega1 - 2*omega2 = 0".to_string(), 3, 1)
    );
    assert_eq!(
        refuse("(q1^2+p1^2) - (q2^2+p2^2)/2 + q1*q2^2", 2),
        ("omega1 + 2*omega2 = 0".to_string(), 3, 1)
    );
    // 2:-3, order 5: x1^3 x2^2 in q1^3 q2^2
    let h = "(q1^2+p1^2) - 3/2*(q2^2+p2^2) + q1^3*q2^2";
    assert_eq!(refuse(h, 3), ("3*omega1 + 2*omega2 = 0".to_string(), 5, 2));
    let (_, nf) = run(h, 2);
    assert_eq!(nf.h[2], MPoly::zero(&action_vars()));
}

#[test]
fn higher_order_twist_and_undecided_verdicts() {
    // D4 = H4(1, 1) = 0, D6 = 1^3
    let (_, nf) = run(&in_qp("I1 - I2 + (I1 - I2)*I1 + I1^3"), 3);
    let d = twist_determinants(&nf);
    assert_eq!((d[0].d.clone(), d[1].d.clone()), (r("0"), r("1")));
    let v = verdict(&nf, &d);
    assert_eq!(v.theorem, Some(Theorem::ArnoldMoser));
    assert_eq!(v.status, Status::Stable);
    let (_, nf) = run(&in_qp("I1 - I2 + (I1 - I2)^2"), 2);
    let v = verdict(&nf, &twist_determinants(&nf));
    assert!(v.status == Status::Undecided && v.theorem.is_none());
    assert!(
        v.statement.starts_with("undecided to order 4"),
        "{}",
        v.statement
    );
}

/// A non-resonant Hamiltonian with cubic and quartic terms, and its certified normal form.
fn coupled() -> (UserHamiltonian, NormalForm<Rat>) {
    run(
        "(q1^2+p1^2)/2 - 3/7*(q2^2+p2^2)/2 + q1*q2^2 + p1^3/3 - 2*q1*p1*q2*p2 + q2^4",
        3,
    )
}

#[test]
fn the_certificate_rejects_corrupted_generating_functions() {
    let (h, nf) = coupled();
    assert!(!nf.complex_generators()[3].is_zero() && !nf.complex_generators()[4].is_zero());
    let check = |g: &[MPoly<Gauss>]| certify(&h.h, g, &nf.h, 6);
    assert!(check(nf.complex_generators()).is_ok());
    // twice G3: wrong at degree 3
    let mut g = nf.complex_generators().to_vec();
    g[3] = g[3].scale(&Gauss::from_rat(Rat::from(2)));
    assert!(
        matches!(check(&g), Err(Rejection::Mismatch { degree: 3, .. })),
        "{:?}",
        check(&g)
    );
    // G4 plus a function of the actions (x1 y1 x2 y2 = (q1^2+p1^2)(q2^2+p2^2)): it commutes
    // with H2, so degree 4 is still right; G4 acts after G3 has removed degree 3, so the
    // first wrong degree is 6 ({., H4})
    let mut g = nf.complex_generators().to_vec();
    let xy = g[4].vars().clone();
    g[4] = &g[4] + &MPoly::monomial(&xy, &[1, 1, 1, 1], Gauss::from_rat(Rat::from(1))).unwrap();
    assert!(
        matches!(check(&g), Err(Rejection::Mismatch { degree: 6, .. })),
        "{:?}",
        check(&g)
    );
    // i G3 is not a real map
    let mut g = nf.complex_generators().to_vec();
    g[3] = g[3].scale(&Gauss::i());
    assert!(matches!(
        check(&g),
        Err(Rejection::NotReal { degree: 3, .. })
    ));
    // no transformation at all
    let none = vec![MPoly::zero(&xy); nf.complex_generators().len()];
    assert!(matches!(
        check(&none),
        Err(Rejection::Mismatch { degree: 3, .. })
    ));
}

#[test]
fn the_certificate_rejects_a_corrupted_normal_form() {
    let (h, nf) = coupled();
    let mut parts = nf.h.clone();
    parts[2] = &parts[2] + &actions("1/1000*I1^2");
    assert!(matches!(
        certify(&h.h, nf.complex_generators(), &parts, 6),
        Err(Rejection::Mismatch { degree: 4, .. })
    ));
    let mut parts = nf.h.clone();
    parts[3] = &parts[3] - &actions("I1*I2^2");
    assert!(matches!(
        certify(&h.h, nf.complex_generators(), &parts, 6),
        Err(Rejection::Mismatch { degree: 6, .. })
    ));
    // and a wrong H
    let other = &h.h + &parse_mpoly(&qp_vars(), "q2^3").unwrap();
    assert!(certify(&other, nf.complex_generators(), &nf.h, 6).is_err());
}

/// Eq. (HamToBeNormaled) at f1 = 3, f2 = 1, mu = 1/2 as a user would type it.
///
/// How the conventions map: `linear::hamiltonian_qp` gives H in the paper's linear normal
/// form coordinates (Q1, P1, Q2, P2), whose symplectic form is `4(f1-f2)(f1+f2) = 32` times
/// the canonical one. Like the paper (normal_form::CONVENTION), we treat (Q, P) as canonical,
/// i.e. rescale time by 32 (which changes no normal form coefficient's vanishing and no
/// stability question); so `q1 = Q1, p1 = P1, q2 = Q2, p2 = P2` in this order, and
/// `w_j = (Q_j^2+P_j^2)/2 = I_j`. The paper's `H2 = omega1 w1 - omega2 w2` with
/// (omega1, omega2) = (96, 32) becomes `a1 = 96`, `a2 = -32` here; H_{2k}(w1, w2) and
/// H_{2k}(I1, I2) must be the same polynomials, and the one convention
/// `D_2k = H_2k(-a2, a1) = H_2k(32, 96)` is the paper's `H_2k(omega2, omega1)`.
pub fn paper_hamiltonian_expr(order: u32) -> String {
    let p = Params::at(r("3"), r("1"), r("1/2")).unwrap();
    let h = hamiltonian_qp(&p, order).unwrap();
    assert_eq!(h.vars().names(), ["Q1", "P1", "Q2", "P2"]);
    MPoly::from_terms(&qp_vars(), h.terms().map(|(e, c)| (e, c.clone())))
        .unwrap()
        .to_cas()
}

#[test]
fn the_paper_hamiltonian_typed_in_agrees_with_the_paper_route() {
    let order = 4;
    let expr = paper_hamiltonian_expr(order);
    let (h, nf) = run(&expr, order);
    assert_eq!((h.omega1.clone(), h.omega2.clone()), (r("96"), r("-32")));
    let p = Params::at(r("3"), r("1"), r("1/2")).unwrap();
    let paper = kamnf_birkhoff::invariant_route::route::normal_form(&p, order).unwrap();
    let (omega1, omega2) = paper_omegas(&paper);
    assert_eq!((omega1.clone(), omega2.clone()), (r("96"), r("32")));
    let ours_d = twist_determinants(&nf);
    for k in 2..=order as usize {
        let want: Vec<(Vec<u32>, Rat)> = paper.h[k].terms().map(|(e, c)| (e, c.clone())).collect();
        let got: Vec<(Vec<u32>, Rat)> = nf.h[k].terms().map(|(e, c)| (e, c.clone())).collect();
        assert_eq!(got, want, "H{}", 2 * k);
        let paper_d = paper.h[k].eval(&[omega2.clone(), omega1.clone()]).unwrap();
        assert_eq!(ours_d[k - 2].d, paper_d, "D{}", 2 * k);
    }
    // H4 = 5120 w1^2 + 8192 w1 w2 + 1024 w2^2 (README), D4 = H4(32, 96) != 0
    assert_eq!(nf.h[2], actions("5120*I1^2 + 8192*I1*I2 + 1024*I2^2"));
    let v = verdict(&nf, &ours_d);
    assert_eq!(v.theorem, Some(Theorem::Arnold));
    // 96:-32 is the resonance omega1 + 3*omega2 = 0 of order 4, but the SO(2) symmetry keeps
    // its terms out
    assert!(
        v.statement
            .contains("omega1 + 3*omega2 = 0 has order 4 <= 4"),
        "{}",
        v.statement
    );
}
