//! Issue 14, items 16 and 17: every stated digit count of `kamnf periods` comes from a
//! check against a wider integration of the same orbits, and `--precision <bits>` exists.
//!
//! The reference: T/T0 at the paper's data integrated in 128-bit multiprecision
//! (`Mp<128>`, K = 16, rtol 3.3e-36, `cargo run --release -p kamnf-periodcheck --example
//! convergence -- 128 16 3.3e-36`), whose eps = 1e-4 value ends ...00307204872 where the
//! issue's 256-bit heyoka/MPFR run ends ...003072049; it is kept here as digits so that the
//! test does not spend a minute re-integrating it.

mod common;
use common::{assert_one_line_error, kamnf};

/// T/T0 at eps = 1e-4 * 2^j, j = 0..4, from the 128-bit integration (36 digits shown).
const REFERENCE: [&str; 5] = [
    "0.999541055368733061633140030720487193",
    "0.998171547772179564765152309299150166",
    "0.992800538653806466648231206521037417",
    "0.972866988796376286267152321197207882",
    "0.910847344469200127050801081157992039",
];

/// The worst `-log10 |x - ref| / ref` over the five T/T0 values of a JSON run, with the
/// difference taken in decimal (exact to the digits printed).
fn digits_against_reference(json: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    // the printed number verbatim (serde_json keeps only an f64): find it in the text
    let mut worst = f64::INFINITY;
    for (j, r) in rows.iter().enumerate() {
        let approx = r["t_over_t0"].as_f64().unwrap();
        let text = t_over_t0_text(json, j);
        assert!((approx - text.parse::<f64>().unwrap()).abs() < 1e-15);
        let d = decimal_diff(&text, REFERENCE[j]) / text.parse::<f64>().unwrap();
        worst = worst.min(-d.abs().log10());
    }
    worst
}

/// `a - b` for two decimals below 1 (`0.999...`, `9.99...e-1`), exact until the final f64.
fn decimal_diff(a: &str, b: &str) -> f64 {
    let norm = |s: &str| -> String {
        // to 0.ddd... form, 40 digits
        let (m, e) = s.split_once('e').unwrap_or((s, "0"));
        let e: i32 = e.parse().unwrap();
        let digits: String = m.chars().filter(|c| c.is_ascii_digit()).collect();
        let digits = digits.trim_start_matches('0').to_string();
        // value = 0.digits * 10^(e + 1) for scientific d.ddd, or 0.digits for 0.ddd
        let shift = if s.contains('e') { e + 1 } else { 0 };
        assert_eq!(shift, 0, "a value in [0.1, 1): {s}");
        format!("{digits:0<40}")
    };
    let (a, b) = (norm(a), norm(b));
    // difference of the first 40 digits as big integers, by i128 in two halves
    let (ah, al): (i128, i128) = (a[..20].parse().unwrap(), a[20..40].parse().unwrap());
    let (bh, bl): (i128, i128) = (b[..20].parse().unwrap(), b[20..40].parse().unwrap());
    let d = (ah - bh) * 10i128.pow(20) + (al - bl);
    d as f64 * 1e-40
}

fn run(args: &[&str]) -> String {
    let (code, out, err) = kamnf(args);
    assert_eq!(code, 0, "{err}");
    out
}

/// The digits `--check-digits` states in JSON.
fn claimed(json: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["correct_digits"]["digits"].as_f64().unwrap()
}

#[test]
fn dd_has_27_to_28_digits_against_the_wider_integration() {
    let out = run(&["periods", "--precision", "dd", "--format", "json"]);
    let d = digits_against_reference(&out);
    // the count: 27-28 (not "about 29" or "32")
    assert!((27.0..28.5).contains(&d), "{d}");
    // what the documentation states is this figure, rounded down to 0.1
    let stated = format!("{:.1}", (d * 10.0).floor() / 10.0);
    let readme = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/crates/periodcheck/README.md"
    ))
    .unwrap();
    assert!(
        readme.contains(&format!("{stated} correct digits")),
        "the periodcheck README states dd's measured {stated} digits"
    );
    assert!(!readme.contains("about 29") && !readme.contains("~29"));
    let top = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        !top.contains("~29 digits"),
        "README.md: a digit count not from a check"
    );
}

#[test]
fn claimed_digits_do_not_exceed_the_true_ones() {
    // f64 checked against dd by the command itself: the claim may not exceed the digits
    // against the 128-bit reference
    let out = run(&["periods", "--check-digits", "--format", "json"]);
    let (c, t) = (claimed(&out), digits_against_reference(&out));
    assert!(c <= t + 1e-9, "claimed {c} > true {t}");
    assert!(c >= 12.0, "{c}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["correct_digits"]["reference"], "dd");
    // text and LaTeX state it too
    let text = run(&["periods", "--check-digits", "--eps", "0.0001,0.0002"]);
    assert!(
        text.contains("Correct digits: ") && text.contains("in precision dd"),
        "{text}"
    );
    let plain = run(&["periods", "--eps", "0.0001,0.0002", "--format", "json"]);
    assert!(!plain.contains("correct_digits"), "only when checked");
}

#[test]
fn precision_takes_a_number_of_bits() {
    // 128 bits: one orbit, against the reference (a 128-bit run at a tighter tolerance) to
    // more than 33 digits, where dd has 27
    let out = run(&[
        "periods",
        "--precision",
        "128",
        "--eps",
        "0.0001",
        "--orders",
        "4",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["precision"], "128");
    let text = t_over_t0_text(&out, 0);
    let d = -(decimal_diff(&text, REFERENCE[0]).abs().log10());
    assert!(d > 33.0, "{text}: {d}");
    for bad in ["100", "abc", "0", "1e3", "f32"] {
        let err = assert_one_line_error(&["periods", "--precision", bad]);
        assert!(err.contains("--precision"), "{bad}: {err}");
    }
}

/// The `j`-th `t_over_t0` of a JSON output exactly as written (every digit, not as an f64).
fn t_over_t0_text(json: &str, j: usize) -> String {
    json.split("\"t_over_t0\": ")
        .nth(j + 1)
        .unwrap()
        .split([',', '\n'])
        .next()
        .unwrap()
        .trim()
        .to_string()
}
