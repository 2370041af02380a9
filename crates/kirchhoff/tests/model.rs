//! eq. (HamRed) by a second route: the unreduced Kirchhoff model in body variables
//! (eq. (HamUWV), eq. (Kirchhoff)) seen through the chart built from the definition of
//! canonical momenta (`body::chart`), at tilted (non-vertical) momentum, for the vehicle of
//! eq. (numparams) and for an unrelated one.

mod common;

use common::rk4;
use kamnf_kirchhoff::body::{self, Body};
use kamnf_kirchhoff::hamiltonian::{Kirchhoff, State};
use kamnf_kirchhoff::Vehicle;

fn models() -> Vec<Kirchhoff> {
    let other = Vehicle::new(3.0, 2.0, 2.0, 0.7, 1.2, 0.4, 9.81).unwrap();
    vec![
        Kirchhoff::new(Vehicle::numparams(), [0.3, -0.2, 1.5], 6.0),
        Kirchhoff::new(Vehicle::numparams(), [0.01, 0.0, 1.5], 6.0),
        Kirchhoff::new(other, [-0.4, 0.25, 0.8], -2.5),
    ]
}

const POINTS: [State; 4] = [
    [0.1, -0.2, 0.3, 0.05],
    [0.35, 0.3, -0.8, 1.1],
    [-0.05, 0.01, 0.7, -0.2],
    [-0.6, 0.5, 2.0, -1.5],
];

/// H(chart(x)) - H_red(x) at each point: constant iff the reduced Hamiltonian is right.
fn offsets(m: &Kirchhoff, h_red: &dyn Fn(State) -> f64) -> Vec<f64> {
    POINTS
        .iter()
        .map(|&x| body::hamiltonian(&m.vehicle, &body::chart(m, x)) - h_red(x))
        .collect()
}

fn spread(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    hi - lo
}

#[test]
fn hamred_is_hamuwv_in_the_chart() {
    for m in models() {
        let d = offsets(&m, &|x| m.hamiltonian(x));
        assert!(spread(&d) < 1e-12, "{:?}: {d:?}", m.nu);
        // The deleted constant is Pi3^2/(2 I3) + the nu-only terms: it does not depend on x.
    }
}

/// The proof of Prop. prop:SO2Rred writes nu^a . Gamma (with Gamma = A^t e3) in
/// Pi1 P2 - Pi2 P1 and P3^2 = (nu^a . A^t e3)^2; eq. (HamRed) writes nu^a . Gamma^-. Only
/// the latter is the reduced Hamiltonian (P3 = nu . A e3 = -nu . Gamma^-).
#[test]
fn the_proofs_nu_dot_gamma_is_not_the_reduced_hamiltonian() {
    for m in models().into_iter().filter(|m| m.nu[2] != 0.0) {
        let v = m.vehicle;
        let variant = |x: State| {
            let [q1, q2, _, _] = x;
            let g3 = Kirchhoff::gamma3(q1, q2);
            let [n1, n2, n3] = m.nu;
            let ml = v.m * v.l;
            let (pt1, pt2) = m.shifted_momenta(x);
            let (minus, plus) = (n1 * q1 + n2 * q2 - n3 * g3, n1 * q1 + n2 * q2 + n3 * g3);
            let coef = 0.5 * (1.0 / v.m3 - v.i1 / v.det());
            m.hamiltonian(x)
                + coef * (plus * plus - minus * minus)
                + ml / v.det() * (q1 * pt2 - q2 * pt1) * (plus - minus)
        };
        let d = offsets(&m, &variant);
        assert!(spread(&d) > 1e-2, "{:?}: {d:?}", m.nu);
    }
}

/// eq. (pip) with eq. (shift): the paper's closed form of the chart agrees with the one built
/// from the definition.
#[test]
fn chart_is_eq_pip() {
    for m in models() {
        for x in POINTS {
            let [q1, q2, _, _] = x;
            let f = 1.0 / (1.0 + Kirchhoff::gamma3(q1, q2));
            let (pt1, pt2) = m.shifted_momenta(x);
            let pi1 = (1.0 - f * q2 * q2) * pt1 + f * q1 * q2 * pt2;
            let pi2 = f * q1 * q2 * pt1 + (1.0 - f * q1 * q1) * pt2;
            let b = body::chart(&m, x);
            assert!((b.pi[0] - pi1).abs() < 1e-13 && (b.pi[1] - pi2).abs() < 1e-13);
            assert_eq!(b.pi[2], -m.nu_theta);
        }
    }
}

fn pack(b: Body) -> [f64; 9] {
    std::array::from_fn(|i| [b.pi, b.p, b.gamma][i / 3][i % 3])
}

fn unpack(y: [f64; 9]) -> Body {
    let v = |k: usize| [y[3 * k], y[3 * k + 1], y[3 * k + 2]];
    Body {
        pi: v(0),
        p: v(1),
        gamma: v(2),
    }
}

/// The flow of eq. (HamRed) is the flow of eq. (Kirchhoff) up to the reduced SO(2)_R: every
/// rotation-invariant quantity of the body state agrees along the two integrations.
#[test]
fn reduced_flow_is_the_body_flow() {
    for m in models() {
        let v = m.vehicle;
        let x0 = [0.2, -0.1, 0.3, 0.1];
        let body_field = |y: [f64; 9]| pack(body::vector_field(&v, &unpack(y)));
        let (mut x, mut y) = (x0, pack(body::chart(&m, x0)));
        let mut moved: f64 = 0.0;
        for _ in 0..4 {
            x = rk4(&|s| m.vector_field(s), x, 1.0, 1000);
            y = rk4(&body_field, y, 1.0, 1000);
            let (a, b) = (
                body::so2_invariants(&body::chart(&m, x)),
                body::so2_invariants(&unpack(y)),
            );
            for k in 0..12 {
                assert!(
                    (a[k] - b[k]).abs() < 1e-8,
                    "{:?}, invariant {k}: {a:?} vs {b:?}",
                    m.nu
                );
            }
            moved = moved.max((Kirchhoff::radius(x) - Kirchhoff::radius(x0)).abs());
        }
        // The comparison is not vacuous: the motion is far from the initial point.
        assert!(moved > 0.05, "{:?}: r moved only {moved}", m.nu);
    }
}
