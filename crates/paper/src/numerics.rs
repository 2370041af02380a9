//! The qualitative findings of Section "Numerics" (sec:numerics) of the seed paper, as
//! statements checked against the runs of `kamnf_kirchhoff::experiments`: what the paper says
//! lives here, what the runs compute lives there.

use kamnf_kirchhoff::classify::{region, Region};
use kamnf_kirchhoff::experiments::*;
use kamnf_kirchhoff::spectrum::Equilibrium;
use kamnf_kirchhoff::Vehicle;
use serde::Serialize;

/// The verdict on one of the paper's statements.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Holds,
    Fails,
    /// The (shortened) run was too short to decide.
    Undecided,
}

/// A checked statement.
#[derive(Clone, Debug, Serialize)]
pub struct Statement {
    pub claim: String,
    pub verdict: Verdict,
    pub evidence: String,
}

/// Region of P_e at the numparams vehicle, and whether it is at least `margin` from C1, C2.
pub fn interior_region(v: &Vehicle, pe: f64, margin: f64) -> Option<Region> {
    let e = Equilibrium {
        vehicle: *v,
        se: SE,
        pe,
    };
    let (c1, c2) = e.c1_c2()?;
    let (p1, p2) = (c1.max(0.0).sqrt(), c2.max(0.0).sqrt());
    if (pe.abs() - p1).abs() < margin || (pe.abs() - p2).abs() < margin {
        return None;
    }
    Some(region(&e))
}

/// Statements about the top of Figure numeric-transition.
pub fn spectrum_statements(
    v: &Vehicle,
    hamiltonian: &[SpectrumPoint],
    dissipative: &[SpectrumPoint],
) -> Vec<Statement> {
    let margin = 0.02;
    let pick = |pts: &[SpectrumPoint], r: Region| -> Vec<(f64, f64)> {
        pts.iter()
            .filter(|p| interior_region(v, p.pe, margin) == Some(r))
            .map(|p| (p.pe, p.max_re))
            .collect()
    };
    let summary = |xs: &[(f64, f64)]| {
        let lo = xs.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let hi = xs.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        format!(
            "{} values of P_e, max Re between {lo:.3e} and {hi:.3e}",
            xs.len()
        )
    };
    let mut out = Vec::new();
    for (r, what) in [(Region::Em, "EM-region"), (Region::Gap, "gap")] {
        let xs = pick(hamiltonian, r);
        let ok = !xs.is_empty() && xs.iter().all(|p| p.1.abs() < 1e-9);
        out.push(Statement {
            claim: format!("eps = 0: the persisting equilibria have zero real parts in the {what}"),
            verdict: if ok { Verdict::Holds } else { Verdict::Fails },
            evidence: summary(&xs),
        });
    }
    // At P_e = 0, F_l = 0 and the persisting equilibrium has q = 0, where R vanishes to
    // second order: the real parts are exactly 0 there, so P_e = 0 is left out.
    let em: Vec<(f64, f64)> = pick(dissipative, Region::Em)
        .into_iter()
        .filter(|p| p.0 != 0.0)
        .collect();
    out.push(Statement {
        claim: "eps = .05: negative real parts (all of the spectrum) in the EM-region, P_e > 0"
            .into(),
        verdict: if !em.is_empty() && em.iter().all(|p| p.1 < 0.0) {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: summary(&em),
    });
    let gap = pick(dissipative, Region::Gap);
    out.push(Statement {
        claim: "eps = .05: positive real parts in the gap (dissipation-induced instability)".into(),
        verdict: if !gap.is_empty() && gap.iter().all(|p| p.1 > 0.0) {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: summary(&gap),
    });
    let un = pick(hamiltonian, Region::Unstable);
    out.push(Statement {
        claim: "beyond C2 the real parts are large compared with those in the gap (both eps)"
            .into(),
        verdict: if !un.is_empty() && un.iter().all(|p| p.1 > 1e-3) {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: summary(&un),
    });
    out
}

/// Statements about Figure numeric-stabustab.
pub fn stabustab_statements(runs: &[(Labelled, RunResult)], fraction: f64) -> Vec<Statement> {
    let mut out = Vec::new();
    let em: Vec<&(Labelled, RunResult)> = runs.iter().filter(|r| r.0.panel == "em").collect();
    let gap: Vec<&(Labelled, RunResult)> = runs.iter().filter(|r| r.0.panel == "gap").collect();
    let em_max: Vec<String> = em.iter().map(|r| format!("{:.4}", r.1.max_r)).collect();
    let decreasing = em.windows(2).all(|w| w[1].1.max_r < w[0].1.max_r);
    let bounded = em.iter().all(|r| r.1.stopped_at.is_none());
    out.push(Statement {
        claim:
            "EM-region (P_e = .5, eps = .1): r stays small, and smaller for smaller initial data"
                .into(),
        verdict: if !em.is_empty() && bounded && decreasing {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: format!(
            "max r for k = sqrt2^(1,2,3,6,10): {} over {:.3e} time units",
            em_max.join(", "),
            em.first()
                .map_or(0.0, |r| r.1.steps_done as f64 * r.1.spec.dt)
        ),
    });
    let blown = gap.iter().filter(|r| r.1.stopped_at.is_some()).count();
    let gap_max: Vec<String> = gap
        .iter()
        .map(|r| match r.1.stopped_at {
            Some(t) => format!("r > .5 at t = {t:.3e}"),
            None => format!("max r {:.4}", r.1.max_r),
        })
        .collect();
    let grew = gap.iter().all(|r| r.1.max_r > 1.5 * r.1.spec.q1);
    out.push(Statement {
        claim: "gap (P_e = 1.5, eps = .05): large deviations (r > .5) for sufficiently long time"
            .into(),
        verdict: if blown > 0 {
            Verdict::Holds
        } else if fraction < 1.0 {
            Verdict::Undecided
        } else {
            Verdict::Fails
        },
        evidence: format!(
            "k = 1, 1.5, 2, 3, 4: {}; every run grew past 1.5 r(0): {grew}",
            gap_max.join("; ")
        ),
    });
    let dissipated = runs.iter().all(|r| r.1.final_delta_h < 0.0);
    out.push(Statement {
        claim: "energy is dissipated: H(end) < H(0) in every run".into(),
        verdict: if dissipated {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: runs
            .iter()
            .map(|r| format!("{:.2e}", r.1.final_delta_h))
            .collect::<Vec<_>>()
            .join(", "),
    });
    out
}

/// Statements about the bottom of Figure numeric-transition.
pub fn transition_statements(v: &Vehicle, runs: &[RunResult], fraction: f64) -> Vec<Statement> {
    let margin = 0.04;
    let sel = |eps: f64, r: Region| -> Vec<&RunResult> {
        runs.iter()
            .filter(|x| x.spec.eps == eps && interior_region(v, x.spec.pe, margin) == Some(r))
            .collect()
    };
    let show = |xs: &[&RunResult]| {
        xs.iter()
            .map(|x| format!("{:.2}:{:.3}", x.spec.pe, x.max_r))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut out = Vec::new();
    let h_stable: Vec<&RunResult> = sel(0.0, Region::Em)
        .into_iter()
        .chain(sel(0.0, Region::Gap))
        .collect();
    out.push(Statement {
        claim: "eps = 0: small max r throughout the EM-region and the gap (KAM stability)".into(),
        verdict: if !h_stable.is_empty() && h_stable.iter().all(|x| x.stopped_at.is_none()) {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: format!("P_e:max r  {}", show(&h_stable)),
    });
    let d_em = sel(0.05, Region::Em);
    out.push(Statement {
        claim: "eps = .05: small max r in the EM-region".into(),
        verdict: if !d_em.is_empty() && d_em.iter().all(|x| x.stopped_at.is_none()) {
            Verdict::Holds
        } else {
            Verdict::Fails
        },
        evidence: format!("P_e:max r  {}", show(&d_em)),
    });
    let d_gap = sel(0.05, Region::Gap);
    let all_blown = !d_gap.is_empty() && d_gap.iter().all(|x| x.stopped_at.is_some());
    out.push(Statement {
        claim: "eps = .05: large deviations (r > .5) over the entire gap".into(),
        verdict: if all_blown {
            Verdict::Holds
        } else if fraction < 1.0 {
            Verdict::Undecided
        } else {
            Verdict::Fails
        },
        evidence: format!("P_e:max r  {}", show(&d_gap)),
    });
    out
}
