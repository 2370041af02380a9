//! The R^3 x SO(2)_R reduced Kirchhoff Hamiltonian, eq. (HamRed) of Proposition prop:SO2Rred,
//! at general (non-vertical) momentum nu = (nu^a, nu^theta), and its splitting
//! H = H0 + H1 + H2 + H3 of Section "Splitting method" (sec:splitting).
//!
//! Coordinates x = (q1, q2, p1, p2): the canonical coordinates of Prop. prop:SO2Rred;
//! p~ is eq. (shift), Gamma3 = sqrt(1 - q1^2 - q2^2), f = 1/(1 + Gamma3) (eq. Aphi) and
//! nu^a . Gamma^- = nu1 q1 + nu2 q2 - nu3 Gamma3.

use crate::dual::{gradient, Dual, Real};
use crate::params::Vehicle;

/// A phase-space point (q1, q2, p1, p2).
pub type State = [f64; 4];

/// The reduced system at momentum nu^a = (nu1, nu2, nu3), nu^theta.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kirchhoff {
    pub vehicle: Vehicle,
    pub nu: [f64; 3],
    pub nu_theta: f64,
    /// F_p (eq. Fdef).
    pub fp: f64,
    /// F_l = m l nu3 / M1 (eq. Fdef).
    pub fl: f64,
}

impl Kirchhoff {
    pub fn new(vehicle: Vehicle, nu: [f64; 3], nu_theta: f64) -> Self {
        Kirchhoff {
            vehicle,
            nu,
            nu_theta,
            fp: vehicle.fp(),
            fl: vehicle.fl(nu[2]),
        }
    }

    /// Gamma3 = sqrt(1 - |q|^2).
    pub fn gamma3<T: Real>(q1: T, q2: T) -> T {
        (T::cst(1.0) - q1 * q1 - q2 * q2).sqrt()
    }

    /// The shifted momenta (p~1, p~2) of eq. (shift).
    pub fn shifted_momenta<T: Real>(&self, x: [T; 4]) -> (T, T) {
        let v = &self.vehicle;
        let [q1, q2, p1, p2] = x;
        let c = |a: f64| T::cst(a);
        let f = c(1.0) / (c(1.0) + Self::gamma3(q1, q2));
        let (nt, k) = (c(self.nu_theta), v.m * v.l / v.m1);
        (
            p2 - f * q1 * nt - c(k * self.nu[1]),
            -p1 - f * q2 * nt + c(k * self.nu[0]),
        )
    }

    /// eq. (HamRed), term by term as printed (the constant -I1 F_p/M1 part of the coefficient
    /// of (nu . Gamma^-)^2 written as I1/(I1 M1 - m^2 l^2)).
    pub fn hamiltonian<T: Real>(&self, x: [T; 4]) -> T {
        let v = &self.vehicle;
        let [q1, q2, _, _] = x;
        let c = |a: f64| T::cst(a);
        let g3 = Self::gamma3(q1, q2);
        let ml = v.m * v.l;
        let (n1, n2, n3) = (c(self.nu[0]), c(self.nu[1]), c(self.nu[2]));
        let (pt1, pt2) = self.shifted_momenta(x);
        let ng = n1 * q1 + n2 * q2 - n3 * g3;
        let cross = q2 * pt1 - q1 * pt2;
        c(v.m1 / (2.0 * v.det())) * (pt1 * pt1 + pt2 * pt2 - cross * cross)
            + c(0.5 * (1.0 / v.m3 - v.i1 / v.det())) * ng * ng
            + c(ml / v.det()) * ((q1 * pt2 - q2 * pt1) * ng + n2 * pt1 - n1 * pt2)
            - c(v.mgl()) * g3
    }

    /// H0 = H(q1, q2, 0, 0).
    pub fn h0<T: Real>(&self, q1: T, q2: T) -> T {
        self.hamiltonian([q1, q2, T::cst(0.0), T::cst(0.0)])
    }

    /// H1 = (F_p/2)(p1^2 + p2^2 - (q1 p1 + q2 p2)^2): free motion on the unit sphere.
    pub fn h1<T: Real>(&self, x: [T; 4]) -> T {
        let [q1, q2, p1, p2] = x;
        let s = q1 * p1 + q2 * p2;
        T::cst(0.5 * self.fp) * (p1 * p1 + p2 * p2 - s * s)
    }

    /// H2 = F_p F_l (q1 p1 + q2 p2) Gamma3.
    pub fn h2<T: Real>(&self, x: [T; 4]) -> T {
        let [q1, q2, p1, p2] = x;
        T::cst(self.fp * self.fl) * (q1 * p1 + q2 * p2) * Self::gamma3(q1, q2)
    }

    /// H3 = -F_p nu^theta (p2 q1 - p1 q2)/(1 + Gamma3).
    pub fn h3<T: Real>(&self, x: [T; 4]) -> T {
        let [q1, q2, p1, p2] = x;
        T::cst(-self.fp * self.nu_theta) * (p2 * q1 - p1 * q2)
            / (T::cst(1.0) + Self::gamma3(q1, q2))
    }

    /// H0 + H1 + H2 + H3 (equal to eq. (HamRed); checked in the tests).
    pub fn split_sum<T: Real>(&self, x: [T; 4]) -> T {
        self.h0(x[0], x[1]) + self.h1(x) + self.h2(x) + self.h3(x)
    }

    /// H at a point, in f64.
    pub fn energy(&self, x: State) -> f64 {
        self.hamiltonian(x)
    }

    /// grad H0 (in q).
    pub fn grad_h0(&self, q1: f64, q2: f64) -> [f64; 2] {
        gradient(|[a, b]: [Dual<2>; 2]| self.h0(a, b), [q1, q2])
    }

    /// The Hamiltonian vector field X_H = (dH/dp, -dH/dq) of eq. (HamRed).
    pub fn vector_field(&self, x: State) -> State {
        hamiltonian_field(|y| self.hamiltonian(y), x)
    }

    /// q1 p2 - q2 p1: conserved at vertical nu (Remark rem:redso2mom).
    pub fn angular_momentum(x: State) -> f64 {
        x[0] * x[3] - x[1] * x[2]
    }

    /// r = |q|: the tilt of the symmetry axis (r = sin of the angle to the vertical).
    pub fn radius(x: State) -> f64 {
        x[0].hypot(x[1])
    }
}

/// The Hamiltonian vector field (dH/dp, -dH/dq) of any H written over [`Real`].
pub fn hamiltonian_field(h: impl Fn([Dual<4>; 4]) -> Dual<4>, x: State) -> State {
    let g = gradient(h, x);
    [g[2], g[3], -g[0], -g[1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(nu1: f64) -> Kirchhoff {
        Kirchhoff::new(Vehicle::numparams(), [nu1, -0.003, 1.5], 6.0)
    }

    #[test]
    fn splitting_sums_to_hamred_up_to_a_constant() {
        // Including non-vertical nu: only H0 sees nu1, nu2 (sec:splitting).
        for nu1 in [0.0, 0.01] {
            let m = model(nu1);
            let c = m.hamiltonian([0.0; 4]) - m.split_sum([0.0; 4]);
            for x in [
                [0.1, -0.2, 0.3, 0.05],
                [0.4, 0.3, -1.0, 2.0],
                [-0.05, 0.01, 0.7, -0.2],
            ] {
                let d = m.hamiltonian(x) - m.split_sum(x) - c;
                assert!(d.abs() < 1e-13, "nu1 {nu1}: {d}");
            }
        }
    }

    #[test]
    fn hamredvert_agrees_at_vertical_nu() {
        // eq. (HamRedVert) with eq. (Fdef), up to a constant.
        let v = Vehicle::numparams();
        let (nu3, nt) = (1.5, 6.0);
        let m = Kirchhoff::new(v, [0.0, 0.0, nu3], nt);
        let vert = |x: State| {
            let [q1, q2, p1, p2] = x;
            let g3 = (1.0 - q1 * q1 - q2 * q2).sqrt();
            let f = 1.0 / (1.0 + g3);
            let (fp, fq, fl) = (v.fp(), v.fq(nu3), v.fl(nu3));
            let r2 = q1 * q1 + q2 * q2;
            0.5 * fp
                * ((p1 + fl * g3 * q1 + nt * f * q2).powi(2) - (q1 * p1 + q2 * p2).powi(2)
                    + (p2 + fl * g3 * q2 - nt * f * q1).powi(2))
                + 0.5 * fq * r2
                + v.mgl() * (f - 0.5) * r2
                + 0.5 * fp * fl * fl * r2 * r2
        };
        let c = m.hamiltonian([0.0; 4]) - vert([0.0; 4]);
        for x in [[0.1, -0.2, 0.3, 0.05], [0.4, 0.3, -1.0, 2.0]] {
            let d = m.hamiltonian(x) - vert(x) - c;
            assert!(d.abs() < 1e-13, "{d}");
        }
    }

    #[test]
    fn origin_is_an_equilibrium_at_vertical_nu_only() {
        let vert = Kirchhoff::new(Vehicle::numparams(), [0.0, 0.0, 1.5], 6.0);
        assert!(vert.vector_field([0.0; 4]).iter().all(|v| v.abs() < 1e-15));
        let tilted = model(0.01);
        assert!(tilted.vector_field([0.0; 4]).iter().any(|v| v.abs() > 1e-4));
    }
}
