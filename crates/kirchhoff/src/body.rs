//! The unreduced Kirchhoff model in body variables (Pi, P, Gamma): the Hamiltonian
//! eq. (HamUWV), the equations of motion eq. (Kirchhoff), and the chart that carries the
//! reduced coordinates (q1, q2, p1, p2) of Prop. prop:SO2Rred to (Pi, P, Gamma).
//!
//! This is the second route to eq. (HamRed): the chart is built from eq. (Aphi) and the
//! definition of canonical momenta in the proof of Prop. prop:SO2Rred,
//! p_i = (A^t dA/dq_i)^v . Pi + (A^t db/dq_i) . P with b = m l M^-1 q, P = A^t nu^a and
//! Pi_3 = -nu^theta, and not from the paper's closed forms eq. (pip) and eq. (funny). The
//! derivatives of A are taken by automatic differentiation. `tests/model.rs` checks that
//! eq. (HamRed) is eq. (HamUWV) in this chart, and that the flow of eq. (HamRed) is the flow
//! of eq. (Kirchhoff) seen through it.

use crate::dual::{Dual, Real};
use crate::hamiltonian::{Kirchhoff, State};
use crate::params::Vehicle;

/// A 3-vector.
pub type Vec3 = [f64; 3];

/// A point of the body-variable phase space of eq. (Kirchhoff).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Angular momentum Pi = I Omega + m l e3 x v.
    pub pi: Vec3,
    /// Linear momentum P = M v - m l e3 x Omega.
    pub p: Vec3,
    /// Gamma = A^t e3, the vertical seen from the body.
    pub gamma: Vec3,
}

fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn transpose_times<T: Real>(a: &[[T; 3]; 3], v: [T; 3]) -> [T; 3] {
    std::array::from_fn(|j| a[0][j] * v[0] + a[1][j] * v[1] + a[2][j] * v[2])
}

/// eq. (Aphi): A = id + x^ + f x^2 at x = -e3 x q, f = 1/(1 + sqrt(1 - |q|^2)).
pub fn a_matrix<T: Real>(q1: T, q2: T) -> [[T; 3]; 3] {
    let (one, zero) = (T::cst(1.0), T::cst(0.0));
    let f = one / (one + Kirchhoff::gamma3(q1, q2));
    // x = -e3 x q = (q2, -q1, 0); x^ v = x x v, so x^ is the matrix below and x^2 = x x^t - |x|^2.
    let x = [q2, -q1, zero];
    let hat = [
        [zero, -x[2], x[1]],
        [x[2], zero, -x[0]],
        [-x[1], x[0], zero],
    ];
    let r2 = q1 * q1 + q2 * q2;
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let id = if i == j { one } else { zero };
            let sq = x[i] * x[j] - if i == j { r2 } else { zero };
            id + hat[i][j] + f * sq
        })
    })
}

/// The chart (q, p) -> (Pi, P, Gamma) at theta = 0 for the momentum (nu^a, nu^theta) of
/// `model`, from the definition of canonical momenta (see the module documentation).
pub fn chart(model: &Kirchhoff, x: State) -> Body {
    let v = &model.vehicle;
    let [q1, q2, p1, p2] = x;
    let [dq1, dq2] = Dual::<2>::vars([q1, q2]);
    let ad = a_matrix(dq1, dq2);
    let a: [[f64; 3]; 3] = ad.map(|row| row.map(|e| e.v));
    let gamma = transpose_times(&a, [0.0, 0.0, 1.0]);
    let p = transpose_times(&a, model.nu);
    let pi3 = -model.nu_theta;
    // Row i of the linear system p_i = c_i . Pi + d_i.
    let row = |i: usize| -> (Vec3, f64) {
        let da: [[f64; 3]; 3] = ad.map(|r| r.map(|e| e.d[i]));
        // (A^t dA)^v: the skew matrix S = A^t dA has S v = s x v with s = (S32, S13, S21).
        let s = |r: usize, c: usize| (0..3).map(|k| a[k][r] * da[k][c]).sum::<f64>();
        let c = [s(2, 1), s(0, 2), s(1, 0)];
        let mut db = [0.0; 3];
        db[i] = v.m * v.l / v.m1;
        (c, dot(transpose_times(&a, db), p))
    };
    let ((c1, d1), (c2, d2)) = (row(0), row(1));
    let (b1, b2) = (p1 - c1[2] * pi3 - d1, p2 - c2[2] * pi3 - d2);
    let det = c1[0] * c2[1] - c1[1] * c2[0];
    let pi = [
        (b1 * c2[1] - c1[1] * b2) / det,
        (c1[0] * b2 - c2[0] * b1) / det,
        pi3,
    ];
    Body { pi, p, gamma }
}

/// Omega and v from Pi and P (the inverse Legendre transform of Section "Hamiltonian
/// formulation of the Kirchhoff model").
pub fn velocities(v: &Vehicle, b: &Body) -> (Vec3, Vec3) {
    let (d, ml) = (v.det(), v.m * v.l);
    let ([a1, a2, a3], [p1, p2, p3]) = (b.pi, b.p);
    let omega = [
        (v.m1 * a1 + ml * p2) / d,
        (v.m1 * a2 - ml * p1) / d,
        a3 / v.i3,
    ];
    let vel = [
        (v.i1 * p1 - ml * a2) / d,
        (v.i1 * p2 + ml * a1) / d,
        p3 / v.m3,
    ];
    (omega, vel)
}

/// eq. (HamUWV): (1/2) <Omega, Pi> + (1/2) <v, P> - m g l Gamma_3.
pub fn hamiltonian(v: &Vehicle, b: &Body) -> f64 {
    let (omega, vel) = velocities(v, b);
    0.5 * dot(omega, b.pi) + 0.5 * dot(vel, b.p) - v.mgl() * b.gamma[2]
}

/// eq. (Kirchhoff): Pi' = Pi x Omega + P x v - m g l Gamma x e3, P' = P x Omega,
/// Gamma' = Gamma x Omega.
pub fn vector_field(v: &Vehicle, b: &Body) -> Body {
    let (omega, vel) = velocities(v, b);
    let (a, c, g) = (
        cross(b.pi, omega),
        cross(b.p, vel),
        cross(b.gamma, [0.0, 0.0, 1.0]),
    );
    Body {
        pi: std::array::from_fn(|i| a[i] + c[i] - v.mgl() * g[i]),
        p: cross(b.p, omega),
        gamma: cross(b.gamma, omega),
    }
}

/// The quantities of a body state that do not change under the reduced SO(2)_R (a rotation
/// of Pi, P and Gamma together about e3), which are what a reduced state determines:
/// Pi_3, P_3, Gamma_3, the dot and cross products of the horizontal parts of Pi, P, Gamma,
/// and their lengths.
pub fn so2_invariants(b: &Body) -> [f64; 12] {
    let h = |x: Vec3| [x[0], x[1]];
    let (a, p, g) = (h(b.pi), h(b.p), h(b.gamma));
    let d = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
    let c = |x: [f64; 2], y: [f64; 2]| x[0] * y[1] - x[1] * y[0];
    [
        b.pi[2],
        b.p[2],
        b.gamma[2],
        d(a, a),
        d(p, p),
        d(g, g),
        d(a, p),
        d(a, g),
        d(p, g),
        c(a, p),
        c(a, g),
        c(p, g),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_is_a_rotation_taking_e3_to_the_chart_point() {
        let (q1, q2) = (0.3, -0.45);
        let a = a_matrix(q1, q2);
        for i in 0..3 {
            for j in 0..3 {
                let ata: f64 = (0..3).map(|k| a[k][i] * a[k][j]).sum();
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((ata - id).abs() < 1e-15, "A^t A at {i}{j}: {ata}");
            }
        }
        // eq. (Aphi) text: A^t e3 = q1 e1 + q2 e2 + sqrt(1 - |q|^2) e3.
        let g = transpose_times(&a, [0.0, 0.0, 1.0]);
        let g3 = (1.0 - q1 * q1 - q2 * q2).sqrt();
        assert!((g[0] - q1).abs() < 1e-15 && (g[1] - q2).abs() < 1e-15);
        assert!((g[2] - g3).abs() < 1e-15);
        // ... whereas A e3 = -q1 e1 - q2 e2 + Gamma3 e3, which is -Gamma^- of Prop. prop:SO2Rred.
        let ae3 = [a[0][2], a[1][2], a[2][2]];
        assert!((ae3[0] + q1).abs() < 1e-15 && (ae3[1] + q2).abs() < 1e-15);
        assert!((ae3[2] - g3).abs() < 1e-15);
    }
}
