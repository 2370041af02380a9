//! The engine's D4, D6, D8 against the paper's printed ones, and the printed numerators after
//! eliminating mu (Patrick, Roberts & Wulff, subsection "KAM stability", proof of Theorem
//! Th:KAMUWV, step 4 "Twist condition": the align* display "the first three D_{2k} are",
//! and the display after "Solving D_4 for mu and substituting into D_6 and D_8").
//!
//! The printed D's are transcribed once, in CAS syntax, in `kamnf_paper::normal_form::PRINTED_D`.

use kamnf_paper::normal_form::PRINTED_D;
use kamnf_poly::{MPoly, Rat, Ring, UPoly, Vars};
use kamnf_twist::determinants::{at_f2_one, determinants};
use kamnf_twist::elimination::eliminate;
use kamnf_twist::paper;

/// The printed D_{2k}, transcribed once in `kamnf_paper::normal_form::PRINTED_D`.
fn printed_d(k: usize) -> MPoly<Rat> {
    let v = Vars::new(&["f1", "f2", "mu"]).unwrap();
    let s = PRINTED_D.iter().find(|(j, _)| *j == k).unwrap().1;
    kamnf_poly::parse::parse_mpoly(&v, s).unwrap()
}

fn engine(n: u32) -> Vec<MPoly<Rat>> {
    let nf = kamnf_birkhoff::invariant_route::route::symbolic(n).unwrap();
    determinants(&nf)
        .unwrap()
        .into_iter()
        .map(|d| {
            assert!(
                d.d.denom_exps().iter().all(|&e| e == 0),
                "D{} has a denominator",
                d.index
            );
            d.d.numer().clone()
        })
        .collect()
}

/// The printed D4, D6, D8 agree exactly with the engine: no misprint in step 4's display
/// (unlike the printed H4, whose w1 <-> w2 labels are swapped, and which this does not use).
#[test]
fn printed_d4_d6_d8_agree_exactly() {
    let d = engine(4);
    for (k, dk) in d.iter().enumerate().take(3) {
        let p = printed_d(k + 2);
        let diff = dk.sub(&p);
        assert!(diff.is_zero(), "D{}: engine - printed = {diff}", 4 + 2 * k);
    }
}

/// Solving the printed D4 for mu and substituting into the printed D6, D8 gives exactly the
/// printed numerators: `D_{2k}(f1, 1, mu*) = printed / (f1^2+4f1+1)^{k-1}`.
#[test]
fn printed_numerators_are_the_reduced_numerators() {
    let d = engine(4);
    let r: Vec<Vec<UPoly>> = d.iter().map(at_f2_one).collect();
    let (c0, c1) = (&r[0][0], &r[0][1]);
    let q = UPoly::from_ints(&[1, 4, 1]);
    for (k, pr) in [(1usize, &paper::NUMERATOR_6), (2, &paper::NUMERATOR_8)] {
        let m = r[k].len() - 1;
        assert_eq!(m, k + 1, "mu-degree");
        let rk = eliminate(c0, c1, &r[k]);
        // rk = c1^m D(mu*), and c1 = -128 (f1-1)^2 (f1+1)^6 q
        let s = UPoly::from_ints(&[-1, 1])
            .pow(2)
            .mul(&UPoly::from_ints(&[1, 1]).pow(6))
            .scale(&Rat::from(-128));
        assert_eq!(c1, &s.mul(&q));
        assert_eq!(rk, s.pow(m as u32).mul(&pr.expand()), "R{}", 4 + 2 * k);
    }
    // and their gcd is the printed one up to the unit 10240
    let g = UPoly::gcd(&paper::NUMERATOR_6.expand(), &paper::NUMERATOR_8.expand());
    assert_eq!(g.scale(&Rat::from(10240)), paper::GCD.expand());
}

/// The printed mu-coefficient and constant term of D4 (at f2 = 1) inside the prefactor.
#[test]
fn printed_d4_coefficients() {
    let d = engine(2);
    let r = at_f2_one(&d[0]);
    let pre = UPoly::from_ints(&[-1, 1])
        .pow(2)
        .mul(&UPoly::from_ints(&[1, 1]).pow(5))
        .scale(&Rat::from(128));
    assert_eq!(r[1], pre.mul(&paper::D4_MU_COEFFICIENT.expand()));
    assert_eq!(r[0], pre.mul(&paper::D4_CONSTANT_TERM.expand()));
    assert!(UPoly::gcd(
        &paper::D4_MU_COEFFICIENT.expand(),
        &paper::D4_CONSTANT_TERM.expand()
    )
    .is_constant());
}
