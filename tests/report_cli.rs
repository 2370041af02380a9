//! The default run: every step checked, the same bytes every time, the documented sections.

mod common;
use common::{assert_png, kamnf};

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
    // atomic writes leave no temporary file behind
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["periods.png", "periods.svg", "report.json", "report.tex"]
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// A folder that cannot be made (under a file, or in /proc; both also as root) is a failed
/// write: exit 1, nothing on stdout, one line naming the folder.
#[test]
fn out_into_a_folder_that_cannot_be_made_is_exit_1() {
    let file = std::env::temp_dir().join(format!("kamnf-report-file-{}", std::process::id()));
    std::fs::write(&file, "not a folder").unwrap();
    let under = file.join("results");
    for dir in [under.to_str().unwrap(), "/proc/kamnf-cannot-write-here"] {
        let (code, out, err) = kamnf(&["report", "--no-timings", "--out", dir]);
        assert_eq!(code, 1, "{dir}: {err}");
        assert!(out.is_empty(), "{out}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.starts_with(&format!("kamnf: cannot create {dir}: ")),
            "{err}"
        );
    }
    std::fs::remove_file(&file).ok();
}
