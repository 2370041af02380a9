//! The two routes to the normal form agree: the invariant Lie-series route (symbolic, then
//! evaluated; and directly at the point) and the complex Birkhoff route in (Q, P).

use kamnf_birkhoff::invariant_route::route::{
    normal_form, second_route, second_route_f64, symbolic,
};
use kamnf_birkhoff::invariant_route::scalar::Params;
use kamnf_poly::Rat;

fn r(s: &str) -> Rat {
    s.parse().unwrap()
}

const POINTS: &[[&str; 3]] = &[
    ["3", "1", "1/2"],
    ["5/2", "1", "-2"],
    ["7", "3", "11/5"],
    ["2", "1/3", "0"],
];

#[test]
fn invariant_route_equals_complex_birkhoff_route_at_rational_points() {
    for pt in POINTS {
        let p = Params::at(r(pt[0]), r(pt[1]), r(pt[2])).unwrap();
        for n in 2..=4 {
            let a = normal_form(&p, n).unwrap();
            let b = second_route(&p, n).unwrap();
            for (k, (x, y)) in a.h.iter().zip(&b).enumerate().skip(1) {
                assert_eq!(x, y, "H{} at {:?}, order {n}", 2 * k, pt);
            }
        }
    }
}

#[test]
fn symbolic_normal_form_specialises_to_the_pointwise_one() {
    let s = symbolic(4).unwrap();
    for pt in POINTS {
        let point = [r(pt[0]), r(pt[1]), r(pt[2])];
        let at = s.at(&point).unwrap();
        let p = Params::at(point[0].clone(), point[1].clone(), point[2].clone()).unwrap();
        let direct = normal_form(&p, 4).unwrap();
        assert_eq!(at.h, direct.h, "at {:?}", pt);
    }
}

#[test]
fn floating_point_routes_agree_with_the_exact_one() {
    let s = symbolic(4).unwrap();
    let (f1, f2, mu) = (5f64.sqrt() / 2.0, 1.0, 0.5);
    let a = s.at_f64(&[f1, f2, mu]).unwrap().h;
    let b = second_route_f64(&Params { f1, f2, mu }, 4).unwrap();
    for k in 1..=4 {
        for ((ea, ca), (eb, cb)) in a[k].terms().zip(b[k].terms()) {
            assert_eq!(ea, eb);
            assert!(
                (ca - cb).abs() <= 1e-9 * ca.abs().max(1.0),
                "H{}: {ca} vs {cb}",
                2 * k
            );
        }
    }
}

#[test]
fn consolidated_route_equals_the_direct_symbolic_route() {
    for n in 2..=5 {
        let direct = symbolic(n).unwrap();
        let fast = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(n).unwrap();
        assert_eq!(direct.h, fast.h, "order {n}");
    }
}

/// The same at higher orders, where debug builds are slow.
#[test]
#[cfg_attr(debug_assertions, ignore = "heavy: run with --release")]
fn consolidated_route_equals_the_direct_symbolic_route_to_h16() {
    for n in 6..=8 {
        let direct = symbolic(n).unwrap();
        let fast = kamnf_birkhoff::invariant_route::consolidate::symbolic_fast(n).unwrap();
        assert_eq!(direct.h, fast.h, "order {n}");
    }
}

#[test]
fn consolidated_route_returns_the_direct_routes_generating_functions() {
    for n in 2..=4 {
        let direct = symbolic(n).unwrap();
        let fast =
            kamnf_birkhoff::invariant_route::consolidate::symbolic_fast_with_generators(n).unwrap();
        assert_eq!(
            direct.invariant_generators().len(),
            fast.invariant_generators().len()
        );
        for k in 2..=n as usize {
            assert_eq!(
                direct.invariant_generators()[k],
                fast.invariant_generators()[k],
                "G{} at order {n}",
                2 * k
            );
        }
    }
}
