//! The period T(eps) of the SO(2)-reduced motion of eq. (HamToBeNormaled), by integrating
//! the full 4-dimensional system and locating the first return of the reduced state.
//!
//! The reduced motion (Remark after Theorem Th:KAMUWV) is the motion of the SO(2)
//! invariants (w1, w2, w3, w4) of step 3: as functions of time along any orbit they are
//! exactly T-periodic, while the 4-dimensional motion itself is only quasi-periodic. To
//! first order (w3, w4) rotates about the origin with frequency
//! (dH/dw1 + dH/dw2)/m (m the symplectic multiplier), so the section is the half-line
//! through the initial (w3, w4):
//! `g = w3(0) w4 - w4(0) w3 = 0`, crossed in the direction it leaves at t = 0. A
//! candidate return is accepted only if all four invariants are back to their initial values
//! (to 1e-6 relative), so a wobbling reduced orbit cannot stop the clock early.
//!
//! Initial data: the paper's `eps q0, eps p0` are (q1, q2) and (u1, u2) of
//! eq. (HamToBeNormaled) (see [`Coords`]); this is what reproduces Table nf-ok-table.

use crate::error::Error;
use crate::hamiltonian::{Model, State};
use crate::integrator::{Event, IntegError, Solver};
use crate::working::Working;

/// Which coordinates the initial data `(eps q0, eps p0)` are given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coords {
    /// q = eps q0, u = eps p0 in eq. (HamToBeNormaled): the paper's choice (it reproduces
    /// every printed T(eps) digit).
    Qu,
    /// (Q1, Q2) = eps q0, (P1, P2) = eps p0 in the linear normal-form coordinates (does not
    /// reproduce the table: T/T0 = 0.99995886 at eps = 1e-4 instead of 0.99954106).
    Qp,
}

/// The initial state for `eps, q0, p0`.
pub fn initial_state<R: Working>(
    m: &Model<R>,
    coords: Coords,
    eps: R,
    q0: [R; 2],
    p0: [R; 2],
) -> State<R> {
    let [q1, q2] = q0;
    let [p1, p2] = p0;
    let e = |v: R| eps.clone() * v;
    match coords {
        Coords::Qu => [e(q1), e(q2), e(p1), e(p2)],
        Coords::Qp => m.from_qp(&[e(q1), e(p1), e(q2), e(p2)]),
    }
}

/// The section `w3(0) w4 - w4(0) w3` (normalised by |(w3, w4)(0)|^2).
pub struct Section<R> {
    model: Model<R>,
    a0: R,
    b0: R,
    r: R,
}

impl<R: Working> Section<R> {
    pub fn through(model: &Model<R>, x0: &State<R>) -> Section<R> {
        let w = model.invariants(x0);
        let n = w[2].clone() * &w[2] + w[3].clone() * &w[3];
        Section {
            model: model.clone(),
            a0: w[2].clone() / &n,
            b0: w[3].clone() / n,
            r: crate::hamiltonian::frac_1_sqrt_2(),
        }
    }
}

impl<R: Working> Event<R, 4> for Section<R> {
    fn value(&self, x: &State<R>) -> R {
        let [_, _, w3, w4] = self.model.invariants(x);
        self.a0.clone() * w4 - self.b0.clone() * w3
    }
    fn rate(&self, x: &State<R>, fx: &State<R>) -> R {
        // (Q, P) is linear in x, so its rate is the same map applied to f(x)
        let [a, b, c, d] = self.model.to_qp(x);
        let [da, db, dc, dd] = self.model.to_qp(fx);
        let w3 = self.r.clone()
            * (da.clone() * &c + a.clone() * &dc - db.clone() * &d - b.clone() * &dd);
        let w4 = self.r.clone() * (da * d + a * dd + dc * b + c * db);
        self.a0.clone() * w4 - self.b0.clone() * w3
    }
}

/// A computed reduced period.
#[derive(Clone, Debug)]
pub struct Period<R> {
    pub t: R,
    /// Accepted steps, rejected steps, vector-field evaluations.
    pub stats: (usize, usize, usize),
}

/// The period of the reduced motion through `x0`, with the integrator settings of the
/// precision (`R::GBS_STAGES` stages, tolerance `R::GBS_RTOL`).
pub fn reduced_period<R: Working>(m: &Model<R>, x0: &State<R>) -> Result<Period<R>, Error> {
    reduced_period_with(m, x0, R::GBS_STAGES, R::GBS_RTOL)
}

/// [`reduced_period`] with a given number of extrapolation stages and step tolerance (for
/// convergence studies).
pub fn reduced_period_with<R: Working>(
    m: &Model<R>,
    x0: &State<R>,
    stages: usize,
    rtol: f64,
) -> Result<Period<R>, Error> {
    let rho = x0[0].clone() * &x0[0] + x0[1].clone() * &x0[1];
    if !(rho < R::one()) {
        return Err(Error::Domain(format!(
            "the initial point has |q| = {:.6} >= 1, outside the domain of eq. (HamToBeNormaled)",
            rho.to_f64().sqrt()
        )));
    }
    if x0.iter().all(|v| *v == R::zero()) {
        return Err(Error::Domain(
            "the initial point is the equilibrium itself: eps, q0 or p0 is zero".into(),
        ));
    }
    let w0 = m.invariants(x0);
    let size = w0[0].clone() + &w0[1];
    let rad2 = w0[2].clone() * &w0[2] + w0[3].clone() * &w0[3];
    if !(rad2.to_f64() > 1e-12 * size.to_f64() * size.to_f64()) {
        return Err(Error::Domain("the initial point is (nearly) on a relative equilibrium w1 = 0 or w2 = 0 (w3 = w4 = 0): its reduced period is not defined".into()));
    }
    let sec = Section::through(m, x0);
    let f = |x: &State<R>| m.rhs(x);
    let fx0 = f(x0).ok_or_else(|| {
        Error::Domain("the vector field is undefined at the initial point".into())
    })?;
    let rate = sec.rate(x0, &fx0);
    let dir = if rate > R::zero() { 1.0 } else { -1.0 };
    let fast = R::from_f64(2.0) * R::pi() / &m.f1;
    let t0 = m.t0();
    let mut solver = Solver::for_precision(fast.clone() * R::from_f64(0.5));
    solver.gbs = crate::integrator::Gbs::new(stages);
    solver.rtol = rtol;
    let scale = w0.iter().fold(0.0f64, |s, v| s.max(v.to_f64().abs()));
    let accept = |_t: R, x: &State<R>| {
        let w = m.invariants(x);
        (0..4).all(|i| (w[i].clone() - &w0[i]).to_f64().abs() <= 1e-6 * scale)
    };
    let hit = solver
        .until_event(&f, x0, fast * R::from_f64(0.02), t0 * R::from_f64(50.0), &sec, dir, accept)
        .map_err(|e| match e {
            IntegError::NoEvent(_) => Error::Integration(format!("{e} (50 T0): the orbit is too far from the equilibrium for a periodic reduced motion")),
            _ => Error::Integration(e.to_string()),
        })?;
    Ok(Period {
        t: hit.t,
        stats: solver.stats.get(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::DD;

    fn paper<R: Working>() -> Model<R> {
        Model::new(
            R::from_f64(5.0).sqrt() / R::from_f64(2.0),
            R::one(),
            R::from_f64(0.5),
        )
        .unwrap()
    }
    fn x0<R: Working>(m: &Model<R>, eps: f64, c: Coords) -> State<R> {
        let q0 = [R::from_f64(0.5), R::one()];
        let p0 = [R::from_f64(-0.75), R::zero()];
        initial_state(m, c, R::from_f64(eps), q0, p0)
    }

    #[test]
    fn small_orbits_have_nearly_the_linear_period() {
        let m = paper::<f64>();
        let p = reduced_period(&m, &x0(&m, 1e-6, Coords::Qu)).unwrap();
        assert!((p.t / m.t0() - 1.0).abs() < 1e-7, "{}", p.t / m.t0());
    }

    #[test]
    fn the_paper_means_q_u_coordinates() {
        // Table nf-ok-table, 10^4 eps = 1: T/T0 = .9995410553688
        let m = paper::<f64>();
        let qu = reduced_period(&m, &x0(&m, 1e-4, Coords::Qu)).unwrap().t / m.t0();
        let qp = reduced_period(&m, &x0(&m, 1e-4, Coords::Qp)).unwrap().t / m.t0();
        assert!((qu - 0.9995410553688).abs() < 2e-13, "{qu}");
        assert!((qp - 0.9995410553688).abs() > 1e-5, "{qp}");
    }

    #[test]
    fn energy_and_momentum_are_conserved_at_the_return() {
        let m = paper::<DD>();
        let x = x0(&m, 8e-4, Coords::Qu);
        let f = |y: &State<DD>| m.rhs(y);
        let sec = Section::through(&m, &x);
        let s = Solver::for_precision(DD::from_f64(2.0));
        let hit = s
            .until_event(
                &f,
                &x,
                DD::from_f64(0.1),
                DD::from_f64(100.0),
                &sec,
                if sec.rate(&x, &f(&x).unwrap()) > DD::zero() {
                    1.0
                } else {
                    -1.0
                },
                |_, _| true,
            )
            .unwrap();
        let (e0, e1) = (m.energy(&x).unwrap(), m.energy(&hit.x).unwrap());
        assert!(
            ((e1 - e0) / e0).abs().to_f64() < 1e-24,
            "{:e}",
            ((e1 - e0) / e0).to_f64()
        );
        let (j0, j1) = (m.momentum(&x), m.momentum(&hit.x));
        assert!(((j1 - j0) / j0).abs().to_f64() < 1e-25);
        // the reduced state has returned
        let (w0, w1) = (m.invariants(&x), m.invariants(&hit.x));
        for i in 0..4 {
            assert!(Working::abs(&(w1[i] - w0[i])).to_f64() < 1e-25 * w0[0].to_f64());
        }
    }

    #[test]
    fn bad_initial_data() {
        let m = paper::<f64>();
        assert!(reduced_period(&m, &x0(&m, 2.0, Coords::Qu)).is_err());
        assert!(reduced_period(&m, &[0.0; 4]).is_err());
        // w2 = 0: Q2 = P2 = 0
        assert!(reduced_period(&m, &m.from_qp(&[1e-4, 0.0, 0.0, 0.0])).is_err());
    }
}
