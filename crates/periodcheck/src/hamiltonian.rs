//! The true Hamiltonian of eq. (HamToBeNormaled) in closed form (not its Taylor expansion),
//! its vector field, and the quantities the comparison of the Remark after Theorem Th:KAMUWV
//! needs: the energy `H - H(0)` computed without cancellation, the linear normal-form
//! coordinates (Q1, P1, Q2, P2), the invariants w1..w4 and the SO(2) momentum
//! J = -w1 + w2 of eq. (linearmom).
//!
//! ```text
//! H = F/2 ((u1 + f q2)^2 - (q.u)^2 + (u2 - f q1)^2) - k/2 |q|^2 + mu (sqrt(1-|q|^2) + |q|^2/2)
//! F = f1 + f2,  k = f1 f2 / F,  f = 1/(1 + s),  s = sqrt(1 - |q|^2)
//! ```
//! (q1, q2, u1, u2) are canonical: dq/dt = dH/du, du/dt = -dH/dq.

use crate::working::Working;

/// A phase point (q1, q2, u1, u2).
pub type State<R> = [R; 4];

/// The parameters of eq. (HamToBeNormaled) and derived constants.
#[derive(Clone, Debug)]
pub struct Model<R> {
    pub f1: R,
    pub f2: R,
    pub mu: R,
    /// F = f1 + f2.
    pub sum: R,
    /// G = f1 - f2.
    pub diff: R,
    /// k = f1 f2 / (f1 + f2).
    pub k: R,
}

impl<R: Working> Model<R> {
    /// The model; `f1 > f2 > 0` is required (the paper's standing assumption).
    pub fn new(f1: R, f2: R, mu: R) -> Result<Model<R>, crate::Error> {
        if !(f2 > R::zero()) || !(f1 > f2) {
            return Err(crate::Error::Domain(format!(
                "need f1 > f2 > 0 (the assumption under eq. (HamToBeNormaled)); got f1 = {}, f2 = {}",
                f1.to_f64(),
                f2.to_f64()
            )));
        }
        if !mu.is_finite() {
            return Err(crate::Error::Domain("mu is not a finite number".into()));
        }
        let sum = f1.clone() + &f2;
        Ok(Model {
            diff: f1.clone() - &f2,
            k: f1.clone() * &f2 / &sum,
            f1,
            f2,
            mu,
            sum,
        })
    }

    /// The symplectic multiplier m = 4(f1-f2)(f1+f2) of the linear normal form: in
    /// (Q, P) the symplectic form is m (dQ1^dP1 + dQ2^dP2), so the true flow is the
    /// canonical flow of H/m and true frequencies are canonical ones divided by m.
    pub fn multiplier(&self) -> R {
        R::from_f64(4.0) * &self.diff * &self.sum
    }

    /// omega_j = m f_j, the frequencies of H2 in the paper's (canonical-bracket) convention.
    pub fn omegas(&self) -> (R, R) {
        let m = self.multiplier();
        (m.clone() * &self.f1, m * &self.f2)
    }

    /// The period T0 = 2 pi / (f1 - f2) of the linearised reduced motion.
    pub fn t0(&self) -> R {
        R::from_f64(2.0) * R::pi() / &self.diff
    }

    /// The vector field; `None` where |q| >= 1 (the Hamiltonian is not defined there).
    #[inline]
    pub fn rhs(&self, x: &State<R>) -> Option<State<R>> {
        let [q1, q2, u1, u2] = x;
        let rho = q1.clone() * q1 + q2.clone() * q2;
        let one = R::one();
        if !(rho < one) {
            return None;
        }
        let s = (one.clone() - &rho).sqrt();
        let ps = one.clone() + &s;
        let f = one / ps;
        // f'(rho) = 1/(2 s (1+s)^2)
        let fp = f.clone() * &f / (R::from_f64(2.0) * &s);
        let a = u1.clone() + f.clone() * q2;
        let b = u2.clone() - f.clone() * q1;
        let c = q1.clone() * u1 + q2.clone() * u2;
        let d = R::from_f64(2.0) * fp * (a.clone() * q2 - b.clone() * q1);
        // mu q (1 - 1/s) = -mu q rho / (s (1+s)), without cancellation
        let m = self.mu.clone() * rho * &f / s;
        let hq1 = self.sum.clone() * (q1.clone() * &d - b.clone() * &f - c.clone() * u1)
            - self.k.clone() * q1
            - m.clone() * q1;
        let hq2 = self.sum.clone() * (q2.clone() * &d + a.clone() * &f - c.clone() * u2)
            - self.k.clone() * q2
            - m * q2;
        Some([
            self.sum.clone() * (a - c.clone() * q1),
            self.sum.clone() * (b - c * q2),
            -hq1,
            -hq2,
        ])
    }

    /// H - H(0) (= H - mu), every term computed without cancellation:
    /// sqrt(1-rho) - 1 + rho/2 = -rho^2 / (2 (1+s)^2).
    pub fn energy(&self, x: &State<R>) -> Option<R> {
        let [q1, q2, u1, u2] = x;
        let rho = q1.clone() * q1 + q2.clone() * q2;
        let one = R::one();
        if !(rho < one) {
            return None;
        }
        let s = (one.clone() - &rho).sqrt();
        let f = one / (R::one() + s);
        let a = u1.clone() + f.clone() * q2;
        let b = u2.clone() - f.clone() * q1;
        let c = q1.clone() * u1 + q2.clone() * u2;
        let half = R::from_f64(0.5);
        Some(
            half.clone() * &self.sum * (a.clone() * &a - c.clone() * &c + b.clone() * &b)
                - half.clone() * &self.k * &rho
                - half * &self.mu * &rho * &rho * &f * &f,
        )
    }

    /// (Q1, P1, Q2, P2) with (q1, q2, u1, u2) = Q1 e1 + P1 e2 + Q2 e3 + P2 e4
    /// (step 2 of the proof of Theorem Th:KAMUWV).
    pub fn to_qp(&self, x: &State<R>) -> [R; 4] {
        let [q1, q2, u1, u2] = x;
        let half = R::from_f64(0.5);
        let two_sum = R::from_f64(2.0) * &self.sum;
        let a = q1.clone() / &two_sum;
        let b = q2.clone() / &two_sum;
        let c = u2.clone() / &self.diff;
        let d = u1.clone() / &self.diff;
        [
            half.clone() * (a.clone() - &c),
            half.clone() * (b.clone() + &d),
            half.clone() * (b - &d),
            half * (a + &c),
        ]
    }

    /// (q1, q2, u1, u2) from (Q1, P1, Q2, P2).
    pub fn from_qp(&self, y: &[R; 4]) -> State<R> {
        let [qq1, pp1, qq2, pp2] = y;
        let f2 = R::from_f64(2.0) * &self.sum;
        let g = &self.diff;
        [
            f2.clone() * (qq1.clone() + pp2),
            f2 * (pp1.clone() + qq2),
            g.clone() * (pp1.clone() - qq2),
            g.clone() * (pp2.clone() - qq1),
        ]
    }

    /// The invariants (w1, w2, w3, w4) of step 3, in the linear normal-form coordinates.
    pub fn invariants(&self, x: &State<R>) -> [R; 4] {
        let [a, b, c, d] = self.to_qp(x);
        let half = R::from_f64(0.5);
        let r = frac_1_sqrt_2::<R>();
        [
            half.clone() * (a.clone() * &a + b.clone() * &b),
            half * (c.clone() * &c + d.clone() * &d),
            r.clone() * (a.clone() * &c - b.clone() * &d),
            r * (a * d + c * b),
        ]
    }

    /// The SO(2) momentum J = -w1 + w2 of eq. (linearmom), computed as
    /// (q1 u2 - q2 u1) / m, which is the same quadratic form without cancellation.
    pub fn momentum(&self, x: &State<R>) -> R {
        let [q1, q2, u1, u2] = x;
        (q1.clone() * u2 - q2.clone() * u1) / self.multiplier()
    }
}

/// 1/sqrt(2) to working precision: the f64 value and Newton steps for `r^2 = 1/2`
/// (one step doubles the digits: one for double-double, as before, more for multiprecision).
pub fn frac_1_sqrt_2<R: Working>() -> R {
    let mut r = R::from_f64(std::f64::consts::FRAC_1_SQRT_2);
    let mut digits = 53.0f64;
    loop {
        r = r.clone() + (R::from_f64(0.5) - r.clone() * &r) * &r;
        digits *= 2.0;
        if 2f64.powf(-digits) <= R::UNIT_ROUNDOFF {
            return r;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::DD;

    fn paper<R: Working>() -> Model<R> {
        let f1 = R::from_f64(5.0).sqrt() / R::from_f64(2.0);
        Model::new(f1, R::one(), R::from_f64(0.5)).unwrap()
    }

    #[test]
    fn vector_field_is_the_gradient_of_the_energy() {
        let m = paper::<DD>();
        let x: State<DD> = [0.05, 0.1, -0.075, 0.02].map(DD::from_f64);
        let v = m.rhs(&x).unwrap();
        let h = DD::from_f64(1e-12);
        for i in 0..4 {
            let mut xp = x;
            let mut xm = x;
            xp[i] += h;
            xm[i] -= h;
            let dh = (m.energy(&xp).unwrap() - m.energy(&xm).unwrap()) / (DD::from_f64(2.0) * h);
            // dq/dt = dH/du, du/dt = -dH/dq
            let want = if i < 2 { -v[i + 2] } else { v[i - 2] };
            assert!((dh - want).abs().to_f64() < 1e-18, "component {i}");
        }
    }

    #[test]
    fn energy_is_stable_near_the_origin() {
        let m = paper::<f64>();
        let md = paper::<DD>();
        let x = [0.5e-4, 1e-4, -0.75e-4, 0.0];
        let e = m.energy(&x).unwrap();
        let ed = md.energy(&x.map(DD::from_f64)).unwrap();
        assert!(((e - ed.to_f64()) / e).abs() < 1e-14);
        assert!(m.energy(&[1.0, 0.0, 0.0, 0.0]).is_none());
        assert!(m.rhs(&[0.8, 0.7, 0.0, 0.0]).is_none());
    }

    #[test]
    fn coordinates_and_momentum() {
        let m = paper::<f64>();
        let x = [0.3, -0.2, 0.7, 0.1];
        let y = m.from_qp(&m.to_qp(&x));
        for i in 0..4 {
            assert!((x[i] - y[i]).abs() < 1e-15);
        }
        let w = m.invariants(&x);
        assert!((m.momentum(&x) - (w[1] - w[0])).abs() < 1e-14);
        // relation (35): 2 w1 w2 = w3^2 + w4^2
        assert!((2.0 * w[0] * w[1] - w[2] * w[2] - w[3] * w[3]).abs() < 1e-14);
        // quadratic part: H ~ omega1 w1 - omega2 w2 (paper's multiplier is 1 here)
        let xs = x.map(|v| v * 1e-5);
        let ws = m.invariants(&xs);
        let (o1, o2) = m.omegas();
        let h2 = o1 * ws[0] - o2 * ws[1];
        assert!(((m.energy(&xs).unwrap() - h2) / h2).abs() < 1e-8);
        assert!(Model::new(1.0, 1.0, 0.5).is_err());
        assert!(Model::new(1.0, 2.0, 0.5).is_err());
        assert!(Model::new(2.0, 0.0, 0.5).is_err());
    }
}
