//! The runs behind Figures numeric-stabustab and numeric-transition of Section "Numerics"
//! (sec:numerics), at the parameter values of eq. (numparams). The paper's qualitative findings,
//! checked against these runs, are in `kamnf-paper` (`numerics`).

use crate::dissipation::Dissipation;
use crate::equilibria::{persisting_with, Persisting};
use crate::error::Error;
use crate::hamiltonian::{Kirchhoff, State};
use crate::params::Vehicle;
use crate::spectrum::{Cx, Equilibrium};
use crate::splitting::Splitting;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

/// S_e = nu^theta = 6 (eq. numparams).
pub const SE: f64 = 6.0;
/// The time step of Figure numeric-stabustab, "Delta t ~ .04453".
pub const STABUSTAB_DT: f64 = 0.04453;
/// Runs stop when r exceeds .5 (30 degrees from the vertical).
pub const STOP_R: f64 = 0.5;
/// Steps per period of Figure numeric-transition.
pub const TRANSITION_STEPS_PER_PERIOD: f64 = 40.0;
/// q1 and nu^a_1 of Figure numeric-transition.
pub const TRANSITION_Q1: f64 = 0.0125;
pub const TRANSITION_NU1: f64 = 0.0025;
/// nu^a_1 of the persisting equilibria (top of Figure numeric-transition). The paper does not
/// say; .01 (the largest nu^a_1 of Figure numeric-stabustab) gives real parts on the scale of
/// the printed axis (-2e-6 .. 5e-6); .0025 gives the same signs, 16 times smaller.
pub const SPECTRUM_NU1: f64 = 0.01;
/// Periods of the paper's runs: 3e5 (gap, top of numeric-stabustab), 1.2e6 (EM, bottom;
/// and numeric-transition).
pub const PERIODS_GAP: f64 = 3e5;
pub const PERIODS_EM: f64 = 1.2e6;
pub const PERIODS_TRANSITION: f64 = 1.2e6;

/// One simulation: x_e at P_e perturbed to q1, nu^a_1 (q2 = p1 = p2 = nu^a_2 = 0).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct RunSpec {
    /// S_e = nu^theta (eq. numparams: [`SE`]).
    #[serde(rename = "s_e")]
    pub se: f64,
    #[serde(rename = "p_e")]
    pub pe: f64,
    pub eps: f64,
    pub q1: f64,
    pub nu1: f64,
    pub dt: f64,
    pub steps: u64,
    /// Number of regularly spaced samples of (t, r, Delta H) to keep.
    pub samples: usize,
    /// The dissipation field: eq. (dvf2) (the paper's R) unless asked otherwise.
    pub dissipation: Dissipation,
}

impl RunSpec {
    /// Checks what a user can get wrong: dt > 0, r < 1, eps >= 0, finite values.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.dt > 0.0 && self.dt.is_finite()) {
            return Err(Error::Invalid(format!(
                "time step {} is not positive",
                self.dt
            )));
        }
        for (n, v) in [
            ("S_e", self.se),
            ("P_e", self.pe),
            ("eps", self.eps),
            ("q1", self.q1),
            ("nu1", self.nu1),
        ] {
            if !v.is_finite() {
                return Err(Error::Invalid(format!("{n} = {v} is not a finite number")));
            }
        }
        if self.eps < 0.0 {
            return Err(Error::Invalid(format!(
                "eps = {} is negative: eps R of eq. (dvf2) dissipates only for eps >= 0",
                self.eps
            )));
        }
        if self.q1.abs() >= 1.0 {
            return Err(Error::Invalid(format!(
                "initial r = |q1| = {} is outside the chart r < 1 of eq. (HamRed)",
                self.q1.abs()
            )));
        }
        Ok(())
    }

    pub fn model(&self, v: &Vehicle) -> Kirchhoff {
        Kirchhoff::new(*v, [self.nu1, 0.0, self.pe], self.se)
    }
}

/// The result of one run.
#[derive(Clone, Debug, Serialize)]
pub struct RunResult {
    /// In JSON `parameters`, the one name of a computation's inputs in kamnf's output.
    #[serde(rename = "parameters")]
    pub spec: RunSpec,
    /// (t, r, H - H(0)) at regular times.
    #[serde(skip)]
    pub samples: Vec<(f64, f64, f64)>,
    pub max_r: f64,
    /// Time at which r first exceeded [`STOP_R`], if it did.
    pub stopped_at: Option<f64>,
    pub steps_done: u64,
    pub final_delta_h: f64,
    /// max |q1 p2 - q2 p1 - L(0)| at the samples.
    pub max_delta_l: f64,
    /// Wall-clock time of the run (`None` once a caller drops it for reproducible output).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

/// Runs one simulation; `counter` is advanced by the steps done (for progress reports).
pub fn run(v: &Vehicle, spec: &RunSpec, counter: &AtomicU64) -> Result<RunResult, Error> {
    spec.validate()?;
    let model = spec.model(v);
    let stepper = Splitting::with_dissipation(model, spec.dt, spec.eps, spec.dissipation);
    let mut x: State = [spec.q1, 0.0, 0.0, 0.0];
    let h0 = model.energy(x);
    let l0 = Kirchhoff::angular_momentum(x);
    let every = (spec.steps / spec.samples.max(1) as u64).max(1);
    let mut samples = vec![(0.0, Kirchhoff::radius(x), 0.0)];
    let mut max_r = Kirchhoff::radius(x);
    let mut max_dl = 0.0f64;
    let mut stopped_at = None;
    let start = Instant::now();
    let mut n = 0u64;
    let mut pending = 0u64;
    while n < spec.steps {
        x = stepper.step(x);
        n += 1;
        let r2 = x[0] * x[0] + x[1] * x[1];
        // NaN (a flow left the chart) also fails this test
        if r2.is_nan() || r2 > STOP_R * STOP_R {
            if !r2.is_finite() || x.iter().any(|v| !v.is_finite()) {
                return Err(Error::Simulation(format!(
                    "the solution left the chart r < 1 at t = {} (P_e = {})",
                    n as f64 * spec.dt,
                    spec.pe
                )));
            }
            max_r = max_r.max(r2.sqrt());
            stopped_at = Some(n as f64 * spec.dt);
            break;
        }
        let r = r2.sqrt();
        if r > max_r {
            max_r = r;
        }
        if n.is_multiple_of(every) {
            let t = n as f64 * spec.dt;
            samples.push((t, r, model.energy(x) - h0));
            max_dl = max_dl.max((Kirchhoff::angular_momentum(x) - l0).abs());
        }
        pending += 1;
        if pending == 1 << 16 {
            counter.fetch_add(pending, Ordering::Relaxed);
            pending = 0;
        }
    }
    counter.fetch_add(pending, Ordering::Relaxed);
    let t = n as f64 * spec.dt;
    let dh = model.energy(x) - h0;
    samples.push((t, Kirchhoff::radius(x), dh));
    Ok(RunResult {
        spec: *spec,
        samples,
        max_r,
        stopped_at,
        steps_done: n,
        final_delta_h: dh,
        max_delta_l: max_dl,
        seconds: Some(start.elapsed().as_secs_f64()),
    })
}

/// Runs many simulations on `threads` threads (longest first), in input order.
pub fn run_all(
    v: &Vehicle,
    specs: &[RunSpec],
    threads: usize,
    counter: &AtomicU64,
) -> Vec<Result<RunResult, Error>> {
    let mut order: Vec<usize> = (0..specs.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(specs[i].steps));
    let next = AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<RunResult, Error>>>> =
        specs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(&i) = order.get(k) else { break };
                let r = run(v, &specs[i], counter);
                if let Ok(mut slot) = results[i].lock() {
                    *slot = Some(r);
                }
            });
        }
    });
    results
        .into_iter()
        .map(|m| {
            m.into_inner()
                .ok()
                .flatten()
                .unwrap_or_else(|| Err(Error::Simulation("a worker thread failed".into())))
        })
        .collect()
}

/// The period 2 pi/omega at (S_e, P_e) (eq. redevals, Section "Stability").
pub fn period(v: &Vehicle, se: f64, pe: f64) -> f64 {
    Equilibrium {
        vehicle: *v,
        se,
        pe,
    }
    .period()
}

/// One labelled run of Figure numeric-stabustab.
#[derive(Clone, Debug, Serialize)]
pub struct Labelled {
    /// "gap" (top, P_e = 1.5) or "em" (bottom, P_e = 0.5).
    pub panel: String,
    /// The divisor k of q1 = 0.05/k, nu^a_1 = 0.01/k.
    pub k: f64,
    pub label: String,
}

/// The runs of Figure numeric-stabustab; `fraction` = 1 is the paper's length.
///
/// Initial data as printed: "q1 = 0.05/r, nu^a_1 = 0.01/k"; "r" is read as k (the
/// transition runs use q1 = 0.0125 = 0.05/4 with nu^a_1 = 0.0025 = 0.01/4).
pub fn stabustab_specs(
    v: &Vehicle,
    fraction: f64,
    dt: f64,
    samples: usize,
) -> Vec<(Labelled, RunSpec)> {
    let s2 = std::f64::consts::SQRT_2;
    let mut out = Vec::new();
    let gap: Vec<(f64, String)> = [1.0, 1.5, 2.0, 3.0, 4.0]
        .iter()
        .map(|&k| (k, format!("k = {k}")))
        .collect();
    let em: Vec<(f64, String)> = [1, 2, 3, 6, 10]
        .iter()
        .map(|&j| (s2.powi(j), format!("k = sqrt2^{j}")))
        .collect();
    for (panel, pe, eps, periods, ks) in [
        ("gap", 1.5, 0.05, PERIODS_GAP, gap),
        ("em", 0.5, 0.1, PERIODS_EM, em),
    ] {
        let steps = (fraction * periods * period(v, SE, pe) / dt)
            .round()
            .max(1.0) as u64;
        for (k, label) in ks {
            out.push((
                Labelled {
                    panel: panel.into(),
                    k,
                    label,
                },
                RunSpec {
                    se: SE,
                    pe,
                    eps,
                    q1: 0.05 / k,
                    nu1: 0.01 / k,
                    dt,
                    steps,
                    samples,
                    dissipation: Dissipation::Dvf2,
                },
            ));
        }
    }
    out
}

/// The P_e grid of the bottom of Figure numeric-transition: n points on [a, b].
pub fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![a];
    }
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The runs of the bottom of Figure numeric-transition: for each P_e, eps = 0 and eps = .05,
/// q1 = .0125, nu^a_1 = .0025, 40 steps per period.
pub fn transition_specs(v: &Vehicle, pes: &[f64], fraction: f64) -> Vec<RunSpec> {
    let mut out = Vec::new();
    for eps in [0.0, 0.05] {
        for &pe in pes {
            let dt = period(v, SE, pe) / TRANSITION_STEPS_PER_PERIOD;
            out.push(RunSpec {
                se: SE,
                pe,
                eps,
                q1: TRANSITION_Q1,
                nu1: TRANSITION_NU1,
                dt,
                steps: (fraction * PERIODS_TRANSITION * TRANSITION_STEPS_PER_PERIOD)
                    .round()
                    .max(1.0) as u64,
                samples: 2,
                dissipation: Dissipation::Dvf2,
            });
        }
    }
    out
}

/// The spectrum of the persisting equilibrium at (P_e, eps), nu^a = (.0025, 0, P_e).
#[derive(Clone, Debug, Serialize)]
pub struct SpectrumPoint {
    #[serde(rename = "p_e")]
    pub pe: f64,
    pub eps: f64,
    pub equilibrium: State,
    #[serde(serialize_with = "crate::spectrum::cx_json")]
    pub eigenvalues: [Cx; 4],
    pub max_re: f64,
}

/// Top of Figure numeric-transition (Newton from q = p = 0). Values of P_e where Newton's
/// method fails (at C1 the linearisation has a zero eigenvalue and the equilibrium need not
/// persist) are returned separately with the reason.
pub fn spectrum_sweep(
    v: &Vehicle,
    pes: &[f64],
    eps: f64,
    nu1: f64,
) -> (Vec<SpectrumPoint>, Vec<(f64, Error)>) {
    spectrum_sweep_with(v, pes, eps, nu1, Dissipation::Dvf2)
}

/// [`spectrum_sweep`] with the chosen dissipation field.
pub fn spectrum_sweep_with(
    v: &Vehicle,
    pes: &[f64],
    eps: f64,
    nu1: f64,
    d: Dissipation,
) -> (Vec<SpectrumPoint>, Vec<(f64, Error)>) {
    // The points are independent: on every core of the current rayon pool, kept in order.
    let results: Vec<(f64, Result<Persisting, Error>)> = pes
        .par_iter()
        .map(|&pe| {
            let m = Kirchhoff::new(*v, [nu1, 0.0, pe], SE);
            (pe, persisting_with(&m, eps, d))
        })
        .collect();
    let mut ok = Vec::new();
    let mut failed = Vec::new();
    for (pe, r) in results {
        match r {
            Ok(p) => ok.push(SpectrumPoint {
                pe,
                eps,
                equilibrium: p.x,
                eigenvalues: p.spectrum,
                max_re: p.spectrum.iter().map(|z| z.re).fold(f64::MIN, f64::max),
            }),
            Err(e) => failed.push((pe, e)),
        }
    }
    (ok, failed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_runs_are_rejected() {
        let good = RunSpec {
            se: SE,
            pe: 1.5,
            eps: 0.05,
            q1: 0.05,
            nu1: 0.01,
            dt: 0.04453,
            steps: 10,
            samples: 2,
            dissipation: Dissipation::Dvf2,
        };
        assert!(good.validate().is_ok());
        assert!(RunSpec { dt: 0.0, ..good }.validate().is_err());
        assert!(RunSpec { dt: -1.0, ..good }.validate().is_err());
        assert!(RunSpec { q1: 1.0, ..good }.validate().is_err());
        assert!(RunSpec {
            se: f64::NAN,
            ..good
        }
        .validate()
        .is_err());
        let c = AtomicU64::new(0);
        let r = run(&Vehicle::numparams(), &good, &c).unwrap();
        assert_eq!(r.steps_done, 10);
        assert_eq!(c.load(Ordering::Relaxed), 10);
    }

    #[test]
    fn stabustab_runs_have_the_papers_lengths() {
        let v = Vehicle::numparams();
        let s = stabustab_specs(&v, 1.0, STABUSTAB_DT, 10);
        assert_eq!(s.len(), 10);
        // 3e5 periods at P_e = 1.5: t ~ 1.07e6 (the printed axis ends at 1.08e6)
        let t_gap = s[0].1.steps as f64 * STABUSTAB_DT;
        assert!((t_gap - 1.0687e6).abs() < 1e3, "{t_gap}");
        // 1.2e6 periods at P_e = 0.5: t ~ 3.56e6 (axis to 3.5e6)
        let t_em = s[9].1.steps as f64 * STABUSTAB_DT;
        assert!((t_em - 3.56e6).abs() < 1e4, "{t_em}");
        assert!((s[9].1.q1 - 0.05 / 32.0).abs() < 1e-15);
    }
}
