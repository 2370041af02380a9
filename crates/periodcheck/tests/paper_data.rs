//! The period table at the paper's data and away from it: the computation behind Table
//! nf-ok-table (the printed table and its comparison are in kamnf-paper).

use kamnf_periodcheck::nf_period::NfNumeric;
use kamnf_periodcheck::table::{compute, Config};
use kamnf_periodcheck::{Real, DD};

/// f64 and double-double agree to the f64 accuracy (about 14 digits).
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn f64_agrees_with_double_double() {
    let nf = kamnf_birkhoff::invariant_route::route::symbolic(4).unwrap();
    let dd = {
        let c = Config::<DD>::paper();
        compute(
            &c,
            &NfNumeric::from_symbolic(&nf.h, c.f1, c.f2, c.mu).unwrap(),
            |_, _| {},
        )
        .unwrap()
    };
    let c = Config::<f64>::paper();
    let t = compute(
        &c,
        &NfNumeric::from_symbolic(&nf.h, c.f1, c.f2, c.mu).unwrap(),
        |_, _| {},
    )
    .unwrap();
    for (a, b) in t.rows.iter().zip(&dd.rows) {
        assert!((a.t / t.t0 - (b.t / dd.t0).to_f64()).abs() < 1e-13);
        for (x, y) in a.tnf.iter().zip(&b.tnf) {
            assert!((x / t.t0 - (*y / dd.t0).to_f64()).abs() < 1e-14);
        }
    }
}

/// Away from the paper's f1 the multiplier m = 4(f1-f2)(f1+f2) is not 1 (m = 32 at
/// f1 = 3, f2 = 1): H2 alone gives exactly T0, and H^nf_4 matches the integration to order
/// eps^4 only with the factor m in T^nf = 2 pi m / |nu|.
#[test]
fn multiplier_is_accounted_for_away_from_the_paper_point() {
    let nf = kamnf_birkhoff::invariant_route::route::symbolic(2).unwrap();
    let mut c = Config::<f64>::paper();
    c.f1 = 3.0;
    c.eps = vec![2e-4, 4e-4];
    c.orders = vec![2, 4];
    let t = compute(
        &c,
        &NfNumeric::from_symbolic(&nf.h, c.f1, c.f2, c.mu).unwrap(),
        |_, _| {},
    )
    .unwrap();
    for row in &t.rows {
        assert!((row.tnf[0] / t.t0 - 1.0).abs() < 1e-15);
        assert!(((row.tnf[1] - row.t) / t.t0).abs() < 1e-10);
    }
    let r4 = t.rows[0].r[1].unwrap();
    assert!((r4 - 4.0).abs() < 0.1, "{r4}");
}
