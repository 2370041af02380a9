//! `kamnf stability`: classify the relative equilibrium x_e of the Kirchhoff model by Theorem
//! th:KirStabCond and Theorem Th:KAMUWV (crate kamnf-kirchhoff).

use super::vehicle::VehicleArgs;
use crate::output::{fixed, json_out, num, save_figure, DataFormat};
use crate::Outcome;
use kamnf_kirchhoff::classify::{classify, Classification, Region, TwistDeterminants};
use kamnf_kirchhoff::experiments::grid;
use kamnf_kirchhoff::spectrum::{critical, Equilibrium};
use kamnf_kirchhoff::Vehicle;
use kamnf_plot::{Axis, Curve, Figure, Panel, Rule};
use rayon::prelude::*;
use serde::Serialize;

#[derive(clap::Args, Clone, Debug)]
#[command(
    after_help = "Defaults are the values of eq. (numparams) (I3, which the paper does not give and which does not enter, is 1).\n\n\
Examples:\n  kamnf stability --Pe 1.5\n  kamnf stability --I1 4 --I3 1 --M1 1 --M3 0.5 --m 1 --l 1 --g 1 --Se 6 --Pe 0.5 --format json\n  kamnf stability --sweep-Pe 0:2.5:26 --plot regions.svg\n  kamnf stability --sweep-Pe 0:2.5:26 --plot regions.png"
)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// vertical momentum P_e (required unless --sweep-Pe)
    #[arg(long = "Pe", allow_hyphen_values = true, conflicts_with = "sweep_pe")]
    pub pe: Option<f64>,
    /// a sweep over P_e: a:b:n (n points from a to b)
    #[arg(long = "sweep-Pe", allow_hyphen_values = true)]
    pub sweep_pe: Option<String>,
    /// write a plot of the sweep to FILE: SVG or PNG, by its extension (.svg, .png)
    #[arg(long, value_name = "FILE")]
    pub plot: Option<String>,
    #[arg(long, value_enum, default_value_t = DataFormat::Text)]
    pub format: DataFormat,
}

/// Parses a:b:n.
pub fn parse_sweep(s: &str) -> Result<(f64, f64, usize), String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("--sweep-Pe '{s}': expected a:b:n, e.g. 0:2.5:26");
    if parts.len() != 3 {
        return Err(bad());
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let b: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
    if !a.is_finite() || !b.is_finite() || !(b - a).is_finite() || n == 0 || n > 100_000 {
        return Err(format!(
            "--sweep-Pe '{s}': need finite a, b and 1 <= n <= 100000"
        ));
    }
    Ok((a, b, n))
}

/// The inputs: the vehicle, S_e and (one x_e) P_e.
#[derive(Serialize)]
struct Parameters<'a> {
    #[serde(flatten)]
    vehicle: &'a Vehicle,
    s_e: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    p_e: Option<f64>,
}

#[derive(Serialize)]
struct One<'a> {
    parameters: Parameters<'a>,
    #[serde(flatten)]
    c: &'a Classification,
}

/// One point of a sweep: its P_e and the classification (the vehicle and S_e are the
/// sweep's).
#[derive(Serialize)]
struct Point<'a> {
    p_e: f64,
    #[serde(flatten)]
    c: &'a Classification,
}

#[derive(Serialize)]
struct Sweep<'a> {
    parameters: Parameters<'a>,
    c1: Option<f64>,
    c2: Option<f64>,
    sweep: Vec<Point<'a>>,
}

/// `D4, D6` for the orders 4, 6.
fn names(orders: &[u32], sep: &str) -> String {
    let n: Vec<String> = orders.iter().map(|o| format!("D{o}")).collect();
    n.join(sep)
}

fn text(c: &Classification, pe: f64, se: f64) -> String {
    let mut o = format!(
        "Relative equilibrium x_e with P_e = {}, S_e = {}\nregion: {} ({})\n",
        num(pe),
        num(se),
        c.region.name(),
        c.meaning
    );
    o.push_str(&format!(
        "F_p = {}, F_q = {}, F_l = {}  (eq. Fdef)\nF_p^2 S_e^2 + 4 F_p F_q = {}  (eq. KirSpecstab2)\n",
        fixed(c.fp, 12),
        fixed(c.fq, 12),
        fixed(c.fl, 12),
        fixed(c.discriminant, 12)
    ));
    o.push_str("eigenvalues (eq. redevals and conjugates):");
    for z in &c.eigenvalues {
        let sign = |x: f64| if x.is_sign_negative() { "" } else { "+" };
        o.push_str(&format!(
            " {}{}{}{}i",
            sign(z.re),
            fixed(z.re, 12),
            sign(z.im),
            fixed(z.im, 12)
        ));
    }
    o.push('\n');
    let show = |x: Option<f64>| x.map_or("none (M1 = M3)".to_string(), |v| fixed(v, 12));
    o.push_str(&format!(
        "C1 = {}, C2 = {}  (EM for P_e^2 < C1, spectrally stable for P_e^2 < C2 when M1 > M3)\n",
        show(c.c1),
        show(c.c2)
    ));
    o.push_str(&format!(
        "critical P_e: sqrt(C1) = {}, sqrt(C2) = {}\n",
        c.pe_c1.map_or("none".into(), |v| fixed(v, 12)),
        c.pe_c2.map_or("none".into(), |v| fixed(v, 12))
    ));
    match &c.twist {
        Some(t) => {
            o.push_str(&format!(
                "twist (Th:KAMUWV): f1 = {}, f2 = {}, mu = {}  [{}]\n",
                fixed(t.f1, 12),
                fixed(t.f2, 12),
                fixed(t.mu, 12),
                t.scaling
            ));
            for d in &t.determinants {
                o.push_str(&format!(
                    "  {} = {:.6e}  ({})\n",
                    d.name,
                    d.value,
                    if d.nonzero {
                        "non-zero"
                    } else {
                        "zero to rounding"
                    }
                ));
            }
            o.push_str(&format!(
                "  non-zero: {}; {}\n",
                if t.nonzero.is_empty() {
                    "none".to_string()
                } else {
                    names(&t.nonzero, ", ")
                },
                if t.kam_stable {
                    "stable by the Arnold stability theorem (Th:KAMUWV)"
                } else {
                    "the twist condition fails through D8"
                }
            ));
        }
        None if c.region == Region::Gap => o.push_str("twist: not evaluated\n"),
        None => {}
    }
    o
}

fn plot(pts: &[(f64, Classification)], v: &Vehicle, se: f64) -> Figure {
    let mut regions = Vec::new();
    for (r, y) in [
        (Region::Em, 0.0),
        (Region::Gap, 1.0),
        (Region::Unstable, 2.0),
        (Region::BoundaryC1, 0.5),
        (Region::BoundaryC2, 1.5),
    ] {
        let p: Vec<(f64, f64)> = pts
            .iter()
            .filter(|x| x.1.region == r)
            .map(|x| (x.0, y))
            .collect();
        if !p.is_empty() {
            regions.push(Curve::dots(r.name(), p, 1.6));
        }
    }
    let mut rules = Vec::new();
    if let Some((c1, c2)) = critical(v, se) {
        for (c, n) in [(c1, "sqrt C1"), (c2, "sqrt C2")] {
            if c >= 0.0 {
                rules.push(Rule::vertical(c.sqrt(), n));
            }
        }
    }
    let xr = pts
        .first()
        .zip(pts.last())
        .map(|(a, b)| (a.0.min(b.0), a.0.max(b.0)))
        .filter(|r| r.1 > r.0);
    let top = Panel {
        title: "region (0 em, 1 gap, 2 unstable)".into(),
        x: Axis::linear("P_e").range_or_data(xr),
        y: Axis::linear("region").range(-0.3, 2.3),
        series: regions,
        rules: rules.clone(),
        ..Panel::default()
    };
    let eig = |f: &dyn Fn(&Classification) -> f64, label: &str| {
        Curve::line(label, pts.iter().map(|x| (x.0, f(&x.1))).collect(), 0.8)
    };
    let bottom = Panel {
        title: "spectrum at q = p = 0, eq. (redevals)".into(),
        x: Axis::linear("P_e").range_or_data(xr),
        y: Axis::linear("Re, Im"),
        series: vec![
            eig(&|c| c.eigenvalues[0].re, "Re lambda+"),
            eig(&|c| c.eigenvalues[0].im, "Im lambda+"),
            eig(&|c| c.eigenvalues[1].im, "Im lambda-"),
        ],
        rules,
        ..Panel::default()
    };
    Figure::grid(
        &format!("Stability regions of x_e (Th. th:KirStabCond), S_e = {se}"),
        vec![top, bottom],
        1,
    )
}

/// Every number of the classification is finite (JSON would write NaN as null, the text as
/// NaN); the inputs are named otherwise.
fn finite(c: &Classification, pe: f64, se: f64) -> Result<(), String> {
    let mut xs = vec![c.fp, c.fq, c.fl, c.discriminant];
    xs.extend(c.eigenvalues.iter().flat_map(|z| [z.re, z.im]));
    xs.extend([c.c1, c.c2, c.pe_c1, c.pe_c2].into_iter().flatten());
    if let Some(t) = &c.twist {
        xs.extend([t.f1, t.f2, t.mu]);
        // a determinant that is not finite is reported as "zero to rounding"
    }
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!(
            "--Pe {} with --Se {}: an intermediate leaves the range of f64 (make the inputs smaller)",
            num(pe),
            num(se)
        ))
    }
}

pub fn run(a: &Args) -> Result<Outcome, String> {
    let (v, se) = a.vehicle.vehicle()?;
    let dets = TwistDeterminants::new()?;
    if let Some(s) = &a.sweep_pe {
        let (lo, hi, n) = parse_sweep(s)?;
        if let Some(file) = &a.plot {
            kamnf_plot::ImageFormat::of(std::path::Path::new(file))
                .map_err(|e| format!("--plot {e}"))?;
        }
        // The points are independent: on every core, collected in order, and the first error
        // in order reported, so the result does not depend on the number of threads.
        let pts: Vec<Result<_, String>> = grid(lo, hi, n)
            .into_par_iter()
            .map(|pe| {
                let e = Equilibrium::new(v, se, pe)?;
                let c = classify(&e, Some(&dets));
                finite(&c, pe, se)?;
                Ok((pe, c))
            })
            .collect();
        let pts: Vec<_> = pts.into_iter().collect::<Result<_, _>>()?;
        if let Some(file) = &a.plot {
            save_figure(&plot(&pts, &v, se), std::path::Path::new(file))?;
        }
        let cc = critical(&v, se);
        let text = match a.format {
            DataFormat::Json => json_out(&Sweep {
                parameters: Parameters {
                    vehicle: &v,
                    s_e: se,
                    p_e: None,
                },
                c1: cc.map(|c| c.0),
                c2: cc.map(|c| c.1),
                sweep: pts.iter().map(|(pe, c)| Point { p_e: *pe, c }).collect(),
            })?,
            DataFormat::Text => {
                let mut o = format!(
                    "Sweep of P_e over {}..{} ({n} points), S_e = {}; C1 = {}, C2 = {}\n{:>14}  {:<12} {:>16}  twist\n",
                    num(lo),
                    num(hi),
                    num(se),
                    cc.map_or("none".into(), |c| fixed(c.0, 12)),
                    cc.map_or("none".into(), |c| fixed(c.1, 12)),
                    "P_e",
                    "region",
                    "max Re lambda"
                );
                for (pe, c) in &pts {
                    let re = c.eigenvalues.iter().map(|z| z.re).fold(f64::MIN, f64::max);
                    let tw = c.twist.as_ref().map_or(String::new(), |t| {
                        format!("non-zero: {}", names(&t.nonzero, " "))
                    });
                    o.push_str(&format!(
                        "{:>14}  {:<12} {re:>16.6e}  {tw}\n",
                        fixed(*pe, 6),
                        c.region.name()
                    ));
                }
                if let Some(f) = &a.plot {
                    o.push_str(&format!("plot written to {f}\n"));
                }
                o
            }
        };
        return Ok(Outcome { text, ok: true });
    }
    if a.plot.is_some() {
        return Err("--plot needs --sweep-Pe a:b:n".into());
    }
    let pe =
        a.pe.ok_or("give --Pe (vertical momentum) or --sweep-Pe a:b:n")?;
    let e = Equilibrium::new(v, se, pe)?;
    let c = classify(&e, Some(&dets));
    finite(&c, pe, se)?;
    let text = match a.format {
        DataFormat::Json => json_out(&One {
            parameters: Parameters {
                vehicle: &v,
                s_e: se,
                p_e: Some(pe),
            },
            c: &c,
        })?,
        DataFormat::Text => text(&c, pe, se),
    };
    Ok(Outcome { text, ok: true })
}
