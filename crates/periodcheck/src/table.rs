//! Table nf-ok-table for any data: T(eps)/T0, T^nf_{2i}(eps)/T0 and the observed orders
//! r_{2i,eps} (Remark after Theorem Th:KAMUWV).
//!
//! `r_{2i,eps} = log2 |(T^nf_{2i}(2 eps) - T(2 eps)) / (T^nf_{2i}(eps) - T(eps))|`. For an
//! eps list that does not double, row j uses the next row:
//! `r = ln|d_{j+1}/d_j| / ln(eps_{j+1}/eps_j)`, which is the same number when eps doubles.

use crate::error::Error;
use crate::hamiltonian::Model;
use crate::nf_period::NfNumeric;
use crate::reduced::{initial_state, reduced_period, Coords};
use crate::working::Working;

/// What to tabulate.
#[derive(Clone, Debug)]
pub struct Config<R> {
    pub f1: R,
    pub f2: R,
    pub mu: R,
    pub q0: [R; 2],
    pub p0: [R; 2],
    pub eps: Vec<R>,
    /// The orders 2i of the normal forms to compare (even, >= 2).
    pub orders: Vec<u32>,
    pub coords: Coords,
}

impl<R: Working> Config<R> {
    /// The paper's data: f1 = sqrt(5)/2, f2 = 1, mu = 1/2, q0 = (0.5, 1.0), p0 = (-0.75, 0),
    /// eps = 0.0001 * 2^j (j = 0..4), orders 4, 6, 8.
    pub fn paper() -> Config<R> {
        let d = |s: &str| R::parse_decimal(s).expect("literal");
        Config {
            f1: R::from_f64(5.0).sqrt() / R::from_f64(2.0),
            f2: R::one(),
            mu: d("0.5"),
            q0: [d("0.5"), d("1.0")],
            p0: [d("-0.75"), R::zero()],
            eps: ["0.0001", "0.0002", "0.0004", "0.0008", "0.0016"]
                .iter()
                .map(|s| d(s))
                .collect(),
            orders: vec![4, 6, 8],
            coords: Coords::Qu,
        }
    }
}

/// One row.
#[derive(Clone, Debug)]
pub struct Row<R> {
    pub eps: R,
    /// Energy H - H(0) and momentum J of the initial point.
    pub energy: R,
    pub momentum: R,
    pub t: R,
    /// T^nf_{2i} for each order of the config.
    pub tnf: Vec<R>,
    /// r_{2i,eps} for each order (None in the last row, or where a difference vanishes).
    pub r: Vec<Option<f64>>,
    /// Vector-field evaluations of the integration.
    pub nfev: usize,
}

/// A computed table.
#[derive(Clone, Debug)]
pub struct Table<R> {
    pub t0: R,
    pub orders: Vec<u32>,
    pub rows: Vec<Row<R>>,
}

/// One row of the table without the r values.
pub fn row<R: Working>(
    m: &Model<R>,
    cfg: &Config<R>,
    nf: &NfNumeric<R>,
    eps: R,
) -> Result<Row<R>, Error> {
    if !(eps > R::zero()) {
        return Err(Error::Domain(format!(
            "eps = {} must be positive",
            eps.to_f64()
        )));
    }
    let x0 = initial_state(m, cfg.coords, eps.clone(), cfg.q0.clone(), cfg.p0.clone());
    let at_eps = |e: Error| Error::AtEps {
        eps: eps.to_f64(),
        source: Box::new(e),
    };
    let energy = m
        .energy(&x0)
        .ok_or_else(|| at_eps(Error::Domain("the initial point has |q| >= 1".into())))?;
    let momentum = m.momentum(&x0);
    let p = reduced_period(m, &x0).map_err(at_eps)?;
    let tnf = cfg
        .orders
        .iter()
        .map(|&o| {
            nf.period(m, o, energy.clone(), momentum.clone())
                .map_err(at_eps)
        })
        .collect::<Result<Vec<R>, Error>>()?;
    Ok(Row {
        eps,
        energy,
        momentum,
        t: p.t,
        r: vec![None; tnf.len()],
        tnf,
        nfev: p.stats.2,
    })
}

/// The observed order between two rows.
pub fn observed_order<R: Working>(eps_a: R, d_a: R, eps_b: R, d_b: R) -> Option<f64> {
    if d_a == R::zero() || d_b == R::zero() {
        return None;
    }
    let q = (d_b / d_a).abs().to_f64();
    let e = (eps_b / eps_a).to_f64();
    let r = q.ln() / e.ln();
    r.is_finite().then_some(r)
}

/// The whole table; `progress(j, n)` is called before row j of n.
pub fn compute<R: Working>(
    cfg: &Config<R>,
    nf: &NfNumeric<R>,
    mut progress: impl FnMut(usize, usize),
) -> Result<Table<R>, Error> {
    let m = Model::new(cfg.f1.clone(), cfg.f2.clone(), cfg.mu.clone())?;
    if cfg.eps.is_empty() {
        return Err(Error::Domain("no eps values".into()));
    }
    for &o in &cfg.orders {
        if o < 2 || o % 2 == 1 || o > nf.max_order() {
            return Err(Error::NormalForm(format!(
                "order {o}: the normal form offers the even orders 2..={} here",
                nf.max_order()
            )));
        }
    }
    let mut rows = Vec::with_capacity(cfg.eps.len());
    for (j, eps) in cfg.eps.iter().enumerate() {
        progress(j, cfg.eps.len());
        rows.push(row(&m, cfg, nf, eps.clone())?);
    }
    for j in 0..rows.len().saturating_sub(1) {
        for k in 0..cfg.orders.len() {
            let (a, b) = (&rows[j], &rows[j + 1]);
            rows[j].r[k] = observed_order(
                a.eps.clone(),
                a.tnf[k].clone() - &a.t,
                b.eps.clone(),
                b.tnf[k].clone() - &b.t,
            );
        }
    }
    Ok(Table {
        t0: m.t0(),
        orders: cfg.orders.clone(),
        rows,
    })
}

/// `x` in another working type, through `R::DIGITS + 3` decimal digits (so within a
/// thousandth of a unit in the last place of `R`).
pub fn convert<R: Working, S: Working>(x: &R) -> S {
    S::parse_decimal(&x.to_sci_n(R::DIGITS + 3)).unwrap_or_else(|| S::from_f64(f64::NAN))
}

/// The correct significant digits of table `t` measured against `reference`, the same
/// orbits in a wider precision: the smallest `-log10 |x - x_ref| / |x_ref|` over every
/// T/T0 and T^nf_2i/T0 of the table, rounded down to 0.1 (and at most `R::DIGITS`). The
/// reference's own error must be far smaller (a run 64 bits wider: 19 digits more).
pub fn correct_digits<R: Working, S: Working>(t: &Table<R>, reference: &Table<S>) -> f64 {
    assert_eq!(t.rows.len(), reference.rows.len(), "the same eps values");
    let mut worst = R::DIGITS as f64;
    let mut see = |x: R, x_ref: S| {
        let d = ((convert::<R, S>(&x) - &x_ref) / &x_ref).abs().to_f64();
        let digits = if d == 0.0 {
            R::DIGITS as f64
        } else {
            -d.log10()
        };
        // a NaN (a row that failed) counts as no correct digit
        worst = if digits.is_nan() {
            0.0
        } else {
            worst.min(digits)
        };
    };
    for (r, w) in t.rows.iter().zip(&reference.rows) {
        see(r.t.clone() / &t.t0, w.t.clone() / &reference.t0);
        for (a, b) in r.tnf.iter().zip(&w.tnf) {
            see(a.clone() / &t.t0, b.clone() / &reference.t0);
        }
    }
    (worst * 10.0).floor() / 10.0
}
