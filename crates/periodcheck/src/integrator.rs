//! A high-order explicit integrator generic over [`Real`]: Gragg–Bulirsch–Stoer
//! extrapolation of the modified midpoint rule (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! §II.9), fixed number of stages `K` (order `2K`, step sequence `n_j = 2j`), step size
//! controlled from the difference of the last two diagonal entries of the extrapolation
//! tableau, and event location by Newton's method on the step size (each Newton iterate is
//! one extrapolated step from the start of the step, so an event time is as accurate as the
//! steps themselves).
//!
//! All coefficients are small rationals, so the method is equally accurate in `f64` and in
//! double-double: no transcribed Butcher tableau limits the precision.

use crate::working::Working;

/// The extrapolation coefficients for `K` stages.
#[derive(Clone, Debug)]
pub struct Gbs<R> {
    /// Substep counts n_j = 2(j+1), j = 0..K.
    pub n: Vec<usize>,
    /// `coef[j][l-1] = n_{j-l}^2 / (n_j^2 - n_{j-l}^2)` for 1 <= l <= j.
    coef: Vec<Vec<R>>,
}

/// What an integration can run into.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegError {
    /// The vector field is undefined (the orbit left its domain) at this time.
    Domain(f64),
    /// The step size fell below the working precision at this time.
    StepTooSmall(f64),
    /// No accepted event before the final time.
    NoEvent(f64),
    /// Too many steps.
    TooManySteps(usize),
}

impl std::fmt::Display for IntegError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegError::Domain(t) => write!(
                f,
                "the orbit leaves the domain |q| < 1 of eq. (HamToBeNormaled) at t = {t:.6}"
            ),
            IntegError::StepTooSmall(t) => write!(f, "the step size underflowed at t = {t:.6}"),
            IntegError::NoEvent(t) => {
                write!(f, "the reduced motion did not return before t = {t:.6}")
            }
            IntegError::TooManySteps(n) => write!(f, "no return after {n} steps"),
        }
    }
}

/// A scalar function of the state whose zeros are events.
pub trait Event<R, const N: usize> {
    fn value(&self, x: &[R; N]) -> R;
    /// d/dt of `value` along the flow, given `fx = f(x)`.
    fn rate(&self, x: &[R; N], fx: &[R; N]) -> R;
}

impl<R: Working> Gbs<R> {
    pub fn new(stages: usize) -> Gbs<R> {
        let k = stages.max(2);
        let n: Vec<usize> = (1..=k).map(|j| 2 * j).collect();
        let coef = (0..k)
            .map(|j| {
                (1..=j)
                    .map(|l| {
                        let a = (n[j - l] * n[j - l]) as i64;
                        let b = (n[j] * n[j]) as i64 - a;
                        R::from_i64(a) / R::from_i64(b)
                    })
                    .collect()
            })
            .collect();
        Gbs { n, coef }
    }

    /// Order of the extrapolated result.
    pub fn order(&self) -> usize {
        2 * self.n.len()
    }

    /// Right-hand-side evaluations per step.
    pub fn evals_per_step(&self) -> usize {
        1 + self.n.iter().map(|n| n - 1).sum::<usize>()
    }

    /// One extrapolated step of size `h` from `x` (with `fx = f(x)`): the new state and the
    /// error estimate (componentwise difference of the last two diagonal entries).
    pub fn step<const N: usize, F>(
        &self,
        f: &F,
        x: &[R; N],
        fx: &[R; N],
        h: R,
    ) -> Option<([R; N], [R; N])>
    where
        F: Fn(&[R; N]) -> Option<[R; N]>,
    {
        let (d, err) = self.increment(f, x, fx, h)?;
        let mut y = x.clone();
        for i in 0..N {
            y[i] += &d[i];
        }
        Some((y, err))
    }

    /// The increment `x(h) - x` of one extrapolated step, and the error estimate. The midpoint
    /// recurrence runs on increments (small numbers), so its roundings are relative to the
    /// increment rather than to the state; the caller adds the increment to the state once
    /// per step (with compensated summation in [`Solver::until_event`]).
    pub fn increment<const N: usize, F>(
        &self,
        f: &F,
        x: &[R; N],
        fx: &[R; N],
        h: R,
    ) -> Option<([R; N], [R; N])>
    where
        F: Fn(&[R; N]) -> Option<[R; N]>,
    {
        let k = self.n.len();
        let mut rows: Vec<[R; N]> = Vec::with_capacity(k);
        let mut prev: Vec<[R; N]> = Vec::new();
        let two = R::from_f64(2.0);
        for j in 0..k {
            let nj = self.n[j];
            let hs = h.clone() / R::from_i64(nj as i64);
            let h2 = two.clone() * &hs;
            let mut d0: [R; N] = std::array::from_fn(|_| R::zero());
            let mut d1: [R; N] = std::array::from_fn(|i| hs.clone() * &fx[i]);
            for _ in 1..nj {
                let mut z = x.clone();
                for i in 0..N {
                    z[i] += &d1[i];
                }
                let fz = f(&z)?;
                let mut d2 = d0;
                for i in 0..N {
                    d2[i] += h2.clone() * &fz[i];
                }
                d0 = d1;
                d1 = d2;
            }
            // Neville: row j of the tableau from row j-1
            rows.clear();
            rows.push(d1);
            for l in 1..=j {
                let c = &self.coef[j][l - 1];
                let a = &rows[l - 1];
                let b = &prev[l - 1];
                let t: [R; N] = std::array::from_fn(|i| a[i].clone() + (a[i].clone() - &b[i]) * c);
                rows.push(t);
            }
            std::mem::swap(&mut prev, &mut rows);
        }
        let err: [R; N] = std::array::from_fn(|i| prev[k - 1][i].clone() - &prev[k - 2][i]);
        let best = prev.swap_remove(k - 1);
        Some((best, err))
    }
}

/// Adaptive driver with event location.
#[derive(Clone, Debug)]
pub struct Solver<R> {
    pub gbs: Gbs<R>,
    /// Relative tolerance per step, against the size of the state.
    pub rtol: f64,
    pub h_max: R,
    pub max_steps: usize,
    /// Statistics of the last run: accepted steps, rejected steps, vector-field evaluations.
    pub stats: std::cell::Cell<(usize, usize, usize)>,
}

/// The result of [`Solver::until_event`].
#[derive(Clone, Debug)]
pub struct Hit<R, const N: usize> {
    pub t: R,
    pub x: [R; N],
}

impl<R: Working> Solver<R> {
    /// A solver with the stage count and tolerance suited to `R` (`R::GBS_STAGES`,
    /// `R::GBS_RTOL`: the estimate is the error of the order-(2K-2) entry, far above the
    /// error of the accepted order-2K one, and must stay above rounding noise).
    pub fn for_precision(h_max: R) -> Solver<R> {
        Solver {
            gbs: Gbs::new(R::GBS_STAGES),
            rtol: R::GBS_RTOL,
            h_max,
            max_steps: 1_000_000,
            stats: std::cell::Cell::new((0, 0, 0)),
        }
    }

    fn err_norm<const N: usize>(&self, err: &[R; N], scale: f64) -> f64 {
        let mut m = 0.0f64;
        for e in err {
            m = m.max(e.to_f64().abs());
        }
        m / (self.rtol * scale)
    }

    /// Integrates `x' = f(x)` from `(0, x0)` until the first zero of `event` crossed in
    /// direction `dir` (+1: from negative to positive) after the first step, for which
    /// `accept(t, x)` holds; stops with [`IntegError::NoEvent`] at `t_max`.
    #[allow(clippy::too_many_arguments)]
    pub fn until_event<const N: usize, F, E, A>(
        &self,
        f: &F,
        x0: &[R; N],
        h0: R,
        t_max: R,
        event: &E,
        dir: f64,
        mut accept: A,
    ) -> Result<Hit<R, N>, IntegError>
    where
        F: Fn(&[R; N]) -> Option<[R; N]>,
        E: Event<R, N>,
        A: FnMut(R, &[R; N]) -> bool,
    {
        let scale0 = x0
            .iter()
            .fold(0.0f64, |m, v| m.max(v.to_f64().abs()))
            .max(f64::MIN_POSITIVE);
        let expo = 1.0 / (self.gbs.order() as f64 - 1.0);
        let evals = self.gbs.evals_per_step();
        let (mut acc, mut rej, mut nfe) = (0usize, 0usize, 0usize);
        let mut t = R::zero();
        let mut x = x0.clone();
        let mut fx = f(&x).ok_or(IntegError::Domain(0.0))?;
        nfe += 1;
        let mut g = event.value(&x);
        let mut h = h0.min(self.h_max.clone());
        let mut streak = 0usize;
        let mut comp: [R; N] = std::array::from_fn(|_| R::zero());
        let dir_r = R::from_f64(dir);
        let result = loop {
            if acc + rej > self.max_steps {
                break Err(IntegError::TooManySteps(acc + rej));
            }
            if t >= t_max {
                break Err(IntegError::NoEvent(t.to_f64()));
            }
            if h.to_f64().abs() < 16.0 * R::UNIT_ROUNDOFF * (1.0 + t.to_f64().abs()) {
                break Err(IntegError::StepTooSmall(t.to_f64()));
            }
            let trial = self.gbs.increment(f, &x, &fx, h.clone()).map(|(d, e)| {
                // compensated (Kahan) summation of the increments into the state
                let mut xn = x.clone();
                let mut cn = comp.clone();
                for i in 0..N {
                    let y = d[i].clone() - &comp[i];
                    xn[i] = x[i].clone() + &y;
                    cn[i] = (xn[i].clone() - &x[i]) - y;
                }
                (xn, e, cn)
            });
            nfe += evals - 1;
            let Some((xn, err, cn)) = trial else {
                // the midpoint stages left the domain: retry smaller, and give up when tiny
                rej += 1;
                h *= R::from_f64(0.25);
                if h.to_f64().abs() < 1e-10 * (1.0 + t.to_f64().abs()) {
                    break Err(IntegError::Domain(t.to_f64()));
                }
                continue;
            };
            let scale = xn.iter().fold(scale0, |m, v| m.max(v.to_f64().abs()));
            // after repeated rejections the estimate is rounding noise: relax this step's
            // tolerance tenfold each further time rather than shrink the step to nothing
            let relax = if streak >= 6 {
                10f64.powi((streak - 5).min(6) as i32)
            } else {
                1.0
            };
            let en = self.err_norm(&err, scale) / relax;
            let fac = if en == 0.0 {
                4.0
            } else {
                (0.9 * en.powf(-expo)).clamp(0.2, 4.0)
            };
            if en > 1.0 || !en.is_finite() {
                rej += 1;
                streak += 1;
                h *= R::from_f64(if en.is_finite() { fac.min(0.9) } else { 0.25 });
                continue;
            }
            let Some(fxn) = f(&xn) else {
                break Err(IntegError::Domain((t + &h).to_f64()));
            };
            nfe += 1;
            acc += 1;
            streak = 0;
            let gn = event.value(&xn);
            if acc > 1 && g.clone() * &dir_r <= R::zero() && gn.clone() * &dir_r > R::zero() {
                // locate the zero in (0, h] by safeguarded Newton on the step size
                let (mut lo, mut hi) = (R::zero(), h.clone());
                let mut tau = h.clone() * &g / (g.clone() - &gn);
                let mut best: Option<([R; N], R)> = None;
                for _ in 0..60 {
                    let Some((xt, _)) = self.gbs.step(f, &x, &fx, tau.clone()) else {
                        break;
                    };
                    let Some(ft) = f(&xt) else { break };
                    nfe += evals;
                    let gt = event.value(&xt);
                    let rate = event.rate(&xt, &ft);
                    best = Some((xt, tau.clone()));
                    if gt == R::zero() {
                        break;
                    }
                    if gt.clone() * &dir_r < R::zero() {
                        lo = tau.clone();
                    } else {
                        hi = tau.clone();
                    }
                    // Newton's iterate if it stays inside the bracket, else bisection (a zero
                    // rate, which f64 turns into an infinite step, bisects)
                    let newton = (rate != R::zero()).then(|| tau.clone() - gt / rate);
                    let next = match newton {
                        Some(n) if n > lo && n < hi && n.is_finite() => n,
                        _ => R::from_f64(0.5) * (lo.clone() + &hi),
                    };
                    let d = (next.clone() - &tau).abs().to_f64();
                    tau = next;
                    if d <= 4.0 * R::UNIT_ROUNDOFF * (t.clone() + &tau).to_f64().abs() {
                        if let Some((xt, _)) = self.gbs.step(f, &x, &fx, tau.clone()) {
                            nfe += evals;
                            best = Some((xt, tau.clone()));
                        }
                        break;
                    }
                }
                if let Some((xt, tau)) = best {
                    let at = t.clone() + &tau;
                    if accept(at.clone(), &xt) {
                        break Ok(Hit { t: at, x: xt });
                    }
                }
            }
            t += &h;
            x = xn;
            comp = cn;
            fx = fxn;
            g = gn;
            h = (h * R::from_f64(fac)).min(self.h_max.clone());
            if t.clone() + &h > t_max {
                h = (t_max.clone() - &t).max(h * R::from_f64(0.01));
            }
        };
        self.stats.set((acc, rej, nfe));
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kamnf_poly::DD;

    /// Harmonic oscillator x'' = -x.
    fn osc<R: Working>(x: &[R; 2]) -> Option<[R; 2]> {
        Some([x[1].clone(), -x[0].clone()])
    }

    struct Crossing;
    impl<R: Working> Event<R, 2> for Crossing {
        fn value(&self, x: &[R; 2]) -> R {
            x[1].clone()
        }
        fn rate(&self, _x: &[R; 2], fx: &[R; 2]) -> R {
            fx[1].clone()
        }
    }

    #[test]
    fn order_of_accuracy_on_the_harmonic_oscillator() {
        // one fixed step h: error ~ C h^(2K+1); halving h divides it by about 2^(2K+1)
        let g = Gbs::<DD>::new(4);
        let x0 = [DD::from_f64(1.0), DD::from_f64(0.0)];
        let err = |h: f64| {
            let hh = DD::from_f64(h);
            let (x, _) = g.step(&osc::<DD>, &x0, &osc(&x0).unwrap(), hh).unwrap();
            // exact: (cos h, -sin h)
            let (c, sn) = (h.cos(), -h.sin());
            ((x[0].to_f64() - c).abs())
                .max((x[1].to_f64() - sn).abs())
                .max(1e-300)
        };
        let (e1, e2) = (err(0.2), err(0.1));
        let observed = (e1 / e2).log2();
        assert!((observed - 9.0).abs() < 0.6, "observed order {observed}");
    }

    #[test]
    fn period_and_energy_of_the_harmonic_oscillator() {
        // start at (1, 0): y goes negative first, returns upward through 0 at t = 2 pi
        for_precision::<f64>(1e-13);
        for_precision::<DD>(1e-26);
    }

    fn for_precision<R: Working>(tol: f64) {
        let s = Solver::<R>::for_precision(R::from_f64(0.5));
        let x0 = [R::one(), R::zero()];
        let hit = s
            .until_event(
                &osc::<R>,
                &x0,
                R::from_f64(0.1),
                R::from_f64(20.0),
                &Crossing,
                -1.0,
                |_, _| true,
            )
            .unwrap();
        let two_pi = R::from_f64(2.0) * R::pi();
        assert!(
            (hit.t.clone() - &two_pi).abs().to_f64() < tol * 10.0,
            "{}: {:?}",
            R::NAME,
            (hit.t.clone() - &two_pi).to_f64()
        );
        let e = hit.x[0].clone() * &hit.x[0] + hit.x[1].clone() * &hit.x[1] - R::one();
        assert!(
            e.abs().to_f64() < tol,
            "{}: energy drift {:e}",
            R::NAME,
            e.to_f64()
        );
    }

    #[test]
    fn pendulum_period() {
        // theta'' = -sin theta is not polynomial; amplitude pi/2: T = 4 K(1/sqrt2) = 7.4162987092054876...
        fn pend(x: &[f64; 2]) -> Option<[f64; 2]> {
            Some([x[1], -x[0].sin()])
        }
        let s = Solver::<f64>::for_precision(0.5);
        let hit = s
            .until_event(
                &pend,
                &[std::f64::consts::FRAC_PI_2, 0.0],
                0.1,
                30.0,
                &Crossing,
                -1.0,
                |_, _| true,
            )
            .unwrap();
        assert!((hit.t - 7.416_298_709_205_487_6).abs() < 1e-12, "{}", hit.t);
    }

    #[test]
    fn domain_errors_are_reported() {
        fn blow(x: &[f64; 2]) -> Option<[f64; 2]> {
            if x[0] > 2.0 {
                None
            } else {
                Some([1.0, 0.0])
            }
        }
        let s = Solver::<f64>::for_precision(0.5);
        let r = s.until_event(&blow, &[0.0, 0.0], 0.1, 30.0, &Crossing, -1.0, |_, _| true);
        assert!(matches!(r, Err(IntegError::Domain(_))), "{r:?}");
    }
}
