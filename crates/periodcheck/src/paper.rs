//! Table nf-ok-table of the paper (Remark after Theorem Th:KAMUWV), transcribed exactly as
//! printed, and its comparison with the computed table.
//!
//! Data of the table: f1 = sqrt(5)/2, f2 = 1, mu = 1/2, q0 = (0.5, 1.0), p0 = (-0.75, 0),
//! eps = 0.0001 * 2^j, j = 0..4 (in the paper's text below the table).

use crate::dd::DD;
use crate::float::Real;
use crate::nf_period::NfNumeric;
use crate::table::{compute, Config, Table};

/// One printed row: 10^4 eps, T/T0, then (T^nf_{2i}/T0, r_{2i,eps}) for 2i = 4, 6, 8
/// (r is empty in the last row).
pub struct PrintedRow {
    pub eps_1e4: u32,
    pub t: &'static str,
    pub tnf: [&'static str; 3],
    pub r: [&'static str; 3],
}

/// The orders of the printed columns.
pub const ORDERS: [u32; 3] = [4, 6, 8];

/// Table nf-ok-table, every entry as printed.
pub const NF_OK_TABLE: [PrintedRow; 5] = [
    PrintedRow {
        eps_1e4: 1,
        t: ".9995410553688",
        tnf: [".99954076", ".99954105570", ".9995410553684"],
        r: ["4.0", "6.0", "8.2"],
    },
    PrintedRow {
        eps_1e4: 2,
        t: ".9981715477722",
        tnf: [".99816682", ".99817156906", ".9981715476563"],
        r: ["4.0", "6.0", "8.0"],
    },
    PrintedRow {
        eps_1e4: 4,
        t: ".9928005386538",
        tnf: [".99272712", ".99280185244", ".9928005101406"],
        r: ["3.3", "5.8", "7.8"],
    },
    PrintedRow {
        eps_1e4: 8,
        t: ".9728669887964",
        tnf: [".97182458", ".97294031478", ".9728607222126"],
        r: ["3.5", "5.4", "7.2"],
    },
    PrintedRow {
        eps_1e4: 16,
        t: ".9108473444693",
        tnf: [".89972618", ".91385268217", ".9098792303872"],
        r: ["", "", ""],
    },
];

/// A disagreement with the printed paper: the one erratum record of kamnf. Kinds used here:
/// `last-digit` (off by less than 1.5 units of the last printed place), `value`,
/// `r-from-printed` (an r not recomputable from the printed T columns), `r` (an r that
/// differs from the true observed order), `formula`.
pub use kamnf_birkhoff::paper::Erratum as Disagreement;

fn decimals(s: &str) -> usize {
    s.split_once('.').map(|(_, f)| f.len()).unwrap_or(0)
}

fn printed_value(s: &str) -> DD {
    DD::parse_decimal(s).expect("transcribed number")
}

/// `printed` against `computed` rounded to the printed number of decimals.
fn check_value(item: String, printed: &str, computed: DD, what: &str) -> Option<Disagreement> {
    let d = decimals(printed);
    let rounded = computed.to_fixed(d);
    let want = format!("0{printed}");
    if rounded == want {
        return None;
    }
    let units = ((printed_value(printed) - computed) * DD::pow10(d as i32)).to_f64();
    let kind = if units.abs() < 1.5 {
        "last-digit"
    } else {
        "value"
    };
    Some(Disagreement {
        item,
        printed: printed.to_string(),
        computed: computed.to_fixed(d + 8),
        kind: kind.into(),
        explanation: format!(
            "{what}: the double-double value {} (about 28 correct digits) rounds to {}; the printed value is off by {:+.2} units of its last place",
            computed.to_fixed(d + 8),
            rounded.trim_start_matches('0'),
            units
        ),
    })
}

fn r_of(d_a: DD, d_b: DD) -> f64 {
    ((d_b / d_a).abs().to_f64()).log2()
}

/// Compares a table computed for the paper's data (orders 4, 6, 8) with the printed one.
pub fn compare(t: &Table<DD>) -> Result<Vec<Disagreement>, String> {
    if t.rows.len() != NF_OK_TABLE.len() || t.orders != ORDERS {
        return Err("the comparison needs the paper's eps list and orders 4, 6, 8".into());
    }
    let mut out = vec![Disagreement {
        item: "eq. (nfpers)".into(),
        printed: "T^nf_2i = |dH^nf_2i/dw1 + dH^nf_2i/dw2|".into(),
        computed: "T^nf_2i = 2 pi m / |dH^nf_2i/dw1 + dH^nf_2i/dw2|, m = 4(f1-f2)(f1+f2)".into(),
        kind: "formula".into(),
        explanation: "the printed expression is the angular frequency of (w3, w4), not a period: at order 2 it is omega1 - omega2 = m (f1 - f2), about 0.118 at the paper's data, while the table normalises by T0 = 2 pi/(f1 - f2), about 53.2, and prints T^nf/T0 close to 1; the table was evidently computed with 2 pi/|...| (m = 1 there). For other f1, f2 the factor m undoes the paper's time rescaling of (Q, P)".into(),
    }];
    for (j, p) in NF_OK_TABLE.iter().enumerate() {
        let row = &t.rows[j];
        let lbl = |col: &str| format!("Table nf-ok-table, 10^4 eps = {}, {col}", p.eps_1e4);
        out.extend(check_value(
            lbl("T/T0"),
            p.t,
            row.t / t.t0,
            "T(eps)/T0 by integration of eq. (HamToBeNormaled)",
        ));
        for k in 0..3 {
            let col = format!("T^nf_{}/T0", ORDERS[k]);
            out.extend(check_value(
                lbl(&col),
                p.tnf[k],
                row.tnf[k] / t.t0,
                &format!("the period of H^nf_{} of eq. (nfs)", ORDERS[k]),
            ));
        }
        if j + 1 < NF_OK_TABLE.len() {
            let q = &NF_OK_TABLE[j + 1];
            for k in 0..3 {
                let printed_r = p.r[k];
                let from_printed = r_of(
                    printed_value(p.tnf[k]) - printed_value(p.t),
                    printed_value(q.tnf[k]) - printed_value(q.t),
                );
                let truth = row.r[k].unwrap_or(f64::NAN);
                let (fp, tr) = (format!("{from_printed:.1}"), format!("{truth:.1}"));
                let item = lbl(&format!("r_{},eps", ORDERS[k]));
                if fp != printed_r {
                    out.push(Disagreement {
                        item,
                        printed: printed_r.into(),
                        computed: fp,
                        kind: "r-from-printed".into(),
                        explanation: format!(
                            "log2 |(T^nf(2eps)-T(2eps))/(T^nf(eps)-T(eps))| from the printed T columns is {from_printed:.3}, not {printed_r}; the true observed order (double-double periods) is {truth:.3}"
                        ),
                    });
                } else if tr != printed_r {
                    out.push(Disagreement {
                        item,
                        printed: printed_r.into(),
                        computed: tr,
                        kind: "r".into(),
                        explanation: format!(
                            "the printed r follows from the printed T columns ({from_printed:.3}), but their last-digit errors move it: the true observed order (double-double periods) is {truth:.3}"
                        ),
                    });
                }
            }
        }
    }
    Ok(out)
}

/// The paper's table recomputed in double-double (normal form through H8 from
/// `kamnf_birkhoff::symbolic`).
pub fn recompute() -> Result<Table<DD>, String> {
    let cfg = Config::<DD>::paper();
    let nf = kamnf_birkhoff::consolidate::symbolic_fast(4).map_err(|e| e.to_string())?;
    let num = NfNumeric::from_symbolic(&nf.h, cfg.f1, cfg.f2, cfg.mu)?;
    Ok(compute(&cfg, &num, |_, _| {})?)
}

/// Every disagreement between Table nf-ok-table / eq. (nfpers) and the computation, for
/// `kamnf errata`.
pub fn disagreements() -> Result<Vec<Disagreement>, String> {
    compare(&recompute()?)
}
