//! `kamnf report` (also `kamnf` with no arguments): the paper's KAM argument re-derived and
//! checked, one verdict per step.

use super::{errata, normal_form, periods, twist};
use crate::output::{json, latex_document, tex_text, Format};
use crate::Outcome;
use kamnf_birkhoff::consolidate::symbolic_fast;
use kamnf_birkhoff::invariant_route::route::second_route;
use kamnf_birkhoff::{checks, Params};
use kamnf_poly::Rat;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args, Clone, Debug, Default)]
#[command(
    after_help = "Examples:\n  kamnf\n  kamnf report --format latex > report.tex\n  kamnf report --out results/"
)]
pub struct Args {
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Also write report.tex, report.json and the period plot periods.svg and periods.png
    /// into this folder (created if missing).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Leave out the wall-clock times, so that the output is the same bytes on every run.
    #[arg(long)]
    pub no_timings: bool,
}

/// One checked step.
#[derive(Serialize)]
pub struct Step {
    pub name: String,
    pub ok: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    pub detail: String,
}

struct Steps {
    list: Vec<Step>,
    timings: bool,
}

impl Steps {
    /// Runs `f`, which says whether the step holds and why.
    fn run<T>(
        &mut self,
        name: &str,
        f: impl FnOnce() -> Result<(bool, String, T), String>,
    ) -> Result<T, String> {
        let t = Instant::now();
        let (ok, detail, v) = f()?;
        let seconds = self.timings.then(|| t.elapsed().as_secs_f64());
        self.list.push(Step {
            name: name.into(),
            ok,
            seconds,
            detail,
        });
        Ok(v)
    }
}

/// Rational points for the cross-checks by the second route.
const POINTS: [[&str; 3]; 3] = [["3", "1", "1/2"], ["5/2", "1", "-2"], ["7", "3", "11/5"]];

pub fn run(a: &Args) -> Result<Outcome, String> {
    let mut s = Steps {
        list: Vec::new(),
        timings: !a.no_timings,
    };
    let nf = s.run(
        "normal form H2..H8, symbolic in f1, f2, mu (steps 1-3, consolidated route)",
        || {
            let nf = symbolic_fast(4).map_err(|e| e.to_string())?;
            Ok((
                true,
                format!(
                    "{} coefficients",
                    nf.h.iter().map(|p| p.len()).sum::<usize>()
                ),
                nf,
            ))
        },
    )?;
    s.run(
        "the direct route over parametric coefficients gives the same H4, H6, H8",
        || {
            let d = kamnf_birkhoff::symbolic(4).map_err(|e| e.to_string())?;
            Ok((
                d.h == nf.h,
                "exact equality of every coefficient".into(),
                (),
            ))
        },
    )?;
    s.run(
        "the independent complex Birkhoff route in (Q, P) agrees at rational points",
        || {
            let mut ok = true;
            for pt in POINTS {
                let r: Vec<Rat> = pt.iter().map(|x| x.parse().expect("literal")).collect();
                let p = Params::at(r[0].clone(), r[1].clone(), r[2].clone())
                    .map_err(|e| e.to_string())?;
                let b = second_route(&p, 4).map_err(|e| e.to_string())?;
                let at = nf
                    .at(&[r[0].clone(), r[1].clone(), r[2].clone()])
                    .map_err(|e| e.to_string())?;
                ok &= at.h == b;
            }
            Ok((
                ok,
                format!(
                    "at (f1, f2, mu) = {}",
                    POINTS.map(|p| format!("({})", p.join(", "))).join(", ")
                ),
                (),
            ))
        },
    )?;
    s.run(
        "step 2: symplectic multiplier 4(f1-f2)(f1+f2) and H2 = omega1 w1 - omega2 w2",
        || {
            Ok((
                checks::symplectic_multiplier() && checks::quadratic_part(),
                "exact identities".into(),
                (),
            ))
        },
    )?;
    s.run(
        "step 3: relation (35) is a Casimir and matrix (33) matches the brackets in (Q, P)",
        || {
            Ok((
                checks::relation_is_casimir() && checks::bracket_matrix_from_definitions(),
                "exact identities".into(),
                (),
            ))
        },
    )?;
    let (tw, verdicts) = s.run(
        "step 4: twist determinants and the proof, every claim re-checked",
        || {
            let t = kamnf_twist::prove::prove_from(&nf).map_err(|e| e.to_string())?;
            let v = kamnf_twist::check::check(&t.proof);
            let good = v.iter().filter(|(_, r)| r.is_ok()).count();
            let ok = good == v.len();
            Ok((
                ok,
                format!(
                    "{good} of {} claims verified by the independent checker",
                    v.len()
                ),
                (t, v),
            ))
        },
    )?;
    let table = s.run(
        "the period check (Table nf-ok-table): observed orders r close to 2i",
        || {
            let t = kamnf_periodcheck::paper::recompute()?;
            let r: Vec<f64> = t.rows[0].r.iter().map(|x| x.unwrap_or(f64::NAN)).collect();
            let ok = t
                .orders
                .iter()
                .zip(&r)
                .all(|(o, x)| (x - *o as f64).abs() < 0.1);
            let detail = t
                .orders
                .iter()
                .zip(&r)
                .map(|(o, x)| format!("r_{o} = {x:.3}"))
                .collect::<Vec<_>>()
                .join(", ");
            Ok((
                ok,
                format!("{detail} at the smallest eps (double-double integration)"),
                t,
            ))
        },
    )?;
    let list = s.run(
        "errata: every disagreement with the printed paper, explained",
        || {
            let l = errata::collect()?;
            let confirmed = l.iter().all(|e| !e.explanation.contains("WARNING"));
            Ok((
                confirmed,
                format!("{} items, each recomputed and explained", l.len()),
                l,
            ))
        },
    )?;
    let periods_args = periods::Args {
        precision: periods::Precision::Dd,
        ..periods::Args::default()
    };
    let periods_text = periods::render(&periods_args, &table)?;
    let periods_json: serde_json::Value = serde_json::from_str(&periods::render(
        &periods::Args {
            format: Format::Json,
            ..periods_args.clone()
        },
        &table,
    )?)
    .map_err(|e| e.to_string())?;
    let ok = s.list.iter().all(|x| x.ok);
    let nf_json = normal_form::json_value(&nf, None);
    let tw_json = twist::json_value(&tw, &verdicts);
    let verdict = if ok {
        "Every check holds: Theorem Th:KAMUWV's twist condition is re-derived and certified."
    } else {
        "NOT ALL CHECKS HOLD: see the steps marked with a cross."
    };
    let value = serde_json::json!({
        "checks": s.list,
        "normal_form": nf_json,
        "twist": tw_json,
        "periods": periods_json,
        "errata": list,
        "ok": ok,
        "verdict": verdict,
    });
    let tex = latex_document(&latex_body(
        &s.list,
        &nf,
        &tw,
        &verdicts,
        &periods::latex_body(&table),
        &list,
        verdict,
    ));
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
        kamnf_plot::save_both(&periods::plot(&table), dir, "periods")?;
        for (name, body) in [("report.tex", &tex), ("report.json", &json(&value))] {
            let path = dir.join(name);
            std::fs::write(&path, body)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
    }
    let text = match a.format {
        Format::Json => json(&value),
        Format::Latex => tex,
        Format::Text => text(&s.list, &nf, &tw, &periods_text, &list, verdict, ok),
    };
    Ok(Outcome { text, ok })
}

fn mark(ok: bool) -> &'static str {
    if ok {
        "✓"
    } else {
        "✗"
    }
}

fn text(
    steps: &[Step],
    nf: &kamnf_birkhoff::NormalForm<kamnf_poly::Param>,
    tw: &kamnf_twist::prove::Twist,
    periods_text: &str,
    list: &[kamnf_birkhoff::paper::Erratum],
    verdict: &str,
    ok: bool,
) -> String {
    let mut out = String::from(
        "kamnf: the KAM stability proof of Patrick, Roberts & Wulff (Theorem Th:KAMUWV), re-derived and checked\n\n",
    );
    for st in steps {
        let time = st
            .seconds
            .map(|t| format!("  [{:.3} s]", t))
            .unwrap_or_default();
        out.push_str(&format!(
            "{} {}{time}\n    {}\n",
            mark(st.ok),
            st.name,
            st.detail
        ));
    }
    out.push_str("\n== Normal form ==\n");
    out.push_str(&normal_form::render(nf, None, Format::Text));
    out.push_str("\n== Twist determinants ==\n");
    for d in &tw.determinants {
        out.push_str(&format!(
            "D{} = {}\n",
            d.index,
            kamnf_poly::Show::show(&d.d, kamnf_poly::Style::Text)
        ));
    }
    out.push_str(&format!("{}\n", tw.proof.conclusion));
    out.push_str("\n== Period check ==\n");
    out.push_str(periods_text);
    out.push_str("\n== Errata ==\n");
    out.push_str(&errata::text(list));
    out.push_str(&format!("\n{} {verdict}\n", mark(ok)));
    out
}

fn latex_body(
    steps: &[Step],
    nf: &kamnf_birkhoff::NormalForm<kamnf_poly::Param>,
    tw: &kamnf_twist::prove::Twist,
    verdicts: &[kamnf_twist::check::Verdict],
    periods_tex: &str,
    list: &[kamnf_birkhoff::paper::Erratum],
    verdict: &str,
) -> String {
    let mut b = String::from(
        "\\section*{The KAM stability proof of Theorem Th:KAMUWV, re-derived}\n\\begin{itemize}\n",
    );
    for st in steps {
        let time = st
            .seconds
            .map(|t| format!(" ({t:.3}\\,s)"))
            .unwrap_or_default();
        b.push_str(&format!(
            "\\item[{}] {}{time}: {}\n",
            if st.ok { "$\\checkmark$" } else { "$\\times$" },
            tex_text(&st.name),
            tex_text(&st.detail)
        ));
    }
    b.push_str("\\end{itemize}\n\\section*{Normal form}\n");
    b.push_str(&normal_form::latex_body(nf, None));
    b.push_str(&twist::latex_body(
        &tw.determinants,
        &tw.proof,
        verdicts,
        verdicts.iter().all(|(_, r)| r.is_ok()),
    ));
    b.push_str(periods_tex);
    b.push_str(&errata::latex_body(list));
    b.push_str(&format!("\\section*{{Verdict}}\n{}\n", tex_text(verdict)));
    b
}
