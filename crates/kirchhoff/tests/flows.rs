//! Each exact flow of Section "Splitting method" (sec:splitting) against a high-accuracy
//! integration of its own vector field (the vector fields come from automatic
//! differentiation of the transcribed Hamiltonians, never from the flow formulas), and the
//! properties of the composed method: second order, symplectic at eps = 0, and conservation
//! of q1 p2 - q2 p1 at vertical nu.

mod common;

use common::rk4;
use kamnf_kirchhoff::dissipation::{self, Dissipation};
use kamnf_kirchhoff::dual::Dual;
use kamnf_kirchhoff::hamiltonian::{hamiltonian_field, Kirchhoff, State};
use kamnf_kirchhoff::splitting::{flow_h0, flow_h1, flow_h2, flow_h3, Splitting};
use kamnf_kirchhoff::Vehicle;

fn dist(a: State, b: State) -> f64 {
    (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

fn model(nu1: f64) -> Kirchhoff {
    Kirchhoff::new(Vehicle::numparams(), [nu1, -0.004, 1.5], 6.0)
}

const POINTS: [State; 3] = [
    [0.1, -0.2, 0.3, 0.05],
    [0.35, 0.3, -0.8, 1.1],
    [-0.05, 0.01, 0.7, -0.2],
];

fn check(name: &str, exact: &dyn Fn(State, f64) -> State, field: &dyn Fn(State) -> State) {
    for x in POINTS {
        for t in [0.05, 0.4, -0.3] {
            let a = exact(x, t);
            let b = rk4(field, x, t, 1000);
            let d = dist(a, b);
            assert!(
                d < 1e-11,
                "{name} at {x:?}, t = {t}: exact {a:?} vs RK4 {b:?} ({d:e})"
            );
        }
    }
}

#[test]
fn flow_of_h0_is_exact() {
    let m = model(0.01);
    check("H0", &|x, t| flow_h0(&m, x, t), &|x| {
        hamiltonian_field(|y: [Dual<4>; 4]| m.h0(y[0], y[1]), x)
    });
}

#[test]
fn flow_of_h1_is_exact() {
    let m = model(0.01);
    check("H1", &|x, t| flow_h1(&m, x, t), &|x| {
        hamiltonian_field(|y: [Dual<4>; 4]| m.h1(y), x)
    });
}

#[test]
fn flow_of_h2_is_exact() {
    let m = model(0.01);
    check("H2", &|x, t| flow_h2(&m, x, t), &|x| {
        hamiltonian_field(|y: [Dual<4>; 4]| m.h2(y), x)
    });
    // also with a large kappa and backwards in time
    let m = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, -4.0], 6.0);
    check("H2 (P_e = -4)", &|x, t| flow_h2(&m, x, t), &|x| {
        hamiltonian_field(|y: [Dual<4>; 4]| m.h2(y), x)
    });
}

#[test]
fn flow_of_h3_is_exact() {
    let m = model(0.01);
    check("H3", &|x, t| flow_h3(&m, x, t), &|x| {
        hamiltonian_field(|y: [Dual<4>; 4]| m.h3(y), x)
    });
}

#[test]
fn flow_of_the_dissipation_is_exact() {
    let m = model(0.01);
    for eps in [0.05, 3.0] {
        check("eps R", &|x, t| dissipation::flow(&m, x, t, eps), &|x| {
            dissipation::field(&m, x).map(|v| eps * v)
        });
    }
}

#[test]
fn flow_of_dvf1_is_exact() {
    let m = model(0.01);
    for eps in [0.05, 3.0] {
        check(
            "eps dvf1",
            &|x, t| dissipation::flow_dvf1(&m, x, t, eps),
            &|x| dissipation::field_dvf1(&m, x).map(|v| eps * v),
        );
    }
}

#[test]
fn composition_with_dvf1_is_second_order_and_does_not_keep_angular_momentum() {
    let m = model(0.01);
    let eps = 0.1;
    let field = |x: State| {
        let a = m.vector_field(x);
        let r = dissipation::field_dvf1(&m, x);
        std::array::from_fn(|i| a[i] + eps * r[i])
    };
    let x0 = [0.2, -0.1, 0.3, 0.2];
    let err = |dt: f64| {
        let n = (0.8 / dt).round() as usize;
        let s = Splitting::with_dissipation(m, dt, eps, Dissipation::Dvf1);
        let mut x = x0;
        for _ in 0..n {
            x = s.step(x);
        }
        dist(x, rk4(&field, x0, 0.8, 2000))
    };
    let (e1, e2, e3) = (err(0.04), err(0.02), err(0.01));
    let (o1, o2) = ((e1 / e2).log2(), (e2 / e3).log2());
    assert!(
        (o1 - 2.0).abs() < 0.15 && (o2 - 2.0).abs() < 0.15,
        "errors {e1:e} {e2:e} {e3:e}, orders {o1} {o2}"
    );
    // at vertical nu, R keeps q1 p2 - q2 p1 and dvf1 does not
    let vert = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, 1.5], 6.0);
    let l = |d: Dissipation| {
        let s = Splitting::with_dissipation(vert, 0.04453, 0.1, d);
        let mut x = x0;
        for _ in 0..2000 {
            x = s.step(x);
        }
        (Kirchhoff::angular_momentum(x) - Kirchhoff::angular_momentum(x0)).abs()
    };
    assert!(l(Dissipation::Dvf2) < 1e-12);
    assert!(l(Dissipation::Dvf1) > 1e-3);
}

#[test]
fn composition_is_second_order() {
    // error of one step against RK4 of the full field X_H + eps R: O(dt^3)
    for (nu1, eps) in [(0.01, 0.0), (0.01, 0.1), (0.0, 0.1)] {
        let m = model(nu1);
        let field = |x: State| {
            let a = m.vector_field(x);
            let r = dissipation::field(&m, x);
            std::array::from_fn(|i| a[i] + eps * r[i])
        };
        let x0 = [0.2, -0.1, 0.3, 0.2];
        let err = |dt: f64| {
            // global error over T = 0.8
            let n = (0.8 / dt).round() as usize;
            let s = Splitting::new(m, dt, eps);
            let mut x = x0;
            for _ in 0..n {
                x = s.step(x);
            }
            dist(x, rk4(&field, x0, 0.8, 2000))
        };
        let (e1, e2, e3) = (err(0.04), err(0.02), err(0.01));
        let (o1, o2) = ((e1 / e2).log2(), (e2 / e3).log2());
        assert!(
            (o1 - 2.0).abs() < 0.15 && (o2 - 2.0).abs() < 0.15,
            "nu1 {nu1}, eps {eps}: errors {e1:e} {e2:e} {e3:e}, orders {o1} {o2}"
        );
    }
}

/// The Jacobian of the one-step map by central differences.
fn step_jacobian(s: &Splitting, x: State) -> [[f64; 4]; 4] {
    let h = 1e-6;
    let mut j = [[0.0; 4]; 4];
    for k in 0..4 {
        let (mut a, mut b) = (x, x);
        a[k] += h;
        b[k] -= h;
        let (fa, fb) = (s.step(a), s.step(b));
        for i in 0..4 {
            j[i][k] = (fa[i] - fb[i]) / (2.0 * h);
        }
    }
    j
}

#[test]
fn composition_is_symplectic_without_dissipation_only() {
    // J^T Omega J = Omega with Omega the canonical form in (q1, q2, p1, p2)
    let omega = [
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.0],
    ];
    let defect = |s: &Splitting, x: State| {
        let j = step_jacobian(s, x);
        let mut worst = 0.0f64;
        for a in 0..4 {
            for b in 0..4 {
                let v: f64 = (0..4)
                    .flat_map(|i| (0..4).map(move |k| (i, k)))
                    .map(|(i, k)| j[i][a] * omega[i][k] * j[k][b])
                    .sum();
                worst = worst.max((v - omega[a][b]).abs());
            }
        }
        worst
    };
    let m = model(0.01);
    for x in POINTS {
        let d = defect(&Splitting::new(m, 0.05, 0.0), x);
        assert!(d < 1e-8, "eps = 0: symplecticity defect {d:e} at {x:?}");
        let d = defect(&Splitting::new(m, 0.05, 0.5), x);
        assert!(d > 1e-6, "eps = .5 should not be symplectic: {d:e}");
    }
}

#[test]
fn composition_conserves_angular_momentum_at_vertical_nu() {
    let m = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, 1.5], 6.0);
    let s = Splitting::new(m, 0.04453, 0.1);
    let mut x = [0.2, -0.1, 0.3, 0.2];
    let l0 = Kirchhoff::angular_momentum(x);
    for _ in 0..2000 {
        x = s.step(x);
    }
    assert!((Kirchhoff::angular_momentum(x) - l0).abs() < 1e-12);
    // but not at non-vertical nu
    let s = Splitting::new(model(0.01), 0.04453, 0.0);
    let mut x = [0.2, -0.1, 0.3, 0.2];
    for _ in 0..2000 {
        x = s.step(x);
    }
    assert!((Kirchhoff::angular_momentum(x) - l0).abs() > 1e-6);
}

#[test]
fn energy_error_is_bounded_without_dissipation() {
    let m = model(0.01);
    let s = Splitting::new(m, 0.04453, 0.0);
    let mut x = [0.05, 0.0, 0.0, 0.0];
    let h0 = m.energy(x);
    let mut worst = 0.0f64;
    for _ in 0..20000 {
        x = s.step(x);
        worst = worst.max((m.energy(x) - h0).abs());
    }
    assert!(worst < 1e-4, "{worst:e}");
}
