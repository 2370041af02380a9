//! The dissipation vector field eps R of eq. (dvf2) and its exact flow G_t, and (as an
//! alternative reading, [`Dissipation::Dvf1`]) the unprojected field of eq. (dvf1).
//!
//! R = (-(q.p) Gamma3 - F_l |q|^2) q d/dp: the projection of -grad_p H (eq. dvf1) onto q,
//! scaled so that q . grad_p H = F_p Gamma3 ((q.p) Gamma3 + F_l |q|^2); hence
//! dH/dt = -eps (q . grad_p H)^2 / (F_p Gamma3) <= 0, and R is parallel to q so it keeps
//! q1 p2 - q2 p1.

use crate::hamiltonian::{Kirchhoff, State};
use serde::Serialize;

/// Which dissipation vector field is simulated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Dissipation {
    /// eq. (dvf1): -(1/F_p) grad_p H. Linear in p at q = 0 (so it damps the linearisation at
    /// q = p = 0) and does not keep q1 p2 - q2 p1.
    Dvf1,
    /// eq. (dvf2): R, the paper's choice (cubic at q = p = 0, keeps q1 p2 - q2 p1).
    #[default]
    Dvf2,
}

impl Dissipation {
    pub fn name(self) -> &'static str {
        match self {
            Dissipation::Dvf1 => "dvf1",
            Dissipation::Dvf2 => "dvf2",
        }
    }

    /// The vector field (without eps) at x.
    pub fn field(self, m: &Kirchhoff, x: State) -> State {
        match self {
            Dissipation::Dvf1 => field_dvf1(m, x),
            Dissipation::Dvf2 => field(m, x),
        }
    }

    /// The exact time-t flow of eps times the field.
    pub fn flow(self, m: &Kirchhoff, x: State, t: f64, eps: f64) -> State {
        match self {
            Dissipation::Dvf1 => flow_dvf1(m, x, t, eps),
            Dissipation::Dvf2 => flow(m, x, t, eps),
        }
    }
}

/// eq. (dvf1) as printed: p' = -M(q) p - c(q) with M = I - q q^T and
/// c = F_l Gamma3 q + (nu^theta/(1 + Gamma3)) (q2, -q1); this is -(1/F_p) grad_p H.
pub fn field_dvf1(m: &Kirchhoff, x: State) -> State {
    let [q1, q2, p1, p2] = x;
    let g3 = (1.0 - q1 * q1 - q2 * q2).sqrt();
    let fl = m.fl * g3;
    let b = m.nu_theta / (1.0 + g3);
    [
        0.0,
        0.0,
        -(1.0 - q1 * q1) * p1 + q1 * q2 * p2 - fl * q1 - b * q2,
        q1 * q2 * p1 - (1.0 - q2 * q2) * p2 - fl * q2 + b * q1,
    ]
}

/// (e^z - 1)/z, continuous at z = 0.
fn expm1_over(z: f64) -> f64 {
    if z.abs() < 1e-8 {
        1.0 + 0.5 * z
    } else {
        z.exp_m1() / z
    }
}

/// The exact time-t flow of eps (dvf1): with q fixed, p' = -eps (M p + c) is linear with
/// rest point p* = -M^{-1} c = -c - F_l |q|^2 q/Gamma3 and M = I - q q^T has the eigenvalue
/// 1 across q and Gamma3^2 along q:
/// p(t) = p* + e^{-a} (u + a expm1(a|q|^2)/(a|q|^2) (q.u) q), u = p - p*, a = eps t.
pub fn flow_dvf1(m: &Kirchhoff, x: State, t: f64, eps: f64) -> State {
    if eps == 0.0 {
        return x;
    }
    let [q1, q2, p1, p2] = x;
    let r2 = q1 * q1 + q2 * q2;
    let g3 = (1.0 - r2).sqrt();
    let fl = m.fl * g3;
    let b = m.nu_theta / (1.0 + g3);
    let (c1, c2) = (fl * q1 + b * q2, fl * q2 - b * q1);
    let k = m.fl * r2 / g3;
    let (s1, s2) = (-c1 - k * q1, -c2 - k * q2);
    let (u1, u2) = (p1 - s1, p2 - s2);
    let a = eps * t;
    let e = (-a).exp();
    let w = a * expm1_over(a * r2) * (q1 * u1 + q2 * u2);
    [q1, q2, s1 + e * (u1 + w * q1), s2 + e * (u2 + w * q2)]
}

/// R of eq. (dvf2) at x (the q-components are zero).
pub fn field(m: &Kirchhoff, x: State) -> State {
    let [q1, q2, p1, p2] = x;
    let r2 = q1 * q1 + q2 * q2;
    let g3 = (1.0 - r2).sqrt();
    let a = -(q1 * p1 + q2 * p2) * g3 - m.fl * r2;
    [0.0, 0.0, a * q1, a * q2]
}

/// (1 - e^{-z})/z, continuous at z = 0.
fn phi(z: f64) -> f64 {
    if z.abs() < 1e-8 {
        1.0 - 0.5 * z
    } else {
        -(-z).exp_m1() / z
    }
}

/// The exact time-t flow of eps R. With q fixed, s = q.p obeys the linear equation
/// s' = -eps |q|^2 (Gamma3 s + F_l |q|^2), and p moves along q:
/// p(t) = p - eps (Gamma3 s0 + F_l |q|^2) t phi(eps |q|^2 Gamma3 t) q.
pub fn flow(m: &Kirchhoff, x: State, t: f64, eps: f64) -> State {
    if eps == 0.0 {
        return x;
    }
    let [q1, q2, p1, p2] = x;
    let r2 = q1 * q1 + q2 * q2;
    let g3 = (1.0 - r2).sqrt();
    let s0 = q1 * p1 + q2 * p2;
    let k = eps * (g3 * s0 + m.fl * r2) * t * phi(eps * r2 * g3 * t);
    [q1, q2, p1 - k * q1, p2 - k * q2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::{gradient, Dual};
    use crate::params::Vehicle;

    #[test]
    fn r_dissipates_energy() {
        let m = Kirchhoff::new(Vehicle::numparams(), [0.01, 0.0, 1.5], 6.0);
        for x in [[0.1, -0.2, 0.3, 0.05], [0.3, 0.2, -1.0, 0.4]] {
            let g = gradient(|y: [Dual<4>; 4]| m.hamiltonian(y), x);
            let r = field(&m, x);
            let dh: f64 = (0..4).map(|i| g[i] * r[i]).sum();
            let qgp = x[0] * g[2] + x[1] * g[3];
            let g3 = (1.0 - x[0] * x[0] - x[1] * x[1]).sqrt();
            assert!(dh < 0.0);
            assert!((dh + qgp * qgp / (m.fp * g3)).abs() < 1e-13, "{dh}");
        }
    }

    #[test]
    fn dvf1_is_minus_grad_p_h_over_fp_and_dissipates() {
        let m = Kirchhoff::new(Vehicle::numparams(), [0.01, 0.0, 1.5], 6.0);
        for x in [[0.1, -0.2, 0.3, 0.05], [0.3, 0.2, -1.0, 0.4]] {
            let g = gradient(|y: [Dual<4>; 4]| m.hamiltonian(y), x);
            let d = field_dvf1(&m, x);
            assert!((d[2] + g[2] / m.fp).abs() < 1e-13, "{d:?} {g:?}");
            assert!((d[3] + g[3] / m.fp).abs() < 1e-13, "{d:?} {g:?}");
            let dh: f64 = (0..4).map(|i| g[i] * d[i]).sum();
            assert!(dh < 0.0);
        }
        // it damps p already at q = 0, unlike R
        let d = Dissipation::Dvf1.field(&m, [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(d, [0.0, 0.0, -1.0, 0.0]);
        assert_eq!(Dissipation::Dvf2.field(&m, [0.0, 0.0, 1.0, 0.0]), [0.0; 4]);
    }

    #[test]
    fn dvf1_flow_is_a_flow_with_the_right_rest_point() {
        let m = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, 1.5], 6.0);
        let x = [0.2, -0.1, 0.4, 0.3];
        let a = flow_dvf1(&m, flow_dvf1(&m, x, 0.3, 0.1), 0.5, 0.1);
        let b = flow_dvf1(&m, x, 0.8, 0.1);
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() < 1e-15);
        }
        // long time: p tends to the zero of the field
        let z = flow_dvf1(&m, x, 1e3, 0.1);
        assert!(field_dvf1(&m, z).iter().all(|v| v.abs() < 1e-12), "{z:?}");
    }

    #[test]
    fn flow_is_a_flow_and_keeps_angular_momentum() {
        let m = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, 1.5], 6.0);
        let x = [0.2, -0.1, 0.4, 0.3];
        let a = flow(&m, flow(&m, x, 0.3, 0.1), 0.5, 0.1);
        let b = flow(&m, x, 0.8, 0.1);
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() < 1e-15);
        }
        let l0 = Kirchhoff::angular_momentum(x);
        assert!((Kirchhoff::angular_momentum(b) - l0).abs() < 1e-15);
        assert_eq!(
            flow(&m, [0.0, 0.0, 1.0, 2.0], 1.0, 0.1),
            [0.0, 0.0, 1.0, 2.0]
        );
    }
}
