//! The dissipation vector field eps R of eq. (dvf2) and its exact flow G_t.
//!
//! R = (-(q.p) Gamma3 - F_l |q|^2) q d/dp: the projection of -grad_p H (eq. dvf1) onto q,
//! scaled so that q . grad_p H = F_p Gamma3 ((q.p) Gamma3 + F_l |q|^2); hence
//! dH/dt = -eps (q . grad_p H)^2 / (F_p Gamma3) <= 0, and R is parallel to q so it keeps
//! q1 p2 - q2 p1.

use crate::hamiltonian::{Kirchhoff, State};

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
