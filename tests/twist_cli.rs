//! `kamnf twist`: exit codes, and every claim verified in the JSON.

use std::process::Command;

fn kamnf(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kamnf"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn json_lists_the_determinants_and_every_claim_verified() {
    let out = kamnf(&["twist", "--format", "json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = v["D"].as_object().unwrap();
    assert_eq!(d.keys().cloned().collect::<Vec<_>>(), ["4", "6", "8"]);
    let text = String::from_utf8_lossy(&out.stdout);
    let (i4, i6, i8) = (
        text.find("\"4\"").unwrap(),
        text.find("\"6\"").unwrap(),
        text.find("\"8\"").unwrap(),
    );
    assert!(i4 < i6 && i6 < i8, "keys of D in numeric order");
    assert!(d["4"]
        .as_str()
        .unwrap()
        .starts_with("128*(f1 + f2)^5*(f1 - f2)^2*"));
    let claims = v["claims"].as_array().unwrap();
    assert!(claims.len() > 20);
    for c in claims {
        assert_eq!(c["verified"], true, "{c}");
        assert!(c["kind"].is_string() && c["statement"].is_string());
    }
    for id in [
        "R6.roots",
        "R6.paper",
        "R8.paper",
        "printed.gcd",
        "R6R8.gcd.roots",
    ] {
        assert!(claims.iter().any(|c| c["id"] == id), "missing {id}");
    }
    assert!(v["conclusion"]
        .as_str()
        .unwrap()
        .contains("D4 and D6 never vanish together"));
}

#[test]
fn text_and_latex() {
    let out = kamnf(&["twist", "--order", "3"]);
    assert_eq!(out.status.code(), Some(0));
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("[verified] R6.roots"));
    assert!(!s.contains("FAILED"));
    let out = kamnf(&["twist", "--format", "latex"]);
    assert_eq!(out.status.code(), Some(0));
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.starts_with("\\documentclass{article}") && s.trim_end().ends_with("\\end{document}"));
    assert!(s.contains("\\usepackage{amsmath") && s.contains("\\begin{align*}"));
    let opens = s.matches('{').count() - s.matches("\\{").count();
    let closes = s.matches('}').count() - s.matches("\\}").count();
    assert_eq!(opens, closes, "balanced braces");
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    for args in [
        &["twist", "--order", "2"][..],
        &["twist", "--order", "1"],
        &["twist", "--order", "99"],
        &["twist", "--order", "x"],
        &["twist", "--format", "xml"],
    ] {
        let out = kamnf(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
    let err = String::from_utf8(kamnf(&["twist", "--order", "2"]).stderr).unwrap();
    assert!(err.contains("D4 alone vanishes"), "{err}");
}

#[test]
fn proof_writes_the_whole_object_the_same_bytes_and_the_output_is_unchanged() {
    let dir = std::env::temp_dir().join(format!("kamnf-twist-proof-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    let plain = kamnf(&["twist", "--order", "3"]);
    let with_a = kamnf(&["twist", "--order", "3", "--proof", a.to_str().unwrap()]);
    let with_b = kamnf(&["twist", "--order", "3", "--proof", b.to_str().unwrap()]);
    assert_eq!(with_a.status.code(), Some(0));
    assert_eq!(
        plain.stdout, with_a.stdout,
        "--proof changes nothing on stdout"
    );
    let (ba, bb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(ba, bb, "deterministic bytes");
    assert!(with_b.stdout == plain.stdout);
    let v: serde_json::Value = serde_json::from_slice(&ba).unwrap();
    assert_eq!(v["order"], 3);
    let claims = v["claims"].as_array().unwrap();
    let r6 = claims.iter().find(|c| c["id"] == "R6.roots").unwrap();
    assert_eq!(r6["evidence"]["kind"], "root_count");
    assert_eq!(r6["evidence"]["count"], 0);
    assert!(r6["evidence"]["sturm"].as_array().unwrap().len() > 2);
    assert_eq!(v["conclusion"]["determinants"], serde_json::json!([4, 6]));
    assert_eq!(v["conclusion"]["not_needed"], serde_json::json!([8]));
    let text = String::from_utf8(plain.stdout).unwrap();
    let statement = v["conclusion"]["statement"].as_str().unwrap();
    assert!(text.ends_with(&format!("\n{statement}\n")));
    // a missing folder: one line naming the file, nothing on stdout, exit 1 (a failed write)
    let out = kamnf(&[
        "twist",
        "--order",
        "3",
        "--proof",
        "/nonexistent-dir/p.json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("kamnf: cannot write /nonexistent-dir/p.json: "),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1);
}

/// `--proof` writes through a temporary file renamed into place: the folder holds the proof
/// and nothing else, and a file where a folder should be is a write error (exit 1), also as root.
#[test]
fn the_proof_is_written_atomically() {
    let dir = std::env::temp_dir().join(format!("kamnf-twist-atomic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("p.json");
    let out = kamnf(&["twist", "--order", "3", "--proof", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["p.json".to_string()]);
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    assert_eq!(v["order"], 3);
    let under_a_file = p.join("q.json");
    let out = kamnf(&[
        "twist",
        "--order",
        "3",
        "--proof",
        under_a_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with(&format!("kamnf: cannot write {}: ", under_a_file.display())),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
