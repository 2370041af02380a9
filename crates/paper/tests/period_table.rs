//! Table nf-ok-table (Remark after Theorem Th:KAMUWV) against the computation.

use kamnf_paper::period_table::{compare, NF_OK_TABLE};
use kamnf_periodcheck::paper::recompute;
use kamnf_periodcheck::{Real, DD};

/// Every printed T/T0 and T^nf/T0 is within 1.5 units of its last place of the
/// double-double value, and the disagreements are exactly these.
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn printed_table_against_double_double() {
    let t = recompute().unwrap();
    for (j, p) in NF_OK_TABLE.iter().enumerate() {
        let row = &t.rows[j];
        let vals = [(p.t, row.t)]
            .into_iter()
            .chain(p.tnf.iter().copied().zip(row.tnf.iter().copied()));
        for (printed, computed) in vals {
            let d = printed.split_once('.').unwrap().1.len() as i32;
            let units =
                ((DD::parse_decimal(printed).unwrap() - computed / t.t0) * DD::pow10(d)).to_f64();
            assert!(
                units.abs() < 1.5,
                "row {j}: {printed} vs {}",
                (computed / t.t0).to_fixed(20)
            );
        }
    }
    let got: Vec<(String, String, String)> = compare(&t)
        .unwrap()
        .into_iter()
        .map(|d| (d.item, d.kind, d.computed))
        .collect();
    let want = [
        ("eq. (nfpers)", "formula"),
        ("10^4 eps = 1, T/T0", "last-digit"),
        ("10^4 eps = 1, T^nf_8/T0", "last-digit"),
        ("10^4 eps = 1, r_8,eps", "r"),
        ("10^4 eps = 2, T^nf_4/T0", "last-digit"),
        ("10^4 eps = 2, T^nf_8/T0", "last-digit"),
        ("10^4 eps = 2, r_6,eps", "r-from-printed"),
        ("10^4 eps = 2, r_8,eps", "r-from-printed"),
        ("10^4 eps = 4, T^nf_8/T0", "last-digit"),
        ("10^4 eps = 4, r_4,eps", "r-from-printed"),
        ("10^4 eps = 8, T^nf_4/T0", "last-digit"),
        ("10^4 eps = 8, T^nf_6/T0", "last-digit"),
        ("10^4 eps = 8, r_4,eps", "r-from-printed"),
        ("10^4 eps = 8, r_8,eps", "r-from-printed"),
        ("10^4 eps = 16, T/T0", "last-digit"),
        ("10^4 eps = 16, T^nf_8/T0", "last-digit"),
    ];
    assert_eq!(got.len(), want.len(), "{got:#?}");
    for ((item, kind, _), (w_item, w_kind)) in got.iter().zip(want) {
        assert!(item.ends_with(w_item), "{item} vs {w_item}");
        assert_eq!(kind, w_kind, "{item}");
    }
    // the recomputed r values quoted
    let r: Vec<&str> = got
        .iter()
        .filter(|g| g.1.starts_with('r'))
        .map(|g| g.2.as_str())
        .collect();
    assert_eq!(r, ["8.0", "5.9", "7.9", "3.8", "3.4", "7.3"]);
}
