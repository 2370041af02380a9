//! The paper's KAM argument re-derived: the list of checks that `kamnf report` runs, each
//! callable on its own.
//!
//! A check computes, says whether its step holds and why, and hands on what it derived (the
//! normal form, the twist proof, the period table, the errata) for later checks and for the
//! report's sections. Run them in the order of [`CHECKS`], recording each outcome's
//! [`Derived`] value in one [`Derivation`].

use crate::errata::Erratum;
use crate::Error;
use kamnf_birkhoff::invariant_route::consolidate::symbolic_fast;
use kamnf_birkhoff::invariant_route::route::second_route;
use kamnf_birkhoff::invariant_route::scalar::Params;
use kamnf_birkhoff::NormalForm;
use kamnf_periodcheck::table::Table;
use kamnf_periodcheck::DD;
use kamnf_poly::{Param, Rat};
use kamnf_twist::check::Verdict;
use kamnf_twist::prove::Twist;

/// What a check found: whether its step holds, the one-line reason, and what it derived.
pub struct Outcome {
    pub ok: bool,
    pub detail: String,
    pub derived: Option<Derived>,
}

/// A value a check derives, for later checks and the report's sections.
pub enum Derived {
    NormalForm(Box<NormalForm<Param>>),
    Twist(Box<Twist>, Vec<Verdict>),
    PeriodTable(Box<Table<DD>>),
    Errata(Vec<Erratum>),
}

/// Everything derived so far, filled in check by check.
#[derive(Default)]
pub struct Derivation {
    pub normal_form: Option<NormalForm<Param>>,
    pub twist: Option<(Twist, Vec<Verdict>)>,
    pub period_table: Option<Table<DD>>,
    pub errata: Option<Vec<Erratum>>,
}

impl Derivation {
    /// Keeps `d` (a later value of the same kind replaces the earlier one).
    pub fn record(&mut self, d: Derived) {
        match d {
            Derived::NormalForm(nf) => self.normal_form = Some(*nf),
            Derived::Twist(t, v) => self.twist = Some((*t, v)),
            Derived::PeriodTable(t) => self.period_table = Some(*t),
            Derived::Errata(l) => self.errata = Some(l),
        }
    }

    /// The normal form, which `check` needs.
    pub fn need_normal_form(&self, check: &'static str) -> Result<&NormalForm<Param>, Error> {
        self.normal_form.as_ref().ok_or(Error::Missing {
            check,
            needs: "the normal form",
        })
    }
}

/// One step of the argument: its name (as the report prints it) and its computation.
pub struct Check {
    pub name: &'static str,
    pub run: fn(&Derivation) -> Result<Outcome, Error>,
}

/// Every check, in the order of the argument (later checks use what earlier ones derive).
pub const CHECKS: [Check; 8] = [
    Check {
        name: NORMAL_FORM,
        run: normal_form,
    },
    Check {
        name: DIRECT_ROUTE,
        run: direct_route,
    },
    Check {
        name: COMPLEX_ROUTE,
        run: complex_route,
    },
    Check {
        name: STEP_2,
        run: step_2,
    },
    Check {
        name: STEP_3,
        run: step_3,
    },
    Check {
        name: STEP_4,
        run: step_4,
    },
    Check {
        name: PERIOD_TABLE,
        run: period_table,
    },
    Check {
        name: ERRATA,
        run: errata,
    },
];

pub const NORMAL_FORM: &str =
    "normal form H2..H8, symbolic in f1, f2, mu (steps 1-3, consolidated route)";
pub const DIRECT_ROUTE: &str =
    "the direct route over parametric coefficients gives the same H4, H6, H8";
pub const COMPLEX_ROUTE: &str =
    "the independent complex Birkhoff route in (Q, P) agrees at rational points";
pub const STEP_2: &str =
    "step 2: symplectic multiplier 4(f1-f2)(f1+f2) and H2 = omega1 w1 - omega2 w2";
pub const STEP_3: &str =
    "step 3: relation (35) is a Casimir and matrix (33) matches the brackets in (Q, P)";
pub const STEP_4: &str = "step 4: twist determinants and the proof, every claim re-checked";
pub const PERIOD_TABLE: &str =
    "the period check (Table nf-ok-table): observed orders r close to 2i";
pub const ERRATA: &str = "errata: every disagreement with the printed paper, explained";

/// Rational points (f1, f2, mu) for the cross-checks by the second route.
pub const POINTS: [[&str; 3]; 3] = [["3", "1", "1/2"], ["5/2", "1", "-2"], ["7", "3", "11/5"]];

/// Steps 1-3: the normal form through H8, symbolic in (f1, f2, mu), by the consolidated route.
pub fn normal_form(_: &Derivation) -> Result<Outcome, Error> {
    let nf = symbolic_fast(4)?;
    Ok(Outcome {
        ok: true,
        detail: format!(
            "{} coefficients",
            nf.h.iter().map(|p| p.len()).sum::<usize>()
        ),
        derived: Some(Derived::NormalForm(Box::new(nf))),
    })
}

/// The derived normal form equals the direct computation over parametric coefficients.
pub fn direct_route(d: &Derivation) -> Result<Outcome, Error> {
    let nf = d.need_normal_form(DIRECT_ROUTE)?;
    let direct = kamnf_birkhoff::invariant_route::route::symbolic(4)?;
    Ok(Outcome {
        ok: direct.h == nf.h,
        detail: "exact equality of every coefficient".into(),
        derived: None,
    })
}

/// The derived normal form, evaluated at [`POINTS`], equals the complex Birkhoff route there.
pub fn complex_route(d: &Derivation) -> Result<Outcome, Error> {
    let nf = d.need_normal_form(COMPLEX_ROUTE)?;
    let mut ok = true;
    for pt in POINTS {
        let r = pt.map(|x| x.parse::<Rat>().expect("literal"));
        let p = Params::at(r[0].clone(), r[1].clone(), r[2].clone())?;
        let b = second_route(&p, 4)?;
        ok &= nf.at(&r)?.h == b;
    }
    Ok(Outcome {
        ok,
        detail: format!(
            "at (f1, f2, mu) = {}",
            POINTS.map(|p| format!("({})", p.join(", "))).join(", ")
        ),
        derived: None,
    })
}

/// Step 2 of the proof: the linear normal form's multiplier and quadratic part.
pub fn step_2(_: &Derivation) -> Result<Outcome, Error> {
    use kamnf_birkhoff::invariant_route::checks;
    Ok(Outcome {
        ok: checks::symplectic_multiplier() && checks::quadratic_part(),
        detail: "exact identities".into(),
        derived: None,
    })
}

/// Step 3 of the proof: relation (35) and bracket matrix (33).
pub fn step_3(_: &Derivation) -> Result<Outcome, Error> {
    use kamnf_birkhoff::invariant_route::checks;
    Ok(Outcome {
        ok: checks::relation_is_casimir() && checks::bracket_matrix_from_definitions(),
        detail: "exact identities".into(),
        derived: None,
    })
}

/// Step 4 of the proof: the twist determinants and the proof object, every claim re-checked
/// by the independent checker.
pub fn step_4(d: &Derivation) -> Result<Outcome, Error> {
    let nf = d.need_normal_form(STEP_4)?;
    let t = kamnf_twist::prove::prove_from(nf).map_err(|e| Error::Computation(e.to_string()))?;
    let report = kamnf_twist::check::verify(&t.proof);
    let good = report.claims.iter().filter(|(_, r)| r.is_ok()).count();
    let mut detail = format!(
        "{good} of {} claims verified by the independent checker",
        report.claims.len()
    );
    // the conclusion is held to its claims too
    if let Err(e) = report.ids.as_ref().and(report.conclusion.as_ref()) {
        detail.push_str(&format!("; the conclusion does not follow: {e}"));
    }
    let ok = report.holds();
    let v = report.claims;
    Ok(Outcome {
        ok,
        detail,
        derived: Some(Derived::Twist(Box::new(t), v)),
    })
}

/// The Remark after Th:KAMUWV: at the smallest eps of Table nf-ok-table the observed orders
/// r are within 0.1 of 2i.
pub fn period_table(_: &Derivation) -> Result<Outcome, Error> {
    let t = kamnf_periodcheck::paper::recompute().map_err(Error::Computation)?;
    let r: Vec<f64> = t
        .rows
        .first()
        .map(|row| row.r.iter().map(|x| x.unwrap_or(f64::NAN)).collect())
        .unwrap_or_default();
    let ok = !r.is_empty()
        && t.orders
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
    Ok(Outcome {
        ok,
        detail: format!("{detail} at the smallest eps (double-double integration)"),
        derived: Some(Derived::PeriodTable(Box::new(t))),
    })
}

/// Every erratum recomputed; the step holds if every one is confirmed (no warning of a
/// disagreeing second route in its explanation).
pub fn errata(_: &Derivation) -> Result<Outcome, Error> {
    let l = crate::errata::collect()?;
    Ok(Outcome {
        ok: l.iter().all(|e| !e.explanation.contains("WARNING")),
        detail: format!("{} items, each recomputed and explained", l.len()),
        derived: Some(Derived::Errata(l)),
    })
}
