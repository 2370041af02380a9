//! The exact flows F^{H_s}_t of H0, H1, H2, H3 and the second-order composition of Section
//! "Splitting method" (sec:splitting):
//! G_{dt/2} F0_{dt/2} F3_{dt/2} F2_{dt/2} F1_{dt} F2_{dt/2} F3_{dt/2} F0_{dt/2} G_{dt/2}.
//!
//! A flow that would leave the chart (the upper hemisphere, r < 1) returns NaNs, which the
//! callers report as an error.

use crate::dissipation::Dissipation;
use crate::hamiltonian::{Kirchhoff, State};

const NAN4: State = [f64::NAN; 4];

/// H0 depends on q only: p -> p - t grad H0(q).
pub fn flow_h0(m: &Kirchhoff, x: State, t: f64) -> State {
    let g = m.grad_h0(x[0], x[1]);
    [x[0], x[1], x[2] - t * g[0], x[3] - t * g[1]]
}

/// sin(w t)/w, continuous at w = 0.
fn sinc_t(w: f64, t: f64) -> f64 {
    let z = w * t;
    if z.abs() < 1e-6 {
        t * (1.0 - z * z / 6.0)
    } else {
        z.sin() / w
    }
}

/// H1: a particle of mass 1/F_p on the unit sphere, x = (q1, q2, Gamma3), moves on a great
/// circle at constant speed w = |v|: x(t) = x cos wt + v sin(wt)/w. The velocity is
/// q' = F_p (p - (q.p) q), x3' = -(q.q')/x3, and p = (q' - q x3'/x3)/F_p inverts it.
pub fn flow_h1(m: &Kirchhoff, x: State, t: f64) -> State {
    let [q1, q2, p1, p2] = x;
    let x3 = (1.0 - q1 * q1 - q2 * q2).sqrt();
    let s = q1 * p1 + q2 * p2;
    let (v1, v2) = (m.fp * (p1 - s * q1), m.fp * (p2 - s * q2));
    let v3 = -(q1 * v1 + q2 * v2) / x3;
    let w = (v1 * v1 + v2 * v2 + v3 * v3).sqrt();
    let (c, sn) = ((w * t).cos(), sinc_t(w, t));
    let ws = w * w * sn; // w sin(wt)
    let (y1, y2, y3) = (q1 * c + v1 * sn, q2 * c + v2 * sn, x3 * c + v3 * sn);
    if y3 <= 0.0 {
        return NAN4;
    }
    let (u1, u2, u3) = (-q1 * ws + v1 * c, -q2 * ws + v2 * c, -x3 * ws + v3 * c);
    [
        y1,
        y2,
        (u1 - y1 * u3 / y3) / m.fp,
        (u2 - y2 * u3 / y3) / m.fp,
    ]
}

/// H2 = kappa (q.p) Gamma3, kappa = F_p F_l. q moves radially, r = sin(theta) with
/// theta' = kappa sin(theta), so tan(theta/2) = tan(theta0/2) e^{kappa t}; q(t) = rho q0 with
/// rho = r/r0. The transverse part of p scales by 1/rho (from q1 p2 - q2 p1 = const) and
/// the radial part keeps (q.p) Gamma3 = H2/kappa:
/// p(t) = (p0 + (q0.p0) q0 (rho^2 - 1)/(Gamma3 (Gamma30 + Gamma3)))/rho.
pub fn flow_h2(m: &Kirchhoff, x: State, t: f64) -> State {
    flow_h2_exp(x, (m.fp * m.fl * t).exp())
}

/// [`flow_h2`] given e^{kappa t} (constant for a fixed step).
pub fn flow_h2_exp(x: State, e: f64) -> State {
    let [q1, q2, p1, p2] = x;
    let r2 = q1 * q1 + q2 * q2;
    let g30 = (1.0 - r2).sqrt();
    let tau2 = r2 / ((1.0 + g30) * (1.0 + g30)) * e * e;
    if tau2 >= 1.0 {
        return NAN4;
    }
    let rho = 2.0 * e / ((1.0 + g30) * (1.0 + tau2));
    let g3 = (1.0 - tau2) / (1.0 + tau2);
    let k = (q1 * p1 + q2 * p2) * (rho * rho - 1.0) / (g3 * (g30 + g3));
    [q1 * rho, q2 * rho, (p1 + k * q1) / rho, (p2 + k * q2) / rho]
}

/// H3 = -beta(|q|^2) L with L = q1 p2 - q2 p1 and beta = F_p nu^theta/(1 + Gamma3): |q| and L
/// are conserved, q rotates clockwise at rate beta and
/// p(t) = Rot(-beta t)(p0 + 2 beta' L t q0), 2 beta' = F_p nu^theta/(Gamma3 (1 + Gamma3)^2).
pub fn flow_h3(m: &Kirchhoff, x: State, t: f64) -> State {
    let [q1, q2, p1, p2] = x;
    let g3 = (1.0 - q1 * q1 - q2 * q2).sqrt();
    let beta = m.fp * m.nu_theta / (1.0 + g3);
    let db2 = beta / (g3 * (1.0 + g3));
    let l = q1 * p2 - q2 * p1;
    let (s, c) = (beta * t).sin_cos();
    let (a1, a2) = (p1 + db2 * l * t * q1, p2 + db2 * l * t * q2);
    [
        c * q1 + s * q2,
        -s * q1 + c * q2,
        c * a1 + s * a2,
        -s * a1 + c * a2,
    ]
}

/// The one-step map of the splitting method with step dt and dissipation eps.
#[derive(Clone, Copy, Debug)]
pub struct Splitting {
    pub model: Kirchhoff,
    pub dt: f64,
    pub eps: f64,
    /// Which dissipation field G is the flow of (eq. dvf2 by default).
    pub dissipation: Dissipation,
    /// e^{F_p F_l dt/2}
    e_half: f64,
}

impl Splitting {
    /// With the paper's dissipation eps R, eq. (dvf2).
    pub fn new(model: Kirchhoff, dt: f64, eps: f64) -> Self {
        Self::with_dissipation(model, dt, eps, Dissipation::Dvf2)
    }

    pub fn with_dissipation(model: Kirchhoff, dt: f64, eps: f64, dissipation: Dissipation) -> Self {
        Splitting {
            model,
            dt,
            eps,
            dissipation,
            e_half: (model.fp * model.fl * dt / 2.0).exp(),
        }
    }

    /// G_{h} F0_{h} F3_{h} F2_{h} F1_{dt} F2_{h} F3_{h} F0_{h} G_{h}, h = dt/2 (symmetric,
    /// so the order of application is immaterial).
    pub fn step(&self, x: State) -> State {
        let (m, h) = (&self.model, 0.5 * self.dt);
        let g = self.dissipation;
        let x = g.flow(m, x, h, self.eps);
        let x = flow_h0(m, x, h);
        let x = flow_h3(m, x, h);
        let x = flow_h2_exp(x, self.e_half);
        let x = flow_h1(m, x, self.dt);
        let x = flow_h2_exp(x, self.e_half);
        let x = flow_h3(m, x, h);
        let x = flow_h0(m, x, h);
        g.flow(m, x, h, self.eps)
    }
}
