//! Work spread over cores gives the same bytes on one thread as on two (issue 16): scans and
//! roots of problem files, the P_e sweep of `stability`, the spectrum sweep of `simulate`, the
//! brackets of a Lie step of the symbolic normal form.

use std::process::Command;

/// kamnf's stdout with `args`, with rayon's pool at `threads` threads.
fn run(args: &[&str], threads: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_kamnf"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("kamnf runs");
    assert!(
        out.status.code() == Some(0) || out.status.code() == Some(1),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

fn same_on_one_and_two_threads(args: &[&str]) -> String {
    let one = run(args, "1");
    assert!(!one.is_empty(), "{args:?} printed nothing");
    assert_eq!(one, run(args, "2"), "{args:?}");
    one
}

#[test]
fn a_scan_is_the_same_on_one_and_two_threads() {
    let out = same_on_one_and_two_threads(&[
        "birkhoff",
        "--problem",
        "examples/l4.toml",
        "--scan",
        "mu=0.001:0.03:12",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rows"].as_array().map(Vec::len), Some(12), "{out}");
}

#[test]
fn a_root_search_is_the_same_on_one_and_two_threads() {
    let out = same_on_one_and_two_threads(&[
        "birkhoff",
        "--problem",
        "examples/l4.toml",
        "--root",
        "D4",
        "--in",
        "mu=0.001:0.03",
    ]);
    assert!(out.contains("D4"), "{out}");
}

#[test]
fn a_stability_sweep_is_the_same_on_one_and_two_threads() {
    let out =
        same_on_one_and_two_threads(&["stability", "--sweep-Pe", "0:2.5:301", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["sweep"].as_array().map(Vec::len), Some(301));
}

#[test]
fn simulate_without_timings_is_the_same_on_one_and_two_threads() {
    let dir = std::env::temp_dir().join(format!("kamnf-threads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let args = |t: &'static str| {
        vec![
            "simulate".to_string(),
            "--figure".into(),
            "transition".into(),
            "--fraction".into(),
            "0.0002".into(),
            "--transition-points".into(),
            "4".into(),
            "--spectrum-points".into(),
            "40".into(),
            "--threads".into(),
            t.into(),
            "--format".into(),
            "json".into(),
            "--no-timings".into(),
            "--out-dir".into(),
            dir.to_str().unwrap().into(),
        ]
    };
    let output = |t: &'static str| {
        let a = args(t);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        run(&a, "4")
    };
    let one = output("1");
    let v: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert_eq!(v["spectrum"].as_array().map(Vec::len), Some(80), "{one}");
    assert!(v.get("timings").is_none(), "{one}");
    // the whole report, runs included, is the same bytes on one and on two threads
    assert_eq!(one, output("2"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_symbolic_normal_form_is_the_same_on_one_and_two_threads() {
    let out = same_on_one_and_two_threads(&["normal-form", "--order", "10", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["order"], 10, "{out}");
}
