//! Twist determinants along a parameter of a problem: a table over a range, and every value
//! where a determinant changes sign, refined in double-double to the digits its bracket
//! certifies (Deprit & Deprit-Bartholome's critical mass ratio of L4 is the root of D4 in mu).
//!
//! A sign is trusted only where the determinant exceeds its error bound at the normal form's
//! checked digits ([`crate::verdict::float_twists`]); refinement stops when the sign at the
//! midpoint is no longer trusted, or when the bracket reaches double-double's resolution.

use crate::verdict::{float_twists, FloatTwist};
use kamnf_birkhoff::problem::Problem;
use kamnf_birkhoff::solve::{float_dd, SolveError};
use kamnf_poly::real::to_sci;
use kamnf_poly::{Rat, Real, ToF64, DD};
use rayon::prelude::*;

/// One row of a scan: the parameter's value and what the normal form there gives.
#[derive(Clone, Debug)]
pub struct Row {
    pub value: DD,
    /// Signed frequencies.
    pub omega: Vec<f64>,
    /// D4, D6, ... (2 DOF), empty past a resonance.
    pub twists: Vec<FloatTwist>,
    /// The resonance that blocked the normal form here, `k` and degree.
    pub resonance: Option<(Vec<i64>, u32)>,
    /// Why there is no normal form here (not elliptic, a collision), if so.
    pub failure: Option<String>,
}

/// A sign change of a determinant.
#[derive(Clone, Debug)]
pub struct Root {
    pub value: DD,
    /// Correct significant digits: `-log10(width / |value|)` of the final bracket, whose two
    /// ends have trusted opposite signs.
    pub digits: f64,
    /// The final bracket.
    pub bracket: (DD, DD),
}

/// What goes wrong with a scan or a root search.
#[derive(Clone, Debug, PartialEq)]
pub enum ScanError {
    /// Bad input: a name that is not a parameter, an empty range, no sign change.
    Input(String),
    /// The normal form failed at a point of the range.
    Solve(String),
}

impl std::fmt::Display for ScanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ScanError::Input(m) | ScanError::Solve(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ScanError {}

/// The exact decimal of a double-double value (all its digits), for `--set`.
fn decimal(x: DD) -> String {
    to_sci(x, <DD as Real>::DIGITS)
}

fn at(p: &Problem, param: &str, x: DD, order: u32) -> Result<Row, ScanError> {
    let mut q = p.clone();
    q.set(&format!("{param}={}", decimal(x)))
        .map_err(|e| ScanError::Input(e.to_string()))?;
    match float_dd(&q, order) {
        Ok(s) => {
            let digits = s.digits.unwrap_or(0.0);
            let resonance = s.blocked.as_ref().map(|b| (b.k.clone(), b.degree));
            let twists = if s.nf.degrees_of_freedom() == 2 && resonance.is_none() {
                float_twists(&s.nf, digits).map_err(|e| ScanError::Solve(e.to_string()))?
            } else {
                Vec::new()
            };
            Ok(Row {
                value: x,
                omega: s.nf.omega.iter().map(|w| w.to_f64()).collect(),
                twists,
                resonance,
                failure: None,
            })
        }
        Err(SolveError::Input(m)) => Ok(Row {
            value: x,
            omega: Vec::new(),
            twists: Vec::new(),
            resonance: None,
            failure: Some(m),
        }),
        Err(e) => Err(ScanError::Solve(format!(
            "at {param} = {}: {e}",
            decimal(x)
        ))),
    }
}

fn check_param(p: &Problem, param: &str, a: &Rat, b: &Rat) -> Result<(), ScanError> {
    if !p.parameters.iter().any(|(n, _)| n == param) {
        return Err(ScanError::Input(format!(
            "{param} is not a parameter of the problem"
        )));
    }
    if a >= b {
        return Err(ScanError::Input(format!(
            "the range {a}:{b} is empty (A < B is needed)"
        )));
    }
    Ok(())
}

/// The normal form through H_{2N} at `points` values of `param` evenly spread over [a, b].
pub fn scan(
    p: &Problem,
    param: &str,
    a: &Rat,
    b: &Rat,
    points: usize,
    order: u32,
) -> Result<Vec<Row>, ScanError> {
    check_param(p, param, a, b)?;
    if !(2..=10_000).contains(&points) {
        return Err(ScanError::Input(format!(
            "{points} points: a scan takes 2..=10000"
        )));
    }
    let (da, db) = (<DD as Real>::from_rat(a), <DD as Real>::from_rat(b));
    let step = (db - da) / <DD as Real>::from_i64(points as i64 - 1);
    // The points are independent: computed on every core, collected in order, and the first
    // error in order reported, so the result does not depend on the number of threads.
    let rows: Vec<Result<Row, ScanError>> = (0..points)
        .into_par_iter()
        .map(|i| {
            at(
                p,
                param,
                da + step * <DD as Real>::from_i64(i as i64),
                order,
            )
        })
        .collect();
    rows.into_iter().collect()
}

/// The trusted sign and the size of `D_index` at `x`: `None` where it is not distinguishable
/// from 0 (or there is no normal form).
fn sign(p: &Problem, param: &str, x: DD, index: u32) -> Result<Option<(i32, f64)>, ScanError> {
    let row = at(p, param, x, index / 2)?;
    Ok(row
        .twists
        .iter()
        .find(|t| t.index == index)
        .filter(|t| t.nonzero)
        .map(|t| (if t.value > 0.0 { 1 } else { -1 }, t.value.abs())))
}

/// Every value in [a, b] where `D_index` changes sign through 0: the range is cut into `grid`
/// pieces, and each piece whose ends have trusted opposite signs is bisected in double-double.
/// A sign change through a pole (a resonance, where `D` grows without bound as the divisor
/// vanishes) is not a root: it is recognised by `|D|` growing as the bracket shrinks, and left
/// out (a scan shows it as a resonance).
pub fn roots(
    p: &Problem,
    index: u32,
    param: &str,
    a: &Rat,
    b: &Rat,
    grid: usize,
) -> Result<Vec<Root>, ScanError> {
    check_param(p, param, a, b)?;
    if p.degrees_of_freedom() != 2 || index < 4 || !index.is_multiple_of(2) {
        return Err(ScanError::Input(format!(
            "D{index}: twist determinants D4, D6, ... are defined for 2 degrees of freedom"
        )));
    }
    let (da, db) = (<DD as Real>::from_rat(a), <DD as Real>::from_rat(b));
    let step = (db - da) / <DD as Real>::from_i64(grid as i64);
    let xs: Vec<DD> = (0..=grid)
        .map(|i| da + step * <DD as Real>::from_i64(i as i64))
        .collect();
    // Grid points, then brackets, are independent: each on any core, collected in order (and
    // the first error in order reported), so the result does not depend on the number of threads.
    let signs: Vec<Result<Option<(i32, f64)>, ScanError>> =
        xs.par_iter().map(|&x| sign(p, param, x, index)).collect();
    let signs: Vec<Option<(i32, f64)>> = signs.into_iter().collect::<Result<_, _>>()?;
    let found: Vec<Result<Option<Root>, ScanError>> = (0..grid)
        .into_par_iter()
        .map(|i| match (signs[i], signs[i + 1]) {
            (Some((sl, dl)), Some((sr, dr))) if sl != sr => {
                bisect(p, param, index, (xs[i], dl, sl), (xs[i + 1], dr))
            }
            _ => Ok(None),
        })
        .collect();
    let mut out = Vec::new();
    for r in found {
        out.extend(r?);
    }
    if out.is_empty() {
        return Err(ScanError::Input(format!(
            "D{index} has no trusted sign change in {param} = {a}..{b} (on a grid of {grid})"
        )));
    }
    Ok(out)
}

/// The root of `D_index` between `left = (x, |D|, sign)` and `right = (x, |D|)` (trusted
/// opposite signs), by bisection in double-double; `None` for a pole (`|D|` grows as the
/// bracket shrinks).
fn bisect(
    p: &Problem,
    param: &str,
    index: u32,
    left: (DD, f64, i32),
    right: (DD, f64),
) -> Result<Option<Root>, ScanError> {
    let half = <DD as Real>::from_f64(0.5);
    let ((mut lo, dl, sl), (mut hi, dr)) = (left, right);
    let start = dl.min(dr);
    let mut last = start;
    for _ in 0..120 {
        let mid = half * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        match sign(p, param, mid, index)? {
            Some((s, d)) => {
                last = d;
                if s == sl {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            None => break,
        }
        if Real::to_f64(hi - lo) <= 1e-31 * Real::to_f64(Real::abs(lo)) {
            break;
        }
    }
    if last > start {
        // |D| grew towards the sign change: a pole, not a zero
        return Ok(None);
    }
    let mid = half * (lo + hi);
    let width = Real::to_f64(hi - lo);
    let digits = (-(width / Real::to_f64(Real::abs(mid))).log10()).min(<DD as Real>::DIGITS as f64);
    Ok(Some(Root {
        value: mid,
        digits,
        bracket: (lo, hi),
    }))
}
