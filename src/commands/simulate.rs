//! `kamnf simulate`: the dissipation experiments of Section "Numerics" (sec:numerics) —
//! Figures numeric-stabustab and numeric-transition at eq. (numparams) — or one run
//! (crate kamnf-kirchhoff).

use super::vehicle::VehicleArgs;
use crate::output::{json, json_out, num, save_figure_both, DataFormat};
use crate::progress::with_counter as with_progress;
use crate::Outcome;
use kamnf_kirchhoff::classify::Region;
use kamnf_kirchhoff::dissipation::Dissipation;
use kamnf_kirchhoff::experiments::{
    self as ex, grid, period, run_all, spectrum_sweep_with, stabustab_specs, transition_specs,
    Labelled, RunResult, RunSpec, SpectrumPoint,
};
use kamnf_kirchhoff::spectrum::critical;
use kamnf_kirchhoff::Vehicle;
use kamnf_paper::numerics::{
    interior_region, spectrum_statements, stabustab_statements, transition_statements, Statement,
    Verdict,
};
use kamnf_plot::{Axis, Curve, Panel, Rule};
use serde::Serialize;
use std::sync::atomic::AtomicU64;
use std::time::Instant;

/// Largest dissipation accepted (the paper's runs use .05 and .1).
pub const EPS_MAX: f64 = 100.0;
/// Most worker threads accepted.
pub const THREADS_MAX: usize = 1024;
/// The margins from C1, C2 inside which kamnf-paper's statements leave a P_e value out: the
/// spectrum's and the transition runs'.
const SPECTRUM_MARGIN: f64 = 0.02;
const TRANSITION_MARGIN: f64 = 0.04;

/// Run length of the shortened default, as a fraction of the paper's.
pub const SHORT_FRACTION: f64 = 0.02;
/// P_e points of the transition runs: shortened default and --full.
pub const SHORT_TRANSITION_POINTS: usize = 11;
pub const FULL_TRANSITION_POINTS: usize = 51;
/// P_e range of Figure numeric-transition.
pub const PE_MAX: f64 = 2.5;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Figure {
    #[default]
    All,
    Stabustab,
    Transition,
}

/// The dissipation field simulated (and used in the spectrum sweep).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum DissipationArg {
    /// eq. (dvf1): -(1/F_p) grad_p H (not the paper's choice; does not keep q1 p2 - q2 p1)
    Dvf1,
    /// eq. (dvf2): R, the field the paper says it simulates
    #[default]
    Dvf2,
}

impl From<DissipationArg> for Dissipation {
    fn from(d: DissipationArg) -> Dissipation {
        match d {
            DissipationArg::Dvf1 => Dissipation::Dvf1,
            DissipationArg::Dvf2 => Dissipation::Dvf2,
        }
    }
}

#[derive(clap::Args, Clone, Debug)]
#[command(
    after_help = "Without --full the runs are SHORTENED (2% of the paper's lengths, 11 P_e values) so that everything finishes in well under a minute; the output says so.\n\
With --Pe, one run is made instead of the figures, at eq. (numparams) or at the vehicle given by --I1 .. --Se.\n\n\
Examples:\n  kamnf simulate\n  kamnf simulate --full --figure stabustab --out-dir figs\n  kamnf simulate --Pe 1.5 --eps 0.05 --q1 0.05 --nu1 0.01 --periods 2000\n  kamnf simulate --Pe 1.2 --I1 3 --M1 2 --M3 0.7 --m 1.2 --l 0.4 --g 9.81 --Se 4 --periods 500"
)]
pub struct Args {
    #[arg(long, value_enum, default_value_t = Figure::All, conflicts_with = "pe")]
    pub figure: Figure,
    /// the paper's run lengths (3e5 / 1.2e6 periods) and 51 values of P_e
    #[arg(long, conflicts_with = "pe")]
    pub full: bool,
    /// run length as a fraction of the paper's (overrides the default 0.02 and --full)
    #[arg(long, conflicts_with = "pe")]
    pub fraction: Option<f64>,
    /// where the figures are written, each as SVG and PNG: numeric-stabustab.svg/.png and
    /// numeric-transition.svg/.png
    #[arg(long, default_value = ".", conflicts_with = "pe")]
    pub out_dir: String,
    /// worker threads, 1..=1024 (default: all cores)
    #[arg(long, conflicts_with = "pe")]
    pub threads: Option<usize>,
    /// time step of Figure numeric-stabustab and of a single run
    #[arg(long, default_value_t = ex::STABUSTAB_DT, allow_hyphen_values = true)]
    pub dt: f64,
    /// number of P_e values of the transition runs (default 11, or 51 with --full)
    #[arg(long, conflicts_with = "pe")]
    pub transition_points: Option<usize>,
    /// number of P_e values of the spectrum (Newton) sweep
    #[arg(long, default_value_t = 126, conflicts_with = "pe")]
    pub spectrum_points: usize,
    /// samples of r(t) and Delta H(t) kept per run, 2..=1000000
    #[arg(long, default_value_t = 1500)]
    pub samples: usize,
    /// single run: vertical momentum P_e
    #[arg(long = "Pe", allow_hyphen_values = true)]
    pub pe: Option<f64>,
    /// single run: the vehicle (the figures are at eq. (numparams))
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// single run: dissipation eps, 0..=100
    #[arg(
        long,
        default_value_t = 0.05,
        allow_hyphen_values = true,
        requires = "pe"
    )]
    pub eps: f64,
    /// single run: initial q1 (q2 = p1 = p2 = 0)
    #[arg(
        long,
        default_value_t = 0.05,
        allow_hyphen_values = true,
        requires = "pe"
    )]
    pub q1: f64,
    /// single run: nu^a_1 (nu^a_2 = 0, nu^a_3 = P_e)
    #[arg(
        long,
        default_value_t = 0.01,
        allow_hyphen_values = true,
        requires = "pe"
    )]
    pub nu1: f64,
    /// dissipation field: dvf2 (R, as the paper says) or dvf1 (the unprojected -grad_p H/F_p)
    #[arg(long, value_enum, default_value_t = DissipationArg::Dvf2)]
    pub dissipation: DissipationArg,
    /// single run: length in periods 2 pi/omega
    #[arg(
        long,
        default_value_t = 1000.0,
        allow_hyphen_values = true,
        requires = "pe"
    )]
    pub periods: f64,
    #[arg(long, value_enum, default_value_t = DataFormat::Text)]
    pub format: DataFormat,
    /// leave out the wall-clock timings, so that the output is the same bytes on every run
    #[arg(long)]
    pub no_timings: bool,
}

#[derive(Serialize)]
struct Timing {
    figure: String,
    seconds: f64,
    steps: u64,
    steps_per_second: f64,
    threads: usize,
}

#[derive(Serialize)]
struct Report {
    shortened: bool,
    fraction: f64,
    /// "dvf2" (the paper's R) or "dvf1".
    dissipation: Dissipation,
    statements: Vec<Statement>,
    #[serde(skip_serializing_if = "Option::is_none")]
    timings: Option<Vec<Timing>>,
    files: Vec<String>,
    /// P_e values where Newton's method found no persisting equilibrium.
    newton_failures: Vec<String>,
    stabustab: Vec<StabRun>,
    transition: Vec<RunResult>,
    spectrum: Vec<SpectrumPoint>,
}

#[derive(Serialize)]
struct StabRun {
    #[serde(flatten)]
    label: Labelled,
    #[serde(flatten)]
    result: RunResult,
}

/// Writes `dir/stem.svg` and `dir/stem.png`; the paths written.
fn write_figure(dir: &str, stem: &str, f: &kamnf_plot::Figure) -> Result<Vec<String>, String> {
    save_figure_both(f, std::path::Path::new(dir), stem)
}

fn collect<T>(v: Vec<Result<T, kamnf_kirchhoff::Error>>) -> Result<Vec<T>, String> {
    Ok(v.into_iter().collect::<Result<_, _>>()?)
}

fn stabustab_figure(runs: &[(Labelled, RunResult)], fraction: f64) -> kamnf_plot::Figure {
    let mut panels = Vec::new();
    for (panel, title) in [
        ("gap", "P_e = 1.5 (gap), eps = .05"),
        ("em", "P_e = .5 (EM-region), eps = .1"),
    ] {
        let sel: Vec<&(Labelled, RunResult)> = runs.iter().filter(|r| r.0.panel == panel).collect();
        let series = |f: &dyn Fn(&(f64, f64, f64)) -> f64| -> Vec<Curve> {
            sel.iter()
                .map(|r| {
                    let pts = r.1.samples.iter().map(|s| (s.0, f(s))).collect();
                    Curve::line(&r.0.label, pts, 0.8)
                })
                .collect()
        };
        panels.push(Panel {
            title: format!("r(t), {title}"),
            x: Axis::linear("t"),
            y: Axis::linear("r").range(0.0, if panel == "gap" { 0.5 } else { 0.11 }),
            series: series(&|s| s.1),
            ..Panel::default()
        });
        panels.push(Panel {
            title: format!("H(t) - H(0), {title}"),
            x: Axis::linear("t"),
            y: Axis::linear("Delta H"),
            series: series(&|s| s.2),
            ..Panel::default()
        });
    }
    let note = if fraction < 1.0 {
        format!(
            " — SHORTENED to {:.3}% of the paper's run lengths",
            100.0 * fraction
        )
    } else {
        String::new()
    };
    kamnf_plot::Figure::grid(
        &format!(
            "Figure numeric-stabustab (eq. numparams, dt = {}){note}",
            runs.first().map_or(0.0, |r| r.1.spec.dt)
        ),
        panels,
        2,
    )
}

/// The y range of the zoom panels: the paper's (-2e-6 ... 5e-6) shows the sign change of
/// the small real parts at C1, so the range is chosen from the positive real parts in the
/// gap (the dissipation-induced instability): up to 1.6 times the largest, down to -0.4
/// times that, the proportions of the paper's. Without positive real parts there, the
/// largest |Re| below sqrt(C2), symmetric.
fn zoom_range(v: &Vehicle, spec: &[(f64, Vec<SpectrumPoint>)], pe_c2: f64) -> (f64, f64) {
    let gap_max = spec
        .iter()
        .flat_map(|(_, pts)| pts.iter())
        .filter(|p| interior_region(v, p.pe, SPECTRUM_MARGIN) == Some(Region::Gap))
        .flat_map(|p| p.eigenvalues.iter().map(|z| z.re))
        .fold(0.0f64, f64::max);
    if gap_max > 0.0 {
        // 1.6 times the largest, rounded up to one significant digit (4.96e-6 -> 5e-6),
        // so that the ticks (-2e-6, 0, 2e-6, 4e-6) fall inside; the bottom a hair lower
        let x = 1.6 * gap_max;
        let m = 10f64.powf(x.log10().floor());
        let hi = (x / m).ceil() * m;
        return (-0.4 * hi * (1.0 + 1e-9), hi);
    }
    let zoom = spec
        .iter()
        .flat_map(|(_, pts)| pts.iter())
        .filter(|p| p.pe < pe_c2 - 0.03)
        .flat_map(|p| p.eigenvalues.iter().map(|z| z.re.abs()))
        .fold(0.0f64, f64::max)
        .max(1e-12);
    (-1.2 * zoom, 1.2 * zoom)
}

fn transition_figure(
    v: &Vehicle,
    runs: &[RunResult],
    spec: &[(f64, Vec<SpectrumPoint>)],
    fraction: f64,
) -> kamnf_plot::Figure {
    let mut rules = Vec::new();
    let mut pe_c2 = PE_MAX;
    if let Some((c1, c2)) = critical(v, ex::SE) {
        rules.push(Rule::vertical(c1.sqrt(), "C1"));
        rules.push(Rule::vertical(c2.sqrt(), "C2"));
        pe_c2 = c2.sqrt();
    }
    let pe_axis = || Axis::linear("P_e").range(0.0, PE_MAX);
    // the four real parts in one colour: one legend entry, one colour
    let re_series = |pts: &[SpectrumPoint]| -> Vec<Curve> {
        (0..4)
            .map(|i| {
                let label = if i == 0 { "Re lambda_i" } else { "" };
                let p = pts.iter().map(|p| (p.pe, p.eigenvalues[i].re)).collect();
                Curve::dots(label, p, 1.6).with_color(kamnf_plot::palette(0))
            })
            .collect()
    };
    let (zlo, zhi) = zoom_range(v, spec, pe_c2);
    let mut panels = Vec::new();
    for (eps, pts) in spec {
        panels.push(Panel {
            title: format!("real parts, persisting equilibria, eps = {eps}"),
            x: pe_axis(),
            y: Axis::linear("Re"),
            series: re_series(pts),
            rules: rules.clone(),
            ..Panel::default()
        });
    }
    for (eps, pts) in spec {
        panels.push(Panel {
            title: format!("zoom of the real parts, eps = {eps}"),
            x: pe_axis(),
            y: Axis::linear("Re").range(zlo, zhi),
            series: re_series(pts),
            rules: rules.clone(),
            ..Panel::default()
        });
    }
    for eps in [0.0, 0.05] {
        let pts: Vec<(f64, f64)> = runs
            .iter()
            .filter(|r| r.spec.eps == eps)
            .map(|r| (r.spec.pe, r.max_r))
            .collect();
        panels.push(Panel {
            title: format!("max r over the run, eps = {eps}"),
            x: pe_axis(),
            y: Axis::linear("max r").range(0.0, 0.55),
            series: vec![Curve::line("max r", pts, 0.8)],
            rules: rules.clone(),
            ..Panel::default()
        });
    }
    let note = if fraction < 1.0 {
        format!(" — SHORTENED to {:.3}% of 1.2e6 periods", 100.0 * fraction)
    } else {
        String::new()
    };
    kamnf_plot::Figure::grid(
        &format!("Figure numeric-transition (runs: q1 = .0125, nu1 = .0025, 40 steps/period; spectra: nu1 = .01){note}"),
        panels,
        2,
    )
}

fn single(a: &Args) -> Result<Outcome, String> {
    let (v, se) = a.vehicle.vehicle()?;
    let v = &v;
    let pe = a.pe.unwrap_or(0.0);
    if !(a.periods > 0.0 && a.periods.is_finite()) {
        return Err(format!("--periods {} is not positive", num(a.periods)));
    }
    // (a negative eps is refused by the run's own check, with the reason)
    if a.eps.is_nan() || a.eps > EPS_MAX {
        return Err(format!(
            "--eps {}: the dissipation must be in 0..={EPS_MAX}",
            num(a.eps)
        ));
    }
    if !a.q1.is_finite() || !a.nu1.is_finite() {
        return Err(format!(
            "--q1 {} --nu1 {}: not finite numbers",
            num(a.q1),
            num(a.nu1)
        ));
    }
    let probe = RunSpec {
        se,
        pe,
        eps: a.eps,
        q1: a.q1,
        nu1: a.nu1,
        dt: a.dt,
        steps: 1,
        samples: a.samples,
        dissipation: a.dissipation.into(),
    };
    probe.validate()?;
    let steps = (a.periods * period(v, se, pe) / a.dt).round().max(1.0);
    if steps.is_nan() || steps > 1e12 {
        return Err(format!(
            "--periods {} with --dt {}: {steps:e} steps is too many (at most 1e12)",
            num(a.periods),
            num(a.dt)
        ));
    }
    let spec = RunSpec {
        steps: steps as u64,
        ..probe
    };
    let counter = AtomicU64::new(0);
    let mut r = with_progress("run", spec.steps, &counter, || ex::run(v, &spec, &counter))?;
    if a.no_timings {
        r.seconds = None;
    }
    let text = match a.format {
        DataFormat::Json => single_json(v, &r)?,
        DataFormat::Text => format!(
            "One run at {}, dissipation eq. ({}): P_e = {}, eps = {}, q1 = {}, nu^a_1 = {}, dt = {}, {} periods ({} steps)\n\
             max r = {:.6}{}\nH(end) - H(0) = {:.6e}\nmax |L - L(0)| = {:.3e} (L = q1 p2 - q2 p1; conserved only at nu^a_1 = 0)\n\
             {}",
            a.vehicle.describe(),
            spec.dissipation.name(),
            num(pe),
            num(a.eps),
            num(a.q1),
            num(a.nu1),
            num(a.dt),
            num(a.periods),
            spec.steps,
            r.max_r,
            r.stopped_at
                .map_or(String::new(), |t| format!(" (stopped: r > .5 at t = {t:.6e})")),
            r.final_delta_h,
            r.max_delta_l,
            match r.seconds {
                Some(t) => format!("{t:.3} s, {:.3e} steps/s\n", r.steps_done as f64 / t.max(1e-9)),
                None => String::new(),
            }
        ),
    };
    Ok(Outcome { text, ok: true })
}

/// One run in JSON: its `parameters` are the vehicle's and the run's, as in `kamnf
/// stability` (docs/json.md).
fn single_json(v: &Vehicle, r: &RunResult) -> Result<String, String> {
    json_out(r)?;
    let mut value = serde_json::to_value(r).map_err(|e| e.to_string())?;
    let mut parameters = match serde_json::to_value(v) {
        Ok(serde_json::Value::Object(m)) => m,
        _ => return Err("the vehicle's parameters are not a JSON object".into()),
    };
    if let Some(serde_json::Value::Object(run)) = value.get("parameters") {
        parameters.extend(run.clone());
    }
    value["parameters"] = serde_json::Value::Object(parameters);
    Ok(json(&value))
}

/// The regions (with the margin kamnf-paper uses) in which each statement needs a P_e value:
/// the spectrum's statements about the EM-region (P_e > 0), the gap and beyond C2, the
/// transition runs' about the EM-region and the gap.
const SPECTRUM_REGIONS: (f64, &[Region]) = (
    SPECTRUM_MARGIN,
    &[Region::Em, Region::Gap, Region::Unstable],
);
const TRANSITION_REGIONS: (f64, &[Region]) = (TRANSITION_MARGIN, &[Region::Em, Region::Gap]);

/// Whether `n` P_e values on 0..PE_MAX put one (P_e > 0) inside each region of `need`.
fn decides(v: &Vehicle, n: usize, need: &(f64, &[Region])) -> bool {
    let pes = grid(0.0, PE_MAX, n.max(1));
    need.1.iter().all(|r| {
        pes.iter()
            .any(|&pe| pe > 0.0 && interior_region(v, pe, need.0) == Some(*r))
    })
}

/// A size that leaves a statement without data would make it vacuous ("[holds]" about
/// nothing) or a false "[FAILS]": refused, with the accepted range.
fn sizes_decide(
    v: &Vehicle,
    flag: &str,
    n: usize,
    max: usize,
    need: &(f64, &[Region]),
) -> Result<(), String> {
    let least = (2..=max).find(|&k| decides(v, k, need)).unwrap_or(max);
    if n > max || n < 2 || !decides(v, n, need) {
        return Err(format!(
            "{flag} {n}: the statements of Section Numerics need a value of P_e in every region; use {least}..={max}"
        ));
    }
    Ok(())
}

pub fn run(a: &Args) -> Result<Outcome, String> {
    if !(a.dt > 0.0 && a.dt.is_finite()) {
        return Err(format!("--dt {} is not a positive time step", num(a.dt)));
    }
    if !(2..=1_000_000).contains(&a.samples) {
        return Err(format!(
            "--samples {}: keep 2..=1000000 samples per run",
            a.samples
        ));
    }
    if a.pe.is_some() {
        return single(a);
    }
    if !a.vehicle.is_numparams() {
        return Err(
            "the vehicle parameters (--I1 .. --Se) apply to a single run (--Pe): the figures are at eq. (numparams)"
                .into(),
        );
    }
    let v = Vehicle::numparams();
    if let Some(t) = a.threads {
        if !(1..=THREADS_MAX).contains(&t) {
            return Err(format!(
                "--threads {t}: use 1..={THREADS_MAX} worker threads"
            ));
        }
    }
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let fraction = a
        .fraction
        .unwrap_or(if a.full { 1.0 } else { SHORT_FRACTION });
    if !(fraction > 0.0 && fraction <= 10.0) {
        return Err(format!("--fraction {} must be in (0, 10]", num(fraction)));
    }
    let n_trans = a.transition_points.unwrap_or(if a.full {
        FULL_TRANSITION_POINTS
    } else {
        SHORT_TRANSITION_POINTS
    });
    if matches!(a.figure, Figure::All | Figure::Transition) {
        sizes_decide(
            &v,
            "--spectrum-points",
            a.spectrum_points,
            100_000,
            &SPECTRUM_REGIONS,
        )?;
        sizes_decide(
            &v,
            "--transition-points",
            n_trans,
            10_000,
            &TRANSITION_REGIONS,
        )?;
    }
    let shortened = fraction < 1.0;
    let dissipation: Dissipation = a.dissipation.into();
    let samples = a.samples.clamp(2, 1_000_000);
    let mut statements = Vec::new();
    let mut timings = Vec::new();
    let mut files = Vec::new();
    let mut stab_out = Vec::new();
    let mut trans_out = Vec::new();
    let mut spec_out = Vec::new();
    let mut newton_failures = Vec::new();

    if matches!(a.figure, Figure::All | Figure::Stabustab) {
        let mut specs = stabustab_specs(&v, fraction, a.dt, samples);
        for s in &mut specs {
            s.1.dissipation = dissipation;
        }
        let total: u64 = specs.iter().map(|s| s.1.steps).sum();
        let counter = AtomicU64::new(0);
        let t0 = Instant::now();
        let plain: Vec<RunSpec> = specs.iter().map(|s| s.1).collect();
        let res = with_progress("numeric-stabustab", total, &counter, || {
            run_all(&v, &plain, threads, &counter)
        });
        let res = collect(res)?;
        let secs = t0.elapsed().as_secs_f64();
        let runs: Vec<(Labelled, RunResult)> = specs.into_iter().map(|s| s.0).zip(res).collect();
        let steps: u64 = runs.iter().map(|r| r.1.steps_done).sum();
        timings.push(Timing {
            figure: "numeric-stabustab".into(),
            seconds: secs,
            steps,
            steps_per_second: steps as f64 / secs.max(1e-9),
            threads,
        });
        statements.extend(stabustab_statements(&runs, fraction));
        files.extend(write_figure(
            &a.out_dir,
            "numeric-stabustab",
            &stabustab_figure(&runs, fraction),
        )?);
        stab_out = runs
            .into_iter()
            .map(|(label, result)| StabRun { label, result })
            .collect();
    }

    if matches!(a.figure, Figure::All | Figure::Transition) {
        let t0 = Instant::now();
        let spe = grid(0.0, PE_MAX, a.spectrum_points);
        // The sweep's points on `threads` cores (rayon), in order whatever their number.
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("--threads {threads}: {e}"))?;
        let mut spec = Vec::new();
        for eps in [0.0, 0.05] {
            let (pts, failed) =
                pool.install(|| spectrum_sweep_with(&v, &spe, eps, ex::SPECTRUM_NU1, dissipation));
            for (pe, why) in failed {
                newton_failures.push(format!("eps = {eps}, P_e = {pe}: {why}"));
            }
            spec.push((eps, pts));
        }
        statements.extend(spectrum_statements(&v, &spec[0].1, &spec[1].1));
        let pes = grid(0.0, PE_MAX, n_trans);
        let mut specs = transition_specs(&v, &pes, fraction);
        for s in &mut specs {
            s.dissipation = dissipation;
        }
        let total: u64 = specs.iter().map(|s| s.steps).sum();
        let counter = AtomicU64::new(0);
        let res = with_progress("numeric-transition", total, &counter, || {
            run_all(&v, &specs, threads, &counter)
        });
        let runs = collect(res)?;
        let secs = t0.elapsed().as_secs_f64();
        let steps: u64 = runs.iter().map(|r| r.steps_done).sum();
        timings.push(Timing {
            figure: "numeric-transition".into(),
            seconds: secs,
            steps,
            steps_per_second: steps as f64 / secs.max(1e-9),
            threads,
        });
        statements.extend(transition_statements(&v, &runs, fraction));
        files.extend(write_figure(
            &a.out_dir,
            "numeric-transition",
            &transition_figure(&v, &runs, &spec, fraction),
        )?);
        trans_out = runs;
        spec_out = spec.into_iter().flat_map(|s| s.1).collect();
    }

    if a.no_timings {
        for r in stab_out
            .iter_mut()
            .map(|s| &mut s.result)
            .chain(&mut trans_out)
        {
            r.seconds = None;
        }
    }
    let ok = statements.iter().all(|s| s.verdict != Verdict::Fails);
    let text = match a.format {
        DataFormat::Json => json_out(&Report {
            shortened,
            fraction,
            dissipation,
            statements,
            timings: (!a.no_timings).then_some(timings),
            files,
            newton_failures,
            stabustab: stab_out,
            transition: trans_out,
            spectrum: spec_out,
        })?,
        DataFormat::Text => {
            let mut o = String::new();
            if shortened {
                o.push_str(&format!(
                    "SHORTENED RUN: {:.3}% of the paper's run lengths{} (pass --full for the paper's 3e5 / 1.2e6 periods).\n\
                     Statements that need the full length are reported as undecided.\n\n",
                    100.0 * fraction,
                    if a.full { "" } else { ", fewer P_e values" }
                ));
            } else {
                o.push_str("Run lengths of the paper (Section Numerics).\n\n");
            }
            if dissipation != Dissipation::Dvf2 {
                o.push_str(&format!(
                    "DISSIPATION {}: eq. ({}), not the paper's eq. (dvf2).\n\n",
                    dissipation.name(),
                    dissipation.name()
                ));
            }
            o.push_str("Findings of Section Numerics, checked:\n");
            for s in &statements {
                let tag = match s.verdict {
                    Verdict::Holds => "holds",
                    Verdict::Fails => "FAILS",
                    Verdict::Undecided => "undecided",
                };
                o.push_str(&format!("[{tag}] {}\n    {}\n", s.claim, s.evidence));
            }
            for f in &newton_failures {
                o.push_str(&format!(
                    "no persisting equilibrium (skipped in the spectrum): {f}\n"
                ));
            }
            if !a.no_timings {
                o.push_str("\nTimings:\n");
                for t in &timings {
                    o.push_str(&format!(
                        "  {}: {:.1} s, {} steps, {:.3e} steps/s on {} thread(s)\n",
                        t.figure, t.seconds, t.steps, t.steps_per_second, t.threads
                    ));
                }
            }
            for f in &files {
                o.push_str(&format!("wrote {f}\n"));
            }
            o
        }
    };
    Ok(Outcome { text, ok })
}
