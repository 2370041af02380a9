//! The default run: every step checked, the same bytes every time, the documented sections.

mod common;
use common::{assert_one_line_error, assert_png, kamnf};

#[test]
fn default_run_is_the_report_and_every_check_holds() {
    let (code, out, _) = kamnf(&[]);
    assert_eq!(code, 0);
    assert!(out.contains("✓ Every check holds"));
    assert!(!out.contains('✗'));
    assert_eq!(
        out.lines().filter(|l| l.starts_with("✓ ")).count(),
        9,
        "eight steps and the verdict"
    );
}

#[test]
fn report_without_timings_snapshot() {
    let (code, out, _) = kamnf(&["report", "--no-timings"]);
    assert_eq!(code, 0);
    insta::assert_snapshot!("report_no_timings", out);
}

#[test]
fn json_has_every_section_and_out_writes_files() {
    let dir = std::env::temp_dir().join(format!("kamnf-report-{}", std::process::id()));
    let (code, out, _) = kamnf(&["report", "--format", "json", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "checks",
        "normal_form",
        "twist",
        "periods",
        "errata",
        "ok",
        "verdict",
    ] {
        assert!(!v[k].is_null(), "{k}");
    }
    assert_eq!(v["ok"], true);
    assert!(v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .all(|c| c["ok"] == true && c["seconds"].is_number()));
    for f in ["report.tex", "report.json", "periods.svg", "periods.png"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let svg = std::fs::read_to_string(dir.join("periods.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    assert_eq!(assert_png(&dir.join("periods.png")), (1280, 960));
    std::fs::remove_dir_all(&dir).ok();
    assert_one_line_error(&["report", "--out", "/proc/kamnf-cannot-write-here"]);
}
